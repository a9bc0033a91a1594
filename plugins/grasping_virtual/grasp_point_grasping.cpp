#include "plugins/grasping_virtual/grasp_point_grasping.hpp"

#include <algorithm>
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

std::variant<Grasp, std::string> GraspPointGrasping::graspFor(const ObjectPose& object, int index,
                                                              const PointCloud* worldCloud) const {
  const auto& point = cell_.part.graspPoints[static_cast<std::size_t>(index)];
  Pose tcp = object.pose * point.pose;

  // Tilt the approach towards the bin's downward axis, as far as the grasp point allows.
  const Eigen::Vector3d down = -cell_.bin.pose.linear().col(2);
  const Eigen::Vector3d approach = tcp.linear().col(2);
  const double tilt = std::acos(std::clamp(approach.dot(down), -1.0, 1.0));
  const double correction = std::min(tilt, point.tiltTolerance);
  if (correction > 1e-9) {
    const Eigen::Vector3d axis = approach.cross(down);
    if (axis.norm() > 1e-9) tcp.linear() = Eigen::AngleAxisd(correction, axis.normalized()) * tcp.linear();
  }
  const double residualTilt = tilt - correction;
  if (residualTilt > maxApproachTilt_)
    return "approach " + std::to_string(static_cast<int>(residualTilt / kDeg)) +
           " deg from the vertical exceeds the maximum";

  // Turn about the approach so the TCP x axis follows the bin's x axis (a calm wrist), within
  // the grasp point's rotation tolerance.
  const Eigen::Vector3d z = tcp.linear().col(2);
  Eigen::Vector3d preferred = cell_.bin.pose.linear().col(0);
  preferred -= z * z.dot(preferred);
  if (preferred.norm() > 1e-6 && point.rotationTolerance > 0) {
    const double wanted = wrapPi(signedAngle(tcp.linear().col(0), preferred.normalized(), z));
    const double turn = std::clamp(wanted, -point.rotationTolerance, point.rotationTolerance);
    tcp.linear() = Eigen::AngleAxisd(turn, z) * tcp.linear();
  }

  Grasp grasp;
  grasp.objectId = object.id;
  grasp.graspPointIndex = index;
  grasp.tcpPose = tcp;
  grasp.partInTcp = tcp.inverse() * object.pose;
  grasp.approachDistance = point.approachDistance;

  if (auto clearance = checkBinClearance(cell_.bin, tool_, tcp, point.approachDistance, padding_);
      !clearance.clear())
    return *clearance.collision;
  if (worldCloud) {
    const auto inPath = countPointsInToolPath(*worldCloud, tool_, tcp, point.approachDistance, contactDepth_);
    if (inPath > maxPathPoints_)
      return "the tool would plunge into a neighbouring part (" + std::to_string(inPath) +
             " scene points in its path)";
  }
  grasp.score = strategyScore(grasp, object, residualTilt) + 1e-3 * point.priority;
  return grasp;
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
      auto result = graspFor(object, i, worldCloud ? &*worldCloud : nullptr);
      if (auto* grasp = std::get_if<Grasp>(&result)) grasps.push_back(*grasp);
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
