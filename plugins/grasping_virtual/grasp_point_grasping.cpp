#include "plugins/grasping_virtual/grasp_point_grasping.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace pdk::plugins {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

PickStrategy strategyFrom(const std::string& s) {
  if (s == "best_score") return PickStrategy::BestScore;
  if (s == "closest_to_center") return PickStrategy::ClosestToCenter;
  if (s == "least_tilted") return PickStrategy::LeastTilted;
  return PickStrategy::HighestFirst;
}

/// Signed angle from a to b about axis n (all unit vectors, a and b orthogonal to n).
double signedAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& n) {
  return std::atan2(n.dot(a.cross(b)), a.dot(b));
}

double wrapPi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

PointCloud toWorld(const Frame& frame) {
  PointCloud world;
  const Eigen::Isometry3f t = frame.worldFromCamera.cast<float>();
  // Every 4th point is plenty to find a neighbour in the tool's way and keeps this cheap.
  for (std::size_t i = 0; i < frame.cloud.points.size(); i += 4)
    if (frame.cloud.points[i].allFinite()) world.points.push_back(t * frame.cloud.points[i]);
  world.width = world.points.size();
  world.height = 1;
  return world;
}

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
  strategy_ = strategyFrom(p.at("strategy").get<std::string>());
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
  const Eigen::Vector3d normal = onPart.linear().col(2);  // the approach the grasp point asks for

  // Tilt the approach towards the bin's downward axis, as far as the grasp point allows.
  const Eigen::Vector3d down = -cell_.bin.pose.linear().col(2);
  Pose base = onPart;
  const double tilt = std::acos(std::clamp(normal.dot(down), -1.0, 1.0));
  const double correction = std::min(tilt, point.tiltTolerance);
  if (correction > 1e-9) {
    const Eigen::Vector3d axis = normal.cross(down);
    if (axis.norm() > 1e-9) base.linear() = Eigen::AngleAxisd(correction, axis.normalized()) * base.linear();
  }
  if (tilt - correction > maxApproachTilt_)
    return "approach " + std::to_string(static_cast<int>((tilt - correction) / kDeg)) +
           " deg from the vertical exceeds the maximum";

  // Variants the planner may need near the walls, best first: the tool leaned towards the bin
  // centre (within the tilt tolerance) and the wrist turned (within the rotation tolerance).
  Eigen::Vector3d towardCentre = cell_.bin.pose.translation() - base.translation();
  towardCentre -= down * down.dot(towardCentre);
  std::vector<Grasp> grasps;
  std::string firstRejection;
  const std::array leanAngles{0.0, 0.2, 0.4};
  const std::array wristTurns{0.0, std::numbers::pi / 2, -std::numbers::pi / 2, std::numbers::pi};
  for (std::size_t lean = 0; lean < leanAngles.size(); ++lean) {
    Pose tcp = base;
    if (leanAngles[lean] > 0) {
      if (towardCentre.norm() < 1e-3) break;
      // Leaning the approach away from the centre leans the tool body towards it.
      const Eigen::Vector3d axis = tcp.linear().col(2).cross(-towardCentre.normalized());
      if (axis.norm() < 1e-9) break;
      tcp.linear() = Eigen::AngleAxisd(leanAngles[lean], axis.normalized()) * tcp.linear();
    }
    const Eigen::Vector3d approach = tcp.linear().col(2);
    const double fromNormal = std::acos(std::clamp(approach.dot(normal), -1.0, 1.0));
    const double fromVertical = std::acos(std::clamp(approach.dot(down), -1.0, 1.0));
    if (lean > 0 && (fromNormal > point.tiltTolerance + 1e-9 || fromVertical > maxApproachTilt_)) continue;

    if (auto clearance = checkBinClearance(cell_.bin, tool_, tcp, point.approachDistance, padding_);
        !clearance.clear()) {
      if (firstRejection.empty()) firstRejection = *clearance.collision;
      continue;
    }
    if (worldCloud) {
      const auto inPath = countPointsInToolPath(*worldCloud, tool_, tcp, point.approachDistance, contactDepth_);
      if (inPath > maxPathPoints_) {
        if (firstRejection.empty())
          firstRejection = "the tool would plunge into a neighbouring part (" + std::to_string(inPath) +
                           " scene points in its path)";
        continue;
      }
    }

    // Turn about the approach so the TCP x axis follows the bin's x axis (a calm wrist), then the
    // other quarter turns the rotation tolerance allows.
    const Eigen::Vector3d z = tcp.linear().col(2);
    Eigen::Vector3d preferred = cell_.bin.pose.linear().col(0);
    preferred -= z * z.dot(preferred);
    double calm = 0;
    if (preferred.norm() > 1e-6 && point.rotationTolerance > 0)
      calm = std::clamp(wrapPi(signedAngle(tcp.linear().col(0), preferred.normalized(), z)),
                        -point.rotationTolerance, point.rotationTolerance);
    for (std::size_t turn = 0; turn < wristTurns.size(); ++turn) {
      const double angle = wrapPi(calm + wristTurns[turn]);
      if (turn > 0 && std::abs(angle) > point.rotationTolerance + 1e-9) continue;
      Grasp grasp;
      grasp.objectId = object.id;
      grasp.graspPointIndex = index;
      grasp.tcpPose = tcp;
      grasp.tcpPose.linear() = Eigen::AngleAxisd(angle, z) * tcp.linear();
      grasp.partInTcp = grasp.tcpPose.inverse() * object.pose;
      grasp.approachDistance = point.approachDistance;
      // Variants rank just below the grasp they vary, never below another part's grasps.
      const double variantPenalty = 1e-5 * static_cast<double>(lean * wristTurns.size() + turn);
      grasp.score = strategyScore(grasp, object, fromVertical) + 1e-3 * point.priority - variantPenalty;
      grasps.push_back(grasp);
    }
  }
  if (grasps.empty()) return firstRejection.empty() ? std::string("no variant fits its tolerances") : firstRejection;
  return grasps;
}

double GraspPointGrasping::strategyScore(const Grasp& grasp, const ObjectPose& object, double tilt) const {
  const Eigen::Vector3d inBin = cell_.bin.pose.inverse() * grasp.tcpPose.translation();
  switch (strategy_) {
    case PickStrategy::HighestFirst: return inBin.z();
    case PickStrategy::BestScore: return object.score;
    case PickStrategy::ClosestToCenter: return -inBin.head<2>().norm();
    case PickStrategy::LeastTilted: return -tilt;
  }
  return 0;
}

Result<std::vector<Grasp>> GraspPointGrasping::computeGrasps(const GraspRequest& request, std::stop_token stop) {
  rejections_.clear();
  std::optional<PointCloud> worldCloud;
  if (request.frame && !request.frame->cloud.empty()) worldCloud = toWorld(*request.frame);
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
