#include "plugins/localization_lccp/lccp_settings.hpp"

namespace pdk::plugins::localization_lccp {

params::Schema lccpSchema() {
  using namespace params;
  return {
      real("sampling").withLabel("Point spacing").withUnit("mm").range(0.5, 10).defaults(1.5)
          .inGroup("Segmentation")
          .withDoc("Scene and model points are thinned to one per cube of this edge."),
      real("voxel_resolution").withLabel("Voxel resolution").withUnit("mm").range(1, 50).defaults(4.0)
          .inGroup("Segmentation")
          .withDoc("Edge of the voxels the supervoxels are built from."),
      real("seed_resolution").withLabel("Seed resolution").withUnit("mm").range(2, 200).defaults(20.0)
          .inGroup("Segmentation")
          .withDoc("Spacing of the supervoxel seeds: about the size of one supervoxel."),
      real("concavity_tolerance").withLabel("Concavity tolerance").withUnit("deg").range(0, 90)
          .defaults(10.0).inGroup("Segmentation")
          .withDoc("Concave edges between supervoxels flatter than this still join two segments."),
      boolean("smoothness_check").withLabel("Smoothness check").defaults(true).inGroup("Segmentation")
          .isAdvanced().withDoc("Also cut between supervoxels whose surfaces step apart."),
      integer("min_segment_supervoxels").withLabel("Minimum supervoxels per segment").range(0, 100)
          .defaults(3).inGroup("Segmentation").isAdvanced()
          .withDoc("LCCP merges segments with fewer supervoxels into their largest neighbour."),
      integer("min_segment_size").withLabel("Minimum segment size").withUnit("points")
          .range(10, 1000000).defaults(150).inGroup("Segmentation")
          .withDoc("Segments with fewer points (after thinning) are not fitted."),
      integer("icp_iterations").withLabel("ICP iterations").range(1, 500).defaults(30).inGroup("Fitting")
          .withDoc("Iterations of the point-to-plane ICP that fits the model on each segment."),
      real("fitness_threshold").withLabel("Fitness threshold").withUnit("mm").range(0.05, 20)
          .defaults(1.5).inGroup("Fitting")
          .withDoc("A fit is kept when the RMS distance of the segment to the model is below this."),
      real("min_inlier_fraction").withLabel("Minimum inlier fraction").range(0, 1).defaults(0.7)
          .inGroup("Fitting")
          .withDoc("Share of the segment's points that must lie on the fitted model."),
      real("verify_tolerance").withLabel("Verification tolerance").withUnit("mm").range(0.1, 50)
          .defaults(3.0).inGroup("Verification")
          .withDoc("A visible model point is confirmed when the measured depth is this close."),
      real("min_support").withLabel("Minimum support").range(0, 1).defaults(0.5).inGroup("Verification")
          .withDoc("Share of the model points the camera should see that the scene confirms (0 to "
                   "1). Below about 0.5, wrong poses in a dense pile start to pass."),
      real("max_violation").withLabel("Maximum free-space violation").range(0, 1).defaults(0.1)
          .inGroup("Verification")
          .withDoc("Share of the visible model points where the camera sees through the part."),
      real("roi_margin").withLabel("ROI margin").withUnit("mm").range(0, 100).defaults(3.0)
          .inGroup("Region of interest")
          .withDoc("Points closer than this to the bin's walls or floor are not segmented."),
      integer("max_poses").withLabel("Maximum poses").range(1, 1000).defaults(50)
          .withDoc("At most this many poses are returned, best first."),
      real("normal_importance").withLabel("Normal importance").range(0, 100).defaults(4.0)
          .inGroup("Segmentation").isAdvanced()
          .withDoc("Weight of normal differences in supervoxel clustering."),
      real("spatial_importance").withLabel("Spatial importance").range(0, 100).defaults(1.0)
          .inGroup("Segmentation").isAdvanced()
          .withDoc("Weight of distance in supervoxel clustering."),
  };
}

LccpSettings lccpSettingsFrom(const nlohmann::json& p) {
  LccpSettings s;
  s.sampling = p.at("sampling").get<double>() * 1e-3;
  s.voxelResolution = p.at("voxel_resolution").get<double>() * 1e-3;
  s.seedResolution = p.at("seed_resolution").get<double>() * 1e-3;
  s.concavityTolerance = p.at("concavity_tolerance").get<double>();
  s.smoothnessCheck = p.at("smoothness_check").get<bool>();
  s.minSegmentSupervoxels = p.at("min_segment_supervoxels").get<int>();
  s.minSegmentPoints = p.at("min_segment_size").get<int>();
  s.icpIterations = p.at("icp_iterations").get<int>();
  s.fitnessThreshold = p.at("fitness_threshold").get<double>() * 1e-3;
  s.minInlierFraction = p.at("min_inlier_fraction").get<double>();
  s.verifyTolerance = p.at("verify_tolerance").get<double>() * 1e-3;
  s.minSupport = p.at("min_support").get<double>();
  s.maxViolation = p.at("max_violation").get<double>();
  s.roiMargin = p.at("roi_margin").get<double>() * 1e-3;
  s.maxPoses = p.at("max_poses").get<int>();
  s.normalImportance = p.at("normal_importance").get<double>();
  s.spatialImportance = p.at("spatial_importance").get<double>();
  return s;
}

}  // namespace pdk::plugins::localization_lccp
