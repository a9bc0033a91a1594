#pragma once
// Where in the bin the robot can pick from above: top-down TCP poses over a grid on the bin
// floor, each tried at eight turns of the tool about the vertical, with inverse kinematics and a
// collision check. A quick map of the cell's reach (no path planning: `pdk reach` plans whole
// cycles); the wizard draws it and the cell checks report its failures.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/cell/cell.hpp"
#include "engine/core/error.hpp"

namespace pdk::robot {
class RobotModel;
}
namespace pdk::collision {
class CollisionWorld;
}

namespace pdk::checks {

struct ReachSample {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< TCP, world frame
  bool reachable = false;
  std::string why;  ///< when not: "no joint solution" or the colliding pair
};

/// grid x grid TCP positions `height` m above the bin floor, spread over the floor and kept off
/// the walls by 10 % of the inner size; the IK is seeded with the home joints.
std::vector<ReachSample> sampleBinReach(const cell::Cell& cell, const robot::RobotModel& robot,
                                        const collision::CollisionWorld& world, int grid,
                                        double height);

/// The same, loading the robot and the collision world from the cell's files; `height` below
/// zero takes the part's thickness (its smallest extent).
Result<std::vector<ReachSample>> sampleBinReach(const cell::Cell& cell,
                                                const std::filesystem::path& dataDir, int grid,
                                                double height = -1);

}  // namespace pdk::checks
