#pragma once
// Timing of a piecewise-linear joint path: one trapezoidal velocity profile along the path,
// synchronised over all joints, within velocity and acceleration limits.

#include <vector>

#include "engine/core/error.hpp"
#include "engine/core/joint.hpp"

namespace pdk::motion {

/// Joint limits used for timing (already scaled by the request's speed scale).
struct TimingLimits {
  std::vector<double> velocity;      ///< per joint, > 0
  std::vector<double> acceleration;  ///< per joint, > 0
};

/// Times the path through `waypoints` (joint vectors) rest to rest and samples it every
/// `samplePeriod` seconds (the last interval ends exactly at the goal). The profile runs along a
/// path parameter in which no joint exceeds its velocity limit at full speed; its acceleration is
/// limited by the most demanding segment. Finite-difference velocities and accelerations of the
/// samples are then checked and the whole profile slowed until they respect the limits (the kinks
/// between segments show up there). A single waypoint gives a one-point trajectory.
Result<JointTrajectory> timeParameterize(const std::vector<std::vector<double>>& waypoints,
                                         const TimingLimits& limits, double samplePeriod);

/// Like timeParameterize, but stops at every waypoint where the path turns by more than
/// `cornerAngle` (rad, between successive segment directions scaled by the velocity limits) and
/// times the pieces between such corners separately: a sampled path with a few sharp corners
/// (a sampling planner's) is not slowed down as a whole by its corners.
Result<JointTrajectory> timeParameterizeWithStops(
    const std::vector<std::vector<double>>& waypoints, const TimingLimits& limits,
    double samplePeriod, double cornerAngle = 0.02);

/// Largest ratio of finite-difference velocity to its limit, and of acceleration to its limit,
/// over the samples (from and to rest), the way a controller checks a trajectory.
std::pair<double, double> limitRatios(const JointTrajectory& trajectory,
                                      const TimingLimits& limits);

}  // namespace pdk::motion
