// Reach: the robot stands where it can do the cycle. Home and drop are joint positions the robot
// must be able to take (limits, no collision); the bin's floor must be reachable with the tool
// pointing down over a grid of pick positions (bin_reach.hpp).

#include <cmath>
#include <numbers>

#include "engine/checks/bin_reach.hpp"
#include "engine/checks/check_steps.hpp"
#include "engine/collision/collision_world.hpp"
#include "engine/core/text.hpp"
#include "engine/geometry/part_geometry.hpp"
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
  return geometry::boundingBox(mesh.vertices).sizes().minCoeff();
}

void checkBinReach(const cell::Cell& cell, const robot::RobotModel& robot,
                   const collision::CollisionWorld& world, const geometry::TriangleSoup& mesh,
                   const CellCheckOptions& options, std::vector<params::Issue>& out) {
  const int n = std::max(options.binGrid, 1);
  const auto samples = sampleBinReach(cell, robot, world, n, partThickness(mesh));
  int failed = 0;
  std::string examples;
  for (const auto& s : samples) {
    if (s.reachable) continue;
    if (failed++ < 3)
      examples += formatText("%s(%.0f, %.0f, %.0f) mm: %s", examples.empty() ? "" : "; ",
                             s.position.x() * 1e3, s.position.y() * 1e3, s.position.z() * 1e3,
                             s.why.c_str());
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
