#include "plugins/localization_edge/edge_settings.hpp"

namespace pdk::plugins::localization_edge {

params::Schema edgeSchema() {
  using namespace params;
  return {
      real("canny_low").withLabel("Canny low threshold").withUnit("grey levels").range(1, 1000)
          .defaults(30.0).inGroup("Edges")
          .withDoc("Edges continue through gradients above this (hysteresis low threshold)."),
      real("canny_high").withLabel("Canny high threshold").withUnit("grey levels").range(1, 1000)
          .defaults(90.0).inGroup("Edges")
          .withDoc("Edges start at gradients above this; must be above the low threshold."),
      real("blur_sigma").withLabel("Blur").withUnit("px").range(0, 5).defaults(1.0).inGroup("Edges")
          .withDoc("Gaussian smoothing of the grey image before edge detection (0: none)."),
      real("size_tolerance").withLabel("Size tolerance").withUnit("mm").range(0.1, 100)
          .defaults(6.0).inGroup("Matching")
          .withDoc("A box matches the part when its length and width are this close to the "
                   "part's footprint."),
      real("plane_tolerance").withLabel("Plane tolerance").withUnit("mm").range(0.05, 20)
          .defaults(1.5).inGroup("Matching")
          .withDoc("A box pixel's 3D point is on the plate when it is this close to the plane."),
      real("min_plane_fraction").withLabel("Minimum plane fraction").range(0, 1).defaults(0.8)
          .inGroup("Matching")
          .withDoc("Share of the box's measured pixels that must lie on one plane."),
      real("pull_margin").withLabel("Pulling margin").withUnit("mm").range(0, 500).defaults(20.0)
          .inGroup("Picking preference")
          .withDoc("Band around the plate where points above it make pulling it out harder."),
      real("pull_height").withLabel("Pulling height").withUnit("mm").range(1, 2000).defaults(150.0)
          .inGroup("Picking preference")
          .withDoc("Points up to this far above the plate along its normal count as occluding."),
      real("difficulty_weight").withLabel("Difficulty weight").range(0, 1000).defaults(5.0)
          .inGroup("Picking preference")
          .withDoc("Score = match quality / (1 + weight x occluding points per plate point)."),
      real("roi_margin").withLabel("ROI margin").withUnit("mm").range(0, 100).defaults(0.0)
          .inGroup("Region of interest")
          .withDoc("Plate corners must lie this far inside the bin's inner walls."),
      integer("max_poses").withLabel("Maximum poses").range(1, 1000).defaults(50)
          .withDoc("At most this many poses are returned, best first."),
  };
}

EdgeSettings edgeSettingsFrom(const nlohmann::json& p) {
  EdgeSettings s;
  s.cannyLow = p.at("canny_low").get<double>();
  s.cannyHigh = p.at("canny_high").get<double>();
  s.blurSigma = p.at("blur_sigma").get<double>();
  s.sizeTolerance = p.at("size_tolerance").get<double>() * 1e-3;
  s.planeTolerance = p.at("plane_tolerance").get<double>() * 1e-3;
  s.minPlaneFraction = p.at("min_plane_fraction").get<double>();
  s.pullMargin = p.at("pull_margin").get<double>() * 1e-3;
  s.pullHeight = p.at("pull_height").get<double>() * 1e-3;
  s.difficultyWeight = p.at("difficulty_weight").get<double>();
  s.roiMargin = p.at("roi_margin").get<double>() * 1e-3;
  s.maxPoses = p.at("max_poses").get<int>();
  return s;
}

}  // namespace pdk::plugins::localization_edge
