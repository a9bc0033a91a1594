#pragma once
// A uniform hash grid over a point set: radius and nearest-neighbour queries for localizers,
// cheaper to build than a kd-tree and as fast for the fixed radii ICP and voting use.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace pdk::plugins::localization_common {

/// Points bucketed into cubic cells of a fixed edge; queries visit the cells a sphere touches.
class PointGrid {
 public:
  PointGrid() = default;
  /// Indexes `points` (kept by reference: they must outlive the grid) with cells of `cellSize` m.
  PointGrid(const std::vector<Eigen::Vector3f>& points, float cellSize);

  /// Indices of the points within `radius` of `centre` (appended to `out`, which is cleared).
  void radius(const Eigen::Vector3f& centre, float radius, std::vector<std::uint32_t>& out) const;
  /// Index of the nearest point within `maxDistance`, or -1.
  std::int64_t nearest(const Eigen::Vector3f& centre, float maxDistance) const;
  bool empty() const { return points_ == nullptr || points_->empty(); }
  const std::vector<Eigen::Vector3f>& points() const { return *points_; }

 private:
  // Inline: the queries' hot path.
  static std::uint64_t key(int x, int y, int z) {
    // 21 bits per axis, offset so negative cells pack too.
    constexpr std::int64_t kOffset = 1 << 20;
    return (static_cast<std::uint64_t>(x + kOffset) << 42) |
           (static_cast<std::uint64_t>(y + kOffset) << 21) |
           static_cast<std::uint64_t>(z + kOffset);
  }
  static int floorToInt(float x) {
    // Truncation of a shifted value (exact in double over the keys' range): std::floor is a
    // library call without SSE4.1.
    constexpr int kShift = 1 << 20;
    return static_cast<int>(static_cast<double>(x) + kShift) - kShift;
  }
  Eigen::Vector3i cellOf(const Eigen::Vector3f& p) const {
    return {floorToInt(p.x() * inverseCell_), floorToInt(p.y() * inverseCell_),
            floorToInt(p.z() * inverseCell_)};
  }

  const std::vector<Eigen::Vector3f>* points_ = nullptr;
  float cell_ = 1, inverseCell_ = 1;
  // Cell key -> [begin, end) in order_, in an open-addressing table (linear probing, a power
  // of two of slots, at most half full): the queries' hot path, twice as fast as a std map.
  struct Slot {
    std::uint64_t key = ~std::uint64_t{0};  // all ones: free (real keys use 63 bits)
    std::uint32_t begin = 0, end = 0;
  };
  const Slot* find(std::uint64_t key) const {
    if (slots_.empty()) return nullptr;
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);;
         i = (i + 1) & mask) {
      const Slot& s = slots_[i];
      if (s.key == key) return &s;
      if (s.key == ~std::uint64_t{0}) return nullptr;
    }
  }
  /// Calls `visit(index, squaredDistance)` for every point in the cells the cube of half-edge
  /// `reach` around `centre` touches.
  template <class Visit>
  void visitNear(const Eigen::Vector3f& centre, float reach, Visit&& visit) const {
    const auto lo = cellOf(centre - Eigen::Vector3f::Constant(reach));
    const auto hi = cellOf(centre + Eigen::Vector3f::Constant(reach));
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z) {
          const Slot* cell = find(key(x, y, z));
          if (cell == nullptr) continue;
          for (std::uint32_t k = cell->begin; k < cell->end; ++k)
            visit(order_[k], (sorted_[k] - centre).squaredNorm());
        }
  }

  std::vector<Slot> slots_;
  int shift_ = 64;
  std::vector<std::uint32_t> order_;
  std::vector<Eigen::Vector3f> sorted_;  // the points in order_: a cell's points lie together
};

}  // namespace pdk::plugins::localization_common
