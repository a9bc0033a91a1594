#include "plugins/localization_common/point_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pdk::plugins::localization_common {

PointGrid::PointGrid(const std::vector<Eigen::Vector3f>& points, float cellSize)
    : points_(&points), cell_(cellSize), inverseCell_(1.0f / cellSize) {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
  keyed.reserve(points.size());
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    const auto c = cellOf(points[i]);
    keyed.emplace_back(key(c.x(), c.y(), c.z()), i);
  }
  std::sort(keyed.begin(), keyed.end());
  order_.resize(keyed.size());
  sorted_.resize(keyed.size());
  std::size_t cells = 0;
  for (std::size_t i = 0; i < keyed.size(); ++i)
    cells += i == 0 || keyed[i].first != keyed[i - 1].first;
  int bits = 4;
  while ((std::size_t{1} << bits) < 2 * cells) ++bits;
  shift_ = 64 - bits;
  slots_.assign(std::size_t{1} << bits, Slot{});
  const std::size_t mask = slots_.size() - 1;
  for (std::uint32_t i = 0; i < keyed.size();) {
    std::uint32_t j = i;
    while (j < keyed.size() && keyed[j].first == keyed[i].first) {
      order_[j] = keyed[j].second;
      sorted_[j] = points[keyed[j].second];
      ++j;
    }
    const std::uint64_t k = keyed[i].first;
    std::size_t slot = static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ull) >> shift_);
    while (slots_[slot].key != ~std::uint64_t{0}) slot = (slot + 1) & mask;
    slots_[slot] = {k, i, j};
    i = j;
  }
}

void PointGrid::radius(const Eigen::Vector3f& centre, float r,
                       std::vector<std::uint32_t>& out) const {
  out.clear();
  if (empty()) return;
  const float r2 = r * r;
  visitNear(centre, r, [&](std::uint32_t i, float d) {
    if (d <= r2) out.push_back(i);
  });
}

std::int64_t PointGrid::nearest(const Eigen::Vector3f& centre, float maxDistance) const {
  if (empty()) return -1;
  float best = maxDistance * maxDistance;
  std::int64_t bestIndex = -1;
  visitNear(centre, maxDistance, [&](std::uint32_t i, float d) {
    if (d <= best) {
      best = d;
      bestIndex = i;
    }
  });
  return bestIndex;
}

}  // namespace pdk::plugins::localization_common
