#pragma once
// A trajectory as the PLC gets it: checked against the robot's limits before anything moves, then
// thinned to a sequence of waypoints, each with the time its segment takes.

#include <vector>

#include "engine/core/error.hpp"
#include "engine/core/joint.hpp"
#include "engine/robot/robot_model.hpp"

namespace pdk::plugins {

struct Waypoint {
  std::vector<double> positions;
  double segmentSeconds = 0;  ///< from the previous waypoint, at 100 % override
};

/// InvalidInput naming the point and joint when the trajectory is empty, names other joints, has
/// values that are not finite, times that go back, does not start within `startTolerance` of
/// `current`, leaves a joint's position limits or moves a joint faster than its velocity limit
/// (times 1 + `velocityTolerance`) between two points.
Status checkTrajectory(const JointTrajectory& trajectory, const robot::RobotModel& model,
                       const std::vector<double>& current, double startTolerance,
                       double velocityTolerance);

/// The trajectory's points after the first, keeping one whenever at least `spacing` seconds
/// passed since the last kept one, and always the last point. The PLC moves linearly between
/// waypoints.
std::vector<Waypoint> thinWaypoints(const JointTrajectory& trajectory, double spacing);

}  // namespace pdk::plugins
