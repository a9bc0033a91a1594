#pragma once
// Checks a joint trajectory against a robot's limits the way a controller would before it moves,
// and re-times it for a speed override.

#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/core/joint.hpp"
#include "engine/robot/robot_model.hpp"

namespace pdk::plugins {

/// What a trajectory is checked against.
struct TrajectoryLimits {
  std::vector<std::string> jointNames;     ///< the controller's joints, in order
  std::vector<robot::JointLimits> limits;  ///< empty: no position, velocity or acceleration check
  std::vector<double> current;             ///< where the robot is now
  double startTolerance = 0.002;           ///< rad (m): first point vs. current
  double relativeTolerance = 0.01;         ///< slack on velocity and acceleration limits
};

/// InvalidInput naming the joint, the segment and the values when the trajectory is empty, has
/// the wrong joints, non-finite or out-of-range values, times that go backwards, does not start
/// where the robot is, or moves a joint faster or harder than its limits. Velocities are the
/// finite differences of consecutive points; accelerations the change of those velocities over
/// half the neighbouring intervals, from rest at the first point and to rest at the last.
Status checkTrajectory(const JointTrajectory& trajectory, const TrajectoryLimits& limits);

/// The same path, `factor` times as fast (0 < factor): times divided, velocities multiplied.
JointTrajectory retimed(const JointTrajectory& trajectory, double factor);

}  // namespace pdk::plugins
