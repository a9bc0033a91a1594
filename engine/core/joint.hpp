#pragma once
// Robot joint values and timed trajectories.

#include <string>
#include <vector>

namespace pdk {

/// Joint positions (rad or m) and optional velocities of a robot.
struct JointState {
  std::vector<double> positions;
  std::vector<double> velocities;  ///< empty or same size as positions
};

/// One waypoint of a trajectory.
struct TrajectoryPoint {
  std::vector<double> positions;
  std::vector<double> velocities;
  double timeFromStart = 0;  ///< seconds
};

/// A timed joint-space trajectory, ready to execute.
struct JointTrajectory {
  std::vector<std::string> jointNames;
  std::vector<TrajectoryPoint> points;

  bool empty() const { return points.empty(); }
  double duration() const { return points.empty() ? 0.0 : points.back().timeFromStart; }
  /// Positions at time t by linear interpolation between waypoints (clamped to the ends).
  std::vector<double> positionsAt(double t) const;
};

}  // namespace pdk
