#include "engine/perception/floor_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace pdk::perception {

namespace {

constexpr double kMadToSigma = 1.4826;  // MAD of a normal distribution -> its sigma
constexpr double kBinWidth = 1e-4;      // m: histogram of heights for the starting peak

double medianOf(std::vector<double>& v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

/// Median and MAD-based sigma of the heights within `window` of `centre`; count 0 when none.
struct Robust {
  double median = 0, sigma = 0;
  std::size_t count = 0;
};
Robust robustAround(const std::vector<double>& heights, double centre, double window) {
  std::vector<double> near;
  for (const double h : heights)
    if (std::abs(h - centre) <= window) near.push_back(h);
  Robust r;
  r.count = near.size();
  if (near.empty()) return r;
  r.median = medianOf(near);
  for (double& h : near) h = std::abs(h - r.median);
  r.sigma = kMadToSigma * medianOf(near);
  return r;
}

/// The lowest height whose smoothed histogram count is the highest within 1 mm and at least a
/// third of the highest overall: the floor, where parts lying on it form stronger peaks a few mm higher. A peak in
/// the outer millimetre of the band is the tail of a surface outside it: none when only those.
std::optional<double> lowestStrongPeak(const std::vector<double>& heights, double halfWidth) {
  const int bins = static_cast<int>(std::ceil(2 * halfWidth / kBinWidth)) + 1;
  std::vector<double> count(static_cast<std::size_t>(bins), 0.0);
  for (const double h : heights) {
    const int b = std::clamp(static_cast<int>((h + halfWidth) / kBinWidth), 0, bins - 1);
    count[static_cast<std::size_t>(b)] += 1;
  }
  // A 1 mm box filter: a few noise sigmas wide, narrower than the 2 mm sheet of a part.
  constexpr int kHalfBox = 5;
  std::vector<double> smooth(count.size(), 0.0);
  for (int b = 0; b < bins; ++b)
    for (int d = std::max(0, b - kHalfBox); d <= std::min(bins - 1, b + kHalfBox); ++d)
      smooth[static_cast<std::size_t>(b)] += count[static_cast<std::size_t>(d)];
  const int edge = std::min(2 * kHalfBox, bins / 2);
  const double highest = *std::max_element(smooth.begin() + edge, smooth.end() - edge);
  for (int b = edge; b < bins - edge; ++b) {
    const double c = smooth[static_cast<std::size_t>(b)];
    if (!(c > 0 && c >= highest / 3)) continue;
    // A peak: highest within 1 mm either side (the band's edges included).
    const auto from = smooth.begin() + (b - edge), to = smooth.begin() + (b + edge + 1);
    if (c >= *std::max_element(from, to)) return -halfWidth + (b + 0.5) * kBinWidth;
  }
  return std::nullopt;
}

}  // namespace

FloorEstimate estimateFloor(const PointCloud& cloud, const cell::Bin& bin,
                            const Pose& worldFromCamera, const FloorBandOptions& options) {
  FloorEstimate out;
  if (!(bin.innerSize.minCoeff() > 0)) return out;
  // The bin pose is the centre of the inner floor, +z up out of the bin.
  const Pose binFromCamera = bin.pose.inverse() * worldFromCamera;
  const Eigen::Matrix3f rotation = binFromCamera.linear().cast<float>();
  const Eigen::Vector3f translation = binFromCamera.translation().cast<float>();
  const float hx = static_cast<float>(0.5 * bin.innerSize.x() - options.wallMargin);
  const float hy = static_cast<float>(0.5 * bin.innerSize.y() - options.wallMargin);
  const float band = static_cast<float>(options.halfWidth);
  if (!(hx > 0 && hy > 0 && band > 0)) return out;
  std::vector<double> heights;
  const std::size_t stride = std::max<std::size_t>(1, options.stride);
  for (std::size_t i = 0; i < cloud.size(); i += stride) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!p.allFinite()) continue;
    const Eigen::Vector3f q = rotation * p + translation;
    if (std::abs(q.z()) <= band && std::abs(q.x()) <= hx && std::abs(q.y()) <= hy)
      heights.push_back(q.z());
  }
  if (heights.size() < options.minPoints) return out;
  // Start at the floor's peak, then twice: median and MAD of the points within three sigmas.
  const auto peak = lowestStrongPeak(heights, options.halfWidth);
  if (!peak) return out;
  Robust r = robustAround(heights, *peak, 1e-3);
  for (int round = 0; round < 2 && r.count > 0; ++round)
    r = robustAround(heights, r.median, std::max(3 * r.sigma, 3e-4));
  if (r.count < options.minPoints) return out;
  out.measured = true;
  out.offset = r.median;
  out.sigma = r.sigma;
  out.points = r.count;
  return out;
}

double floorCutHeight(const FloorEstimate& floor, const FloorCutOptions& options) {
  if (!floor.measured) return options.fallback;
  return floor.offset + std::max(options.sigmas * floor.sigma, options.minimum);
}

}  // namespace pdk::perception
