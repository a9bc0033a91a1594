#pragma once
// What a frame shows standing in the bin, without any part model: the surface higher than the
// measured floor (engine/perception/floor_estimate.hpp) by more than the sensor's noise. The
// runner uses it to tell an empty bin from parts the localizer did not recognise.

#include <cstddef>
#include <string>

#include "engine/cell/cell.hpp"
#include "engine/core/frame.hpp"
#include "engine/perception/floor_estimate.hpp"

namespace pdk::perception {

/// What stands above the floor inside the bin.
struct BinOccupancy {
  bool measured = false;        ///< false: no bin in the cell or no point of the frame inside it
  bool occupied = false;        ///< raisedArea >= the options' minArea
  std::size_t binPoints = 0;    ///< frame points inside the bin's footprint
  std::size_t raisedPoints = 0; ///< those higher than `threshold`
  /// m^2: footprint of the grid cells (seen from above) that hold at least `minCellPoints`
  /// raised points; stray noise points do not add up to an area this way, whatever the sensor.
  double raisedArea = 0;
  double threshold = 0;         ///< m above the nominal floor that counts as raised
  FloorEstimate floor;
  /// One sentence for logs and reports: what was measured and what it means.
  std::string describe() const;
};

struct OccupancyOptions {
  double wallMargin = 0.01;  ///< m: points this close to a wall are left out
  /// Raised: more than `sigmas` noise sigmas above the measured floor, at least `minimum` above
  /// it; `fallback` above the nominal floor when too little floor is visible to measure.
  FloorCutOptions cut{4, 0.001, 0.005};
  double aboveRim = 0.3;     ///< m above the rim still counted (parts sticking out)
  double minArea = 4e-4;     ///< m^2 of raised surface that mean "not empty" (20 x 20 mm)
  double cellSize = 0.005;   ///< m: grid cell edge of the area count
  int minCellPoints = 3;     ///< raised points a cell needs to count
};

/// Measures the raised surface in the bin from the frame's cloud (camera frame, any order).
BinOccupancy measureBinOccupancy(const Frame& frame, const cell::Bin& bin,
                                 const OccupancyOptions& options = {});

}  // namespace pdk::perception
