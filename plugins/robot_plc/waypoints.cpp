#include "plugins/robot_plc/waypoints.hpp"

#include <cmath>

#include "engine/core/text.hpp"

namespace pdk::plugins {

Status checkTrajectory(const JointTrajectory& t, const robot::RobotModel& model,
                       const std::vector<double>& current, double startTolerance,
                       double velocityTolerance) {
  const auto& names = model.jointNames();
  const std::size_t n = names.size();
  if (t.points.empty()) return fail(ErrorCode::InvalidInput, "the trajectory has no points");
  if (!t.jointNames.empty() && t.jointNames != names)
    return fail(ErrorCode::InvalidInput,
                "the trajectory's joints are not the robot's joints in the robot's order");
  const auto& limits = model.limits();
  for (std::size_t k = 0; k < t.points.size(); ++k) {
    const auto& p = t.points[k];
    if (p.positions.size() != n)
      return fail(ErrorCode::InvalidInput,
                  formatText("trajectory point %zu has %zu joint values, the robot has %zu", k,
                             p.positions.size(), n));
    if (!std::isfinite(p.timeFromStart) ||
        (k > 0 && p.timeFromStart < t.points[k - 1].timeFromStart))
      return fail(ErrorCode::InvalidInput,
                  formatText("trajectory point %zu has time %g s, before the point ahead of it",
                             k, p.timeFromStart));
    for (std::size_t i = 0; i < n; ++i) {
      const double q = p.positions[i];
      const auto& l = limits[i];
      if (!std::isfinite(q))
        return fail(ErrorCode::InvalidInput,
                    formatText("trajectory point %zu: joint '%s' is not a number", k,
                               names[i].c_str()));
      if (l.hasPositionLimits && (q < l.lower - 1e-9 || q > l.upper + 1e-9))
        return fail(ErrorCode::InvalidInput,
                    formatText("trajectory point %zu: joint '%s' at %.4f is outside its limits "
                               "%.4f..%.4f",
                               k, names[i].c_str(), q, l.lower, l.upper));
      if (k == 0 && std::abs(q - current[i]) > startTolerance)
        return fail(ErrorCode::InvalidInput,
                    formatText("the trajectory starts with joint '%s' at %.4f, the robot is at "
                               "%.4f; plan from where the robot is",
                               names[i].c_str(), q, current[i]));
      if (k > 0 && l.velocity > 0) {
        const double dt = p.timeFromStart - t.points[k - 1].timeFromStart;
        const double dq = std::abs(q - t.points[k - 1].positions[i]);
        if (dq > 0 && dq > l.velocity * (1 + velocityTolerance) * dt)
          return fail(ErrorCode::InvalidInput,
                      formatText("trajectory point %zu: joint '%s' moves at %.3f/s, faster than "
                                 "its velocity limit %.3f/s",
                                 k, names[i].c_str(), dt > 0 ? dq / dt : INFINITY, l.velocity));
      }
    }
  }
  return {};
}

std::vector<Waypoint> thinWaypoints(const JointTrajectory& t, double spacing) {
  std::vector<Waypoint> waypoints;
  double lastTime = t.points.front().timeFromStart;
  for (std::size_t k = 1; k < t.points.size(); ++k) {
    const auto& p = t.points[k];
    const bool last = k + 1 == t.points.size();
    if (!last && p.timeFromStart - lastTime < spacing) continue;
    waypoints.push_back({p.positions, p.timeFromStart - lastTime});
    lastTime = p.timeFromStart;
  }
  if (waypoints.empty()) waypoints.push_back({t.points.front().positions, 0.0});
  return waypoints;
}

}  // namespace pdk::plugins
