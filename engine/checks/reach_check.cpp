// Reach: the robot stands where it can do the cycle. Home and drop are joint positions the robot
// must be able to take (limits, no collision); the bin's floor must be reachable with the tool
// pointing down over a grid of pick positions.

#include <cmath>
#include <numbers>

#include "engine/checks/check_steps.hpp"
#include "engine/collision/collision_world.hpp"
#include "engine/core/text.hpp"
#include "engine/robot/urdf_loader.hpp"

namespace pdk::checks {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

void checkJointPose(const robot::RobotModel& robot, const collision::CollisionWorld& world,
                    const std::vector<double>& q, const std::string& field,
                    std::vector<params::Issue>& out) {
  if (q.empty()) return;  // the pipeline's validation says when a step needs it
  if (q.size() != robot.dof()) {
    out.push_back({field, formatText("has %zu values but the robot has %zu joints", q.size(),
                                     robot.dof())});
    return;
  }
  for (std::size_t i = 0; i < q.size(); ++i) {
    const auto& l = robot.limits()[i];
    if (l.hasPositionLimits && (q[i] < l.lower - 1e-9 || q[i] > l.upper + 1e-9)) {
      out.push_back({field + "[" + std::to_string(i) + "]",
                     formatText("joint '%s' at %.1f deg is outside its limits [%.1f, %.1f] deg: "
                                "the robot cannot take this pose; teach it again",
                                robot.jointNames()[i].c_str(), q[i] / kDeg, l.lower / kDeg,
                                l.upper / kDeg)});
      return;
    }
  }
  if (auto hit = world.firstCollision(q, std::nullopt))
    out.push_back({field, "the robot collides in this pose (" + hit->describe() +
                              "): teach a pose clear of the cell"});
}

/// Smallest part thickness: the TCP of a top-down pick sits that far above the bin floor.
double partThickness(const geometry::TriangleSoup& mesh) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (hi - lo).minCoeff();
}

/// Whether a top-down pick at `position` (world) has an IK solution free of collisions, trying
/// turns of the tool about the vertical; `why` gets the reason when not.
bool reachableFromAbove(const robot::RobotModel& robot, const collision::CollisionWorld& world,
                        const Eigen::Vector3d& position, const std::vector<double>& seed,
                        std::string& why) {
  why = "no joint solution";
  robot::IkOptions ik;
  ik.randomRestarts = 8;
  for (int turn = 0; turn < 8; ++turn) {
    Pose tcp = Pose::Identity();
    tcp.linear() = (Eigen::AngleAxisd(turn * 45 * kDeg, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))
                       .toRotationMatrix();
    tcp.translation() = position;
    auto q = robot.inverseKinematics(tcp, seed, ik);
    if (!q) continue;
    auto hit = world.firstCollision(*q, std::nullopt);
    if (!hit) return true;
    why = "the robot collides (" + hit->describe() + ")";
  }
  return false;
}

void checkBinReach(const cell::Cell& cell, const robot::RobotModel& robot,
                   const collision::CollisionWorld& world, const geometry::TriangleSoup& mesh,
                   const CellCheckOptions& options, std::vector<params::Issue>& out) {
  const auto& bin = cell.bin;
  const int n = std::max(options.binGrid, 1);
  const double height = partThickness(mesh);
  std::vector<double> seed = cell.homeJoints.size() == robot.dof()
                                 ? cell.homeJoints
                                 : std::vector<double>(robot.dof(), 0.0);
  int failed = 0;
  std::string examples;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      // Spread over the floor but kept off the walls by 10 % of the inner size.
      const double u = n == 1 ? 0.5 : 0.1 + 0.8 * i / (n - 1);
      const double v = n == 1 ? 0.5 : 0.1 + 0.8 * j / (n - 1);
      const Eigen::Vector3d local((u - 0.5) * bin.innerSize.x(), (v - 0.5) * bin.innerSize.y(),
                                  height);
      const Eigen::Vector3d world_position = bin.pose * local;
      std::string why;
      if (reachableFromAbove(robot, world, world_position, seed, why)) continue;
      if (failed++ < 3)
        examples += formatText("%s(%.0f, %.0f, %.0f) mm: %s", examples.empty() ? "" : "; ",
                               world_position.x() * 1e3, world_position.y() * 1e3,
                               world_position.z() * 1e3, why.c_str());
    }
  if (failed > 0)
    out.push_back({"cell.bin.pose",
                   formatText("%d of %d pick positions sampled over the bin floor cannot be "
                              "reached with the tool pointing down (world ",
                              failed, n * n) +
                       examples + (failed > 3 ? "; ..." : "") +
                       "): move the bin or the robot closer together; `pdk reach` maps the "
                       "whole bin"});
}

}  // namespace

void checkReach(const cell::Cell& cell, const std::filesystem::path& dataDir,
                const geometry::TriangleSoup& partMesh, const CellCheckOptions& options,
                std::vector<params::Issue>& out) {
  auto robot = robot::loadRobotModel(cell, dataDir);
  if (!robot) {
    out.push_back({"cell.robot", robot.error().message});
    return;
  }
  auto world = collision::CollisionWorld::build(cell, dataDir, *robot);
  if (!world) {
    out.push_back({"cell", world.error().message});
    return;
  }
  checkJointPose(**robot, *world, cell.homeJoints, "cell.home_joints", out);
  checkJointPose(**robot, *world, cell.dropJoints, "cell.drop_joints", out);
  checkBinReach(cell, **robot, *world, partMesh, options, out);
}

}  // namespace pdk::checks
