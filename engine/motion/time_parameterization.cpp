#include "engine/motion/time_parameterization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdk::motion {

std::pair<double, double> limitRatios(const JointTrajectory& trajectory,
                                      const TimingLimits& limits) {
  const auto& points = trajectory.points;
  double velocityRatio = 0, accelerationRatio = 0;
  if (points.size() < 2) return {0, 0};
  const std::size_t n = points.front().positions.size();
  std::vector<double> previous(n, 0.0);
  double previousDt = 0;
  for (std::size_t k = 1; k <= points.size(); ++k) {
    const bool last = k == points.size();
    const double dt = last ? 0.0 : points[k].timeFromStart - points[k - 1].timeFromStart;
    if (!last && dt <= 0) continue;
    std::vector<double> v(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      if (!last) {
        v[i] = (points[k].positions[i] - points[k - 1].positions[i]) / dt;
        velocityRatio = std::max(velocityRatio, std::abs(v[i]) / limits.velocity[i]);
      }
      const double span = 0.5 * (previousDt + dt);
      if (span > 0)
        accelerationRatio = std::max(accelerationRatio,
                                     std::abs(v[i] - previous[i]) / span / limits.acceleration[i]);
    }
    previous = std::move(v);
    previousDt = dt;
  }
  return {velocityRatio, accelerationRatio};
}

Result<JointTrajectory> timeParameterize(const std::vector<std::vector<double>>& waypoints,
                                         const TimingLimits& limits, double samplePeriod) {
  if (waypoints.empty()) return fail(ErrorCode::InvalidInput, "no waypoints to time");
  const std::size_t n = waypoints.front().size();
  if (limits.velocity.size() != n || limits.acceleration.size() != n)
    return fail(ErrorCode::InvalidInput, "timing limits do not match the joint count");
  for (std::size_t i = 0; i < n; ++i)
    if (!(limits.velocity[i] > 0) || !(limits.acceleration[i] > 0))
      return fail(ErrorCode::InvalidInput,
                  "every joint needs positive velocity and acceleration limits");
  if (!(samplePeriod > 0))
    return fail(ErrorCode::InvalidInput, "the sample period must be positive");

  // Drop repeated waypoints; segment lengths are seconds at full speed of the slowest joint.
  std::vector<std::vector<double>> w{waypoints.front()};
  for (const auto& q : waypoints) {
    if (q.size() != n) return fail(ErrorCode::InvalidInput, "waypoints differ in joint count");
    double change = 0;
    for (std::size_t i = 0; i < n; ++i) change = std::max(change, std::abs(q[i] - w.back()[i]));
    if (change > 1e-12) w.push_back(q);
  }
  JointTrajectory out;
  if (w.size() == 1) {
    out.points.push_back({w.front(), std::vector<double>(n, 0.0), 0.0});
    return out;
  }
  std::vector<double> length, start{0.0};
  double accelerationBound = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    double L = 0;
    for (std::size_t i = 0; i < n; ++i)
      L = std::max(L, std::abs(w[k + 1][i] - w[k][i]) / limits.velocity[i]);
    for (std::size_t i = 0; i < n; ++i) {
      const double dq = std::abs(w[k + 1][i] - w[k][i]);
      if (dq > 0) accelerationBound = std::min(accelerationBound, limits.acceleration[i] * L / dq);
    }
    length.push_back(L);
    start.push_back(start.back() + L);
  }
  const double S = start.back();

  auto sample = [&](double s, double sdot, std::vector<double>& q, std::vector<double>& v) {
    std::size_t k = std::upper_bound(start.begin(), start.end(), s) - start.begin();
    k = std::clamp<std::size_t>(k, 1, length.size()) - 1;
    const double u = std::clamp((s - start[k]) / length[k], 0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      const double dq = w[k + 1][i] - w[k][i];
      q[i] = w[k][i] + u * dq;
      v[i] = dq / length[k] * sdot;
    }
  };

  double slowdown = 1.0;
  for (int attempt = 0; attempt < 40; ++attempt) {
    const double vmax = 1.0 / slowdown;
    const double amax = accelerationBound / (slowdown * slowdown);
    double ta, T, vpeak;
    if (S >= vmax * vmax / amax) {
      ta = vmax / amax;
      vpeak = vmax;
      T = S / vmax + ta;
    } else {
      ta = std::sqrt(S / amax);
      vpeak = amax * ta;
      T = 2 * ta;
    }
    const double cruise = T - 2 * ta;
    const int steps = std::max(1, static_cast<int>(std::ceil(T / samplePeriod - 1e-9)));
    out.points.clear();
    for (int j = 0; j <= steps; ++j) {
      const double t = j == steps ? T : T * j / steps;
      double s, sdot;
      if (t < ta) {
        s = 0.5 * amax * t * t;
        sdot = amax * t;
      } else if (t <= ta + cruise) {
        s = 0.5 * amax * ta * ta + vpeak * (t - ta);
        sdot = vpeak;
      } else {
        const double r = std::max(0.0, T - t);
        s = S - 0.5 * amax * r * r;
        sdot = amax * r;
      }
      TrajectoryPoint p{std::vector<double>(n), std::vector<double>(n), t};
      sample(j == steps ? S : std::min(s, S), sdot, p.positions, p.velocities);
      out.points.push_back(std::move(p));
    }
    out.points.back().positions = w.back();
    std::fill(out.points.back().velocities.begin(), out.points.back().velocities.end(), 0.0);
    const auto [vr, ar] = limitRatios(out, limits);
    if (vr <= 1.0 + 1e-6 && ar <= 1.0 + 1e-6) return out;
    slowdown *= std::max({vr, std::sqrt(ar), 1.0}) * 1.01;
  }
  return fail(ErrorCode::PlanningFailed,
              "the path could not be timed within the joint limits (its joint-space kinks are too "
              "sharp); use smaller interpolation steps");
}

Result<JointTrajectory> timeParameterizeWithStops(
    const std::vector<std::vector<double>>& waypoints, const TimingLimits& limits,
    double samplePeriod, double cornerAngle) {
  if (waypoints.size() < 3) return timeParameterize(waypoints, limits, samplePeriod);
  const std::size_t n = waypoints.front().size();
  if (limits.velocity.size() != n)
    return fail(ErrorCode::InvalidInput, "timing limits do not match the joint count");
  auto direction = [&](const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<double> d(n);
    double norm = 0;
    for (std::size_t i = 0; i < n; ++i) {
      d[i] = (b[i] - a[i]) / limits.velocity[i];
      norm += d[i] * d[i];
    }
    norm = std::sqrt(norm);
    for (auto& x : d) x = norm > 0 ? x / norm : 0;
    return d;
  };
  // Pieces between sharp corners.
  std::vector<std::vector<std::vector<double>>> pieces{{waypoints[0], waypoints[1]}};
  for (std::size_t k = 1; k + 1 < waypoints.size(); ++k) {
    if (waypoints[k].size() != n || waypoints[k + 1].size() != n)
      return fail(ErrorCode::InvalidInput, "waypoints differ in joint count");
    const auto in = direction(waypoints[k - 1], waypoints[k]);
    const auto out = direction(waypoints[k], waypoints[k + 1]);
    double dot = 0;
    for (std::size_t i = 0; i < n; ++i) dot += in[i] * out[i];
    const double turn = std::acos(std::clamp(dot, -1.0, 1.0));
    if (turn > cornerAngle) pieces.push_back({waypoints[k]});
    pieces.back().push_back(waypoints[k + 1]);
  }
  if (pieces.size() == 1) return timeParameterize(waypoints, limits, samplePeriod);
  JointTrajectory out;
  double offset = 0;
  for (const auto& piece : pieces) {
    auto timed = timeParameterize(piece, limits, samplePeriod);
    if (!timed) return timed;
    for (std::size_t j = out.points.empty() ? 0 : 1; j < timed->points.size(); ++j) {
      auto p = std::move(timed->points[j]);
      p.timeFromStart += offset;
      out.points.push_back(std::move(p));
    }
    offset = out.points.back().timeFromStart;
  }
  return out;
}

}  // namespace pdk::motion
