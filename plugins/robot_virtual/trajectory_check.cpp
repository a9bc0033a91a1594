#include "plugins/robot_virtual/trajectory_check.hpp"

#include <cmath>
#include <cstdio>

#include "engine/core/text.hpp"

namespace pdk::plugins {

Status checkTrajectory(const JointTrajectory& trajectory, const TrajectoryLimits& limits) {
  const auto& names = limits.jointNames;
  const std::size_t n = names.size();
  const auto& points = trajectory.points;
  if (points.empty()) return fail(ErrorCode::InvalidInput, "the trajectory has no points");
  if (!trajectory.jointNames.empty()) {
    if (trajectory.jointNames.size() != n)
      return fail(ErrorCode::InvalidInput,
                  formatText("the trajectory names %zu joints, the robot has %zu",
                       trajectory.jointNames.size(), n));
    for (std::size_t i = 0; i < n; ++i)
      if (trajectory.jointNames[i] != names[i])
        return fail(ErrorCode::InvalidInput,
                    formatText("trajectory joint %zu is '%s', the robot's is '%s'", i + 1,
                         trajectory.jointNames[i].c_str(), names[i].c_str()));
  }
  const bool haveLimits = limits.limits.size() == n;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto& p = points[k];
    if (p.positions.size() != n)
      return fail(ErrorCode::InvalidInput,
                  formatText("trajectory point %zu has %zu joint values, the robot has %zu joints", k,
                       p.positions.size(), n));
    if (!std::isfinite(p.timeFromStart) || p.timeFromStart < 0)
      return fail(ErrorCode::InvalidInput,
                  formatText("trajectory point %zu has an invalid time %g s", k, p.timeFromStart));
    if (k > 0 && p.timeFromStart < points[k - 1].timeFromStart)
      return fail(ErrorCode::InvalidInput,
                  formatText("trajectory point %zu goes back in time (%.6f s after %.6f s)", k,
                       p.timeFromStart, points[k - 1].timeFromStart));
    for (std::size_t i = 0; i < n; ++i) {
      const double q = p.positions[i];
      if (!std::isfinite(q))
        return fail(ErrorCode::InvalidInput,
                    formatText("trajectory point %zu: joint '%s' is not finite", k, names[i].c_str()));
      if (haveLimits) {
        const auto& l = limits.limits[i];
        if (l.hasPositionLimits && (q < l.lower - 1e-6 || q > l.upper + 1e-6))
          return fail(ErrorCode::InvalidInput,
                      formatText("trajectory point %zu (t = %.3f s): joint '%s' = %.5f is outside its "
                           "limits [%.5f, %.5f]",
                           k, p.timeFromStart, names[i].c_str(), q, l.lower, l.upper));
      }
    }
  }
  if (limits.current.size() == n)
    for (std::size_t i = 0; i < n; ++i) {
      const double offset = points.front().positions[i] - limits.current[i];
      if (std::abs(offset) > limits.startTolerance)
        return fail(
            ErrorCode::InvalidInput,
            formatText("the trajectory starts at joint '%s' = %.5f rad but the robot is at "
                 "%.5f rad (%.5f apart, tolerance %.5f): plan from the robot's current state",
                 names[i].c_str(), points.front().positions[i], limits.current[i], offset,
                 limits.startTolerance));
    }
  if (!haveLimits) return {};

  // Segment velocities; segments without duration must not move.
  struct Segment {
    double dt;
    std::vector<double> v;
  };
  std::vector<Segment> segments;
  for (std::size_t k = 1; k < points.size(); ++k) {
    const double dt = points[k].timeFromStart - points[k - 1].timeFromStart;
    Segment s{dt, std::vector<double>(n, 0.0)};
    for (std::size_t i = 0; i < n; ++i) {
      const double dq = points[k].positions[i] - points[k - 1].positions[i];
      if (dt <= 0) {
        if (std::abs(dq) > 1e-9)
          return fail(ErrorCode::InvalidInput,
                      formatText("trajectory points %zu and %zu share the time %.6f s but joint '%s' "
                           "moves %.5f between them",
                           k - 1, k, points[k].timeFromStart, names[i].c_str(), dq));
        continue;
      }
      s.v[i] = dq / dt;
      const double vmax = limits.limits[i].velocity;
      if (std::abs(s.v[i]) > vmax * (1 + limits.relativeTolerance) + 1e-9)
        return fail(ErrorCode::InvalidInput,
                    formatText("trajectory segment %zu (t = %.3f s): joint '%s' moves at %.4f rad/s, its "
                         "velocity limit is %.4f rad/s; plan with a lower speed scale",
                         k, points[k - 1].timeFromStart, names[i].c_str(), std::abs(s.v[i]), vmax));
    }
    if (dt > 0) segments.push_back(std::move(s));
  }
  // Accelerations between neighbouring segments, starting from and ending at rest.
  for (std::size_t k = 0; k <= segments.size(); ++k) {
    const double dtPrev = k > 0 ? segments[k - 1].dt : 0.0;
    const double dtNext = k < segments.size() ? segments[k].dt : 0.0;
    const double span = 0.5 * (dtPrev + dtNext);
    if (span <= 0) continue;
    for (std::size_t i = 0; i < n; ++i) {
      const double vPrev = k > 0 ? segments[k - 1].v[i] : 0.0;
      const double vNext = k < segments.size() ? segments[k].v[i] : 0.0;
      const double a = (vNext - vPrev) / span;
      const double amax = limits.limits[i].acceleration;
      if (amax > 0 && std::abs(a) > amax * (1 + limits.relativeTolerance) + 1e-9)
        return fail(ErrorCode::InvalidInput,
                    formatText("trajectory %s: joint '%s' accelerates at %.3f rad/s^2, its acceleration "
                         "limit is %.3f rad/s^2; plan with a lower speed scale",
                         k == 0                 ? "start"
                         : k == segments.size() ? "end"
                                                : formatText("waypoint %zu", k).c_str(),
                         names[i].c_str(), std::abs(a), amax));
    }
  }
  return {};
}

JointTrajectory retimed(const JointTrajectory& trajectory, double factor) {
  JointTrajectory out = trajectory;
  for (auto& p : out.points) {
    p.timeFromStart /= factor;
    for (auto& v : p.velocities) v *= factor;
  }
  return out;
}

}  // namespace pdk::plugins
