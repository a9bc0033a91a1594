#include "engine/checks/bin_reach.hpp"

#include <algorithm>
#include <numbers>

#include "engine/collision/collision_world.hpp"
#include "engine/geometry/mesh_loader.hpp"
#include "engine/geometry/part_geometry.hpp"
#include "engine/robot/urdf_loader.hpp"

namespace pdk::checks {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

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

}  // namespace

std::vector<ReachSample> sampleBinReach(const cell::Cell& cell, const robot::RobotModel& robot,
                                        const collision::CollisionWorld& world, int grid,
                                        double height) {
  const auto& bin = cell.bin;
  const int n = std::max(grid, 1);
  const std::vector<double> seed = cell.homeJoints.size() == robot.dof()
                                       ? cell.homeJoints
                                       : std::vector<double>(robot.dof(), 0.0);
  std::vector<ReachSample> out;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = n == 1 ? 0.5 : 0.1 + 0.8 * i / (n - 1);
      const double v = n == 1 ? 0.5 : 0.1 + 0.8 * j / (n - 1);
      ReachSample s;
      s.position = bin.pose * Eigen::Vector3d((u - 0.5) * bin.innerSize.x(),
                                              (v - 0.5) * bin.innerSize.y(), height);
      s.reachable = reachableFromAbove(robot, world, s.position, seed, s.why);
      if (s.reachable) s.why.clear();
      out.push_back(std::move(s));
    }
  return out;
}

Result<std::vector<ReachSample>> sampleBinReach(const cell::Cell& cell,
                                                const std::filesystem::path& dataDir, int grid,
                                                double height) {
  auto robot = robot::loadRobotModel(cell, dataDir);
  if (!robot) return std::unexpected(robot.error());
  auto world = collision::CollisionWorld::build(cell, dataDir, *robot);
  if (!world) return std::unexpected(world.error());
  if (height < 0) {
    height = 0;
    auto mesh = geometry::loadTriangleMesh(dataDir / cell.part.mesh, cell.part.meshScale,
                                           "cell.part.mesh");
    if (mesh && !mesh->vertices.empty())
      height = geometry::boundingBox(mesh->vertices).sizes().minCoeff();
  }
  return sampleBinReach(cell, **robot, *world, grid, height);
}

}  // namespace pdk::checks
