#include "engine/perception/bin_floor.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "engine/core/text.hpp"

namespace pdk::perception {

namespace {

bool hasBin(const cell::Bin& bin) { return bin.innerSize.minCoeff() > 0; }

/// The frame's valid points in the bin frame (x, y across the floor, z up from it) that lie
/// inside the footprint shrunk by `wallMargin`, with z between `zMin` and `zMax`.
std::vector<Eigen::Vector3d> pointsInBin(const Frame& frame, const cell::Bin& bin, double wallMargin,
                                         double zMin, double zMax) {
  const Eigen::Isometry3f binFromCamera = (bin.pose.inverse() * frame.worldFromCamera).cast<float>();
  const float hx = static_cast<float>(0.5 * bin.innerSize.x() - wallMargin);
  const float hy = static_cast<float>(0.5 * bin.innerSize.y() - wallMargin);
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : frame.cloud.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3f q = binFromCamera * p;
    if (std::abs(q.x()) <= hx && std::abs(q.y()) <= hy && q.z() >= zMin && q.z() <= zMax)
      out.push_back(q.cast<double>());
  }
  return out;
}

struct PlaneFit {
  Eigen::Vector3d coefficients = Eigen::Vector3d::Zero();  // offset, slopeX, slopeY
  double sigma = 0;
};

double residual(const PlaneFit& fit, const Eigen::Vector3d& p) {
  return p.z() - (fit.coefficients[0] + fit.coefficients[1] * p.x() + fit.coefficients[2] * p.y());
}

/// Least-squares plane z = a + b x + c y over `points` (those `use` accepts), sigma as
/// 1.4826 x the median absolute residual (robust to the parts' points in the band).
PlaneFit fitPlane(const std::vector<Eigen::Vector3d>& points, const std::vector<char>& use) {
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!use[i]) continue;
    const Eigen::Vector3d row(1.0, points[i].x(), points[i].y());
    ata += row * row.transpose();
    atb += row * points[i].z();
  }
  PlaneFit fit;
  fit.coefficients = ata.ldlt().solve(atb);
  std::vector<double> residuals;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (use[i]) residuals.push_back(std::abs(residual(fit, points[i])));
  auto mid = residuals.begin() + static_cast<std::ptrdiff_t>(residuals.size() / 2);
  std::nth_element(residuals.begin(), mid, residuals.end());
  fit.sigma = 1.4826 * *mid;
  return fit;
}

}  // namespace

std::optional<FloorEstimate> estimateFloor(const Frame& frame, const cell::Bin& bin,
                                           const FloorOptions& options) {
  if (!hasBin(bin)) return std::nullopt;
  const auto points = pointsInBin(frame, bin, options.wallMargin, -options.band, options.band);
  if (points.size() < options.minPoints) return std::nullopt;
  // The band also holds the lowest points of parts lying on the floor: the median-based sigma
  // of a first fit tells which points are floor, and the second fit uses only those.
  std::vector<char> use(points.size(), 1);
  PlaneFit fit = fitPlane(points, use);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    use[i] = std::abs(residual(fit, points[i])) <= 3 * fit.sigma + 1e-5;
    kept += use[i];
  }
  if (kept < options.minPoints) return std::nullopt;
  fit = fitPlane(points, use);
  FloorEstimate floor;
  floor.points = kept;
  floor.offset = fit.coefficients[0];
  floor.slopeX = fit.coefficients[1];
  floor.slopeY = fit.coefficients[2];
  floor.sigma = fit.sigma;
  return floor;
}

BinOccupancy measureBinOccupancy(const Frame& frame, const cell::Bin& bin,
                                 const OccupancyOptions& options) {
  BinOccupancy out;
  if (!hasBin(bin)) return out;
  const auto points = pointsInBin(frame, bin, options.floor.wallMargin, -options.floor.band,
                                  bin.innerSize.z() + options.aboveRim);
  out.binPoints = points.size();
  if (points.empty()) return out;
  out.measured = true;
  out.floor = estimateFloor(frame, bin, options.floor);
  out.threshold = out.floor ? std::max(options.minThreshold, options.noiseFactor * out.floor->sigma)
                            : options.fallbackThreshold;

  const double cell = options.cellSize;
  const double x0 = -0.5 * bin.innerSize.x(), y0 = -0.5 * bin.innerSize.y();
  const auto nx = static_cast<std::size_t>(std::ceil(bin.innerSize.x() / cell)) + 1;
  const auto ny = static_cast<std::size_t>(std::ceil(bin.innerSize.y() / cell)) + 1;
  std::vector<int> counts(nx * ny, 0);
  for (const auto& p : points) {
    const double floorZ = out.floor ? out.floor->heightAt(p.x(), p.y()) : 0.0;
    if (p.z() - floorZ <= out.threshold) continue;
    ++out.raisedPoints;
    const auto ix = std::min(nx - 1, static_cast<std::size_t>((p.x() - x0) / cell));
    const auto iy = std::min(ny - 1, static_cast<std::size_t>((p.y() - y0) / cell));
    ++counts[iy * nx + ix];
  }
  const auto cells = std::count_if(counts.begin(), counts.end(),
                                   [&](int n) { return n >= options.minCellPoints; });
  out.raisedArea = static_cast<double>(cells) * cell * cell;
  out.occupied = out.raisedArea >= options.minArea;
  return out;
}

std::string BinOccupancy::describe() const {
  if (!measured) return "the frame shows no point inside the bin, so its content is unknown";
  const std::string floorText =
      floor ? formatText("the floor measured %.1f mm from its nominal height (noise %.2f mm)",
                         floor->offset * 1e3, floor->sigma * 1e3)
            : std::string("too little of the floor is visible to measure it");
  return formatText("%.0f cm2 of surface stands more than %.1f mm above the floor (%zu of %zu "
                    "points in the bin); ",
                    raisedArea * 1e4, threshold * 1e3, raisedPoints, binPoints) +
         floorText;
}

}  // namespace pdk::perception
