#include "engine/core/joint.hpp"

#include <algorithm>

namespace pdk {

std::vector<double> JointTrajectory::positionsAt(double t) const {
  if (points.empty()) return {};
  if (t <= points.front().timeFromStart) return points.front().positions;
  if (t >= points.back().timeFromStart) return points.back().positions;
  const auto next = std::upper_bound(points.begin(), points.end(), t, [](double value, const auto& p) {
    return value < p.timeFromStart;
  });
  const auto& b = *next;
  const auto& a = *(next - 1);
  const double span = b.timeFromStart - a.timeFromStart;
  const double s = span > 0 ? (t - a.timeFromStart) / span : 1.0;
  std::vector<double> q(a.positions.size());
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = a.positions[i] + s * (b.positions[i] - a.positions[i]);
  return q;
}

}  // namespace pdk
