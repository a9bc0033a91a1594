#pragma once
// What a frame shows of the bin itself, without any part model: where its floor was measured,
// how noisy the sensor is there, and how much surface stands above the floor. The runner uses it
// to tell an empty bin from parts the localizer did not recognise; localizers use the floor
// estimate to cut the floor and nothing of the parts lying on it.

#include <cstddef>
#include <optional>
#include <string>

#include "engine/cell/cell.hpp"
#include "engine/core/frame.hpp"

namespace pdk::perception {

/// The bin floor as the sensor measured it, in the bin frame (z up from the nominal floor).
struct FloorEstimate {
  std::size_t points = 0;  ///< points used for the fit (inside the band around the floor)
  /// Measured floor: z = offset + slopeX * x + slopeY * y (m, bin frame).
  double offset = 0, slopeX = 0, slopeY = 0;
  double sigma = 0;  ///< m: robust standard deviation of the floor points about the plane
  /// Height of the fitted floor at (x, y) of the bin frame.
  double heightAt(double x, double y) const { return offset + slopeX * x + slopeY * y; }
};

/// How the floor is looked for.
struct FloorOptions {
  double band = 0.01;           ///< m: points within this of the nominal floor are fitted
  double wallMargin = 0.01;     ///< m: points this close to a wall are left out
  std::size_t minPoints = 500;  ///< fewer floor points: no estimate (a full bin hides its floor)
};

/// Fits the floor plane to the frame's points near the bin's nominal floor (least squares,
/// then again on the points within 3 sigma of the first fit; sigma from the median absolute
/// residual). nullopt when the cell has no bin or too little floor is visible.
std::optional<FloorEstimate> estimateFloor(const Frame& frame, const cell::Bin& bin,
                                           const FloorOptions& options = {});

/// What stands above the floor inside the bin.
struct BinOccupancy {
  bool measured = false;       ///< false: no bin in the cell or no point of the frame inside it
  bool occupied = false;       ///< raisedArea >= the options' minArea
  std::size_t binPoints = 0;   ///< frame points inside the bin's footprint
  std::size_t raisedPoints = 0;///< those above the floor by more than `threshold`
  /// m^2: footprint of the grid cells (seen from above) that hold at least `minCellPoints`
  /// raised points; stray noise points do not add up to an area this way, whatever the sensor.
  double raisedArea = 0;
  double threshold = 0;        ///< m above the measured floor that counts as raised
  std::optional<FloorEstimate> floor;
  /// One sentence for logs and reports: what was measured and what it means.
  std::string describe() const;
};

struct OccupancyOptions {
  FloorOptions floor;
  double noiseFactor = 4;        ///< raised means above the floor by this many sigma ...
  double minThreshold = 0.001;   ///< m: ... and at least this
  double fallbackThreshold = 0.005;  ///< m above the nominal floor when no floor is visible
  double aboveRim = 0.3;         ///< m above the rim still counted (parts sticking out)
  double minArea = 4e-4;         ///< m^2 of raised surface that mean "not empty" (20 x 20 mm)
  double cellSize = 0.005;       ///< m: grid cell edge of the area count
  int minCellPoints = 3;         ///< raised points a cell needs to count
};

/// Measures the raised surface in the bin from the frame's cloud (camera frame, any order).
BinOccupancy measureBinOccupancy(const Frame& frame, const cell::Bin& bin,
                                 const OccupancyOptions& options = {});

}  // namespace pdk::perception
