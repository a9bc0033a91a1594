#include "engine/perception/bin_floor.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/core/text.hpp"

namespace pdk::perception {

BinOccupancy measureBinOccupancy(const Frame& frame, const cell::Bin& bin,
                                 const OccupancyOptions& options) {
  BinOccupancy out;
  if (!(bin.innerSize.minCoeff() > 0)) return out;
  out.floor = estimateFloor(frame.cloud, bin, frame.worldFromCamera);
  out.threshold = floorCutHeight(out.floor, options.cut);

  // The bin pose is the centre of the inner floor, +z up out of the bin.
  const Eigen::Isometry3f binFromCamera = (bin.pose.inverse() * frame.worldFromCamera).cast<float>();
  const double hx = 0.5 * bin.innerSize.x() - options.wallMargin;
  const double hy = 0.5 * bin.innerSize.y() - options.wallMargin;
  const double zMax = bin.innerSize.z() + options.aboveRim;
  const double cell = options.cellSize;
  const auto nx = static_cast<std::size_t>(std::ceil(2 * hx / cell)) + 1;
  const auto ny = static_cast<std::size_t>(std::ceil(2 * hy / cell)) + 1;
  std::vector<int> counts(nx * ny, 0);
  for (const auto& p : frame.cloud.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d q = (binFromCamera * p).cast<double>();
    if (std::abs(q.x()) > hx || std::abs(q.y()) > hy || q.z() > zMax || q.z() < -0.02) continue;
    ++out.binPoints;
    if (q.z() <= out.threshold) continue;
    ++out.raisedPoints;
    const auto ix = std::min(nx - 1, static_cast<std::size_t>((q.x() + hx) / cell));
    const auto iy = std::min(ny - 1, static_cast<std::size_t>((q.y() + hy) / cell));
    ++counts[iy * nx + ix];
  }
  out.measured = out.binPoints > 0;
  const auto cells = std::count_if(counts.begin(), counts.end(),
                                   [&](int n) { return n >= options.minCellPoints; });
  out.raisedArea = static_cast<double>(cells) * cell * cell;
  out.occupied = out.raisedArea >= options.minArea;
  return out;
}

std::string BinOccupancy::describe() const {
  if (!measured) return "the frame shows no point inside the bin, so its content is unknown";
  const std::string floorText =
      floor.measured ? formatText("the floor measured %.1f mm from its nominal height (noise %.2f mm)",
                                  floor.offset * 1e3, floor.sigma * 1e3)
                     : std::string("too little of the floor is visible to measure it");
  return formatText("%.0f cm2 of surface stands higher than %.1f mm above the floor (%zu of %zu "
                    "points in the bin); ",
                    raisedArea * 1e4, threshold * 1e3, raisedPoints, binPoints) +
         floorText;
}

}  // namespace pdk::perception
