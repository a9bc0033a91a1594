#pragma once
// Straight TCP lines in joint space: TCP poses every few millimetres and degrees, inverse
// kinematics of each seeded by the previous solution, and a refusal when a joint jumps (a
// singularity or a change of IK branch).

#include <functional>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/core/pose.hpp"
#include "engine/robot/robot_model.hpp"

namespace pdk::motion {

/// How a straight TCP line is followed.
struct LinearOptions {
  double step = 0.005;           ///< m of TCP travel between IK solutions
  double angleStep = 0.0349;     ///< rad of TCP rotation between IK solutions
  double maxJointJump = 0.1745;  ///< rad a joint may move in one step
};

/// Joint waypoints from `start` along the straight TCP line to `goal`. PlanningFailed names where
/// the line leaves the reach or jumps; `keepGoing` is asked between steps (time-out, stop).
Result<std::vector<std::vector<double>>> linearJointPath(
    const robot::RobotModel& robot, const std::vector<double>& start, const Pose& goal,
    const LinearOptions& options, const std::function<Status()>& keepGoing);

}  // namespace pdk::motion
