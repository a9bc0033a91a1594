#include "plugins/grasping_virtual/grasp_point_grasping.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "engine/grasping/grasp_candidates.hpp"
#include "engine/grasping/scene_cloud.hpp"

namespace pdk::plugins {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

params::Schema GraspPointGrasping::schema() {
  using namespace params;
  return {
      choice("strategy", {"highest_first", "best_score", "closest_to_center", "least_tilted"})
          .withLabel("Pick order").defaults("highest_first")
          .withDoc("Which part to pick first: the highest in the pile, the best localization "
                   "score, the closest to the bin centre, or the most upright grasp."),
      real("max_approach_tilt").withLabel("Maximum approach tilt").withUnit("deg").range(0, 90)
          .defaults(45.0).withDoc("Largest angle between the approach and the vertical after "
                                  "using the grasp point's tilt tolerance."),
      real("tool_radius").withLabel("Tool radius").withUnit("mm").range(1, 200).defaults(25.0)
          .withDoc("Radius of the cylinder that stands for the tool in the clearance checks."),
      real("wall_padding").withLabel("Wall padding").withUnit("mm").range(0, 100).defaults(5.0),
      real("min_score").withLabel("Minimum localization score").range(0, 1).defaults(0.0),
      integer("max_points_in_path").withLabel("Points allowed in the tool path").range(0, 100000)
          .defaults(20).isAdvanced()
          .withDoc("Scene points inside the tool's approach cylinder before a grasp is refused "
                   "as plunging into a neighbouring part (sensor noise leaves a few)."),
      real("contact_depth").withLabel("Contact depth").withUnit("mm").range(0, 100).defaults(10.0)
          .isAdvanced().withDoc("Depth above the TCP ignored by the path check: the picked part itself."),
  };
}

Status GraspPointGrasping::configure(const nlohmann::json& p, const ServiceContext& context) {
  if (!context.cell) return fail(ErrorCode::InvalidInput, "VirtualGrasping needs the cell (grasp points, tool, bin)");
  cell_ = *context.cell;
  log_ = context.log;
  if (cell_.part.graspPoints.empty())
    return fail(ErrorCode::InvalidInput, "the part has no grasp points; add them in the wizard's grasp step");
  strategy_ = grasping::pickOrderFromString(p.at("strategy").get<std::string>())
                  .value_or(grasping::PickOrder::HighestFirst);
  maxApproachTilt_ = p.at("max_approach_tilt").get<double>() * kDeg;
  tool_.radius = std::max(p.at("tool_radius").get<double>() * 1e-3, cell_.tool.contactRadius);
  tool_.length = cell_.tool.flangeFromTcp.translation().norm();
  padding_ = p.at("wall_padding").get<double>() * 1e-3;
  minScore_ = p.at("min_score").get<double>();
  maxPathPoints_ = p.at("max_points_in_path").get<std::size_t>();
  contactDepth_ = p.at("contact_depth").get<double>() * 1e-3;
  return {};
}

std::variant<std::vector<Grasp>, std::string> GraspPointGrasping::graspsFor(
    const ObjectPose& object, int index, const PointCloud* worldCloud) const {
  const auto& point = cell_.part.graspPoints[static_cast<std::size_t>(index)];
  const Pose onPart = object.pose * point.pose;
  double tilt = 0;
  auto upright = grasping::uprightGraspPose(onPart, point, cell_.bin, maxApproachTilt_, tilt);
  if (auto* why = std::get_if<std::string>(&upright)) return *why;

  // Variants the planner may need near the walls, best first: the tool leaned towards the bin
  // centre (within the tilt tolerance) and the wrist turned (within the rotation tolerance).
  std::vector<Grasp> grasps;
  std::string firstRejection;
  const auto leaned =
      grasping::leanedVariants(std::get<Pose>(upright), onPart, point, cell_.bin, maxApproachTilt_);
  constexpr std::size_t kTurns = 4;
  for (std::size_t lean = 0; lean < leaned.size(); ++lean) {
    const Pose& tcp = leaned[lean].tcp;
    if (auto clearance =
            grasping::checkBinClearance(cell_.bin, tool_, tcp, point.approachDistance, padding_);
        !clearance.clear()) {
      if (firstRejection.empty()) firstRejection = *clearance.collision;
      continue;
    }
    if (worldCloud) {
      const auto inPath = grasping::countPointsInToolPath(*worldCloud, tool_, tcp,
                                                          point.approachDistance, contactDepth_);
      if (inPath > maxPathPoints_) {
        if (firstRejection.empty())
          firstRejection = "the tool would plunge into a neighbouring part (" +
                           std::to_string(inPath) + " scene points in its path)";
        continue;
      }
    }
    const auto turns = grasping::wristTurnVariants(tcp, point, cell_.bin);
    for (std::size_t turn = 0; turn < turns.size(); ++turn) {
      Grasp grasp;
      grasp.objectId = object.id;
      grasp.graspPointIndex = index;
      grasp.tcpPose = turns[turn];
      grasp.partInTcp = grasp.tcpPose.inverse() * object.pose;
      grasp.approachDistance = point.approachDistance;
      // Variants rank just below the grasp they vary, never below another part's grasps.
      const double variantPenalty = 1e-5 * static_cast<double>(lean * kTurns + turn);
      grasp.score = strategyScore(grasp, object, leaned[lean].tilt) + 1e-3 * point.priority -
                    variantPenalty;
      grasps.push_back(grasp);
    }
  }
  if (grasps.empty())
    return firstRejection.empty() ? std::string("no variant fits its tolerances") : firstRejection;
  return grasps;
}

double GraspPointGrasping::strategyScore(const Grasp& grasp, const ObjectPose& object,
                                         double tilt) const {
  grasping::PickCandidate candidate;
  candidate.grasp = grasp;
  candidate.partScore = object.score;
  candidate.tilt = tilt;
  candidate.occlusion = grasping::occlusionOf(object, nullptr, cell_.bin, tool_.radius, 0.0);
  return grasping::pickOrderKey(strategy_, candidate, cell_.bin);
}

Result<std::vector<Grasp>> GraspPointGrasping::computeGrasps(const GraspRequest& request, std::stop_token stop) {
  rejections_.clear();
  std::optional<PointCloud> worldCloud;
  if (request.frame && !request.frame->cloud.empty())
    worldCloud = grasping::worldCloud(*request.frame);
  std::vector<Grasp> grasps;
  for (const auto& object : request.objects) {
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, "grasp computation stopped");
    if (request.avoidObjectIds.contains(object.id) || object.score < minScore_) continue;
    for (int i = 0; i < static_cast<int>(cell_.part.graspPoints.size()); ++i) {
      auto result = graspsFor(object, i, worldCloud ? &*worldCloud : nullptr);
      if (auto* found = std::get_if<std::vector<Grasp>>(&result))
        grasps.insert(grasps.end(), found->begin(), found->end());
      else
        rejections_.push_back("part " + std::to_string(object.id) + ", grasp point " + std::to_string(i) +
                              ": " + std::get<std::string>(result));
    }
  }
  std::stable_sort(grasps.begin(), grasps.end(), [](const auto& a, const auto& b) { return a.score > b.score; });
  if (log_)
    for (const auto& why : rejections_) log_(LogLevel::Debug, "grasp rejected: " + why);
  return grasps;
}

}  // namespace pdk::plugins
