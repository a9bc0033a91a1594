#pragma once
// The bin floor as the sensor measured it in one frame: its level against the cell's nominal
// floor plane and the depth noise on it. A localizer then cuts only what lies within a few noise
// sigmas of the measured floor, so the lowest few millimetres of a part lying flat (its flanges,
// a thin plate) stay in the scene, where a fixed margin would have to be set for the worst case.

#include <cstddef>

#include "engine/cell/cell.hpp"
#include "engine/core/point_cloud.hpp"
#include "engine/core/pose.hpp"

namespace pdk::perception {

/// Which points are floor candidates.
struct FloorBandOptions {
  double halfWidth = 0.006;    ///< m: points this close to the nominal floor plane (either side)
  double wallMargin = 0.02;    ///< m: the footprint is the bin's floor inset this much from the walls
  std::size_t minPoints = 2000;  ///< fewer floor points than this: not measured
  std::size_t stride = 2;      ///< every stride-th point of the cloud is looked at
};

/// The measured floor, heights along the bin's +z (up, out of the bin).
struct FloorEstimate {
  bool measured = false;   ///< enough floor was visible; otherwise offset and sigma are 0
  double offset = 0;       ///< m: the floor's median height above the nominal floor plane
  double sigma = 0;        ///< m: robust depth noise on it (1.4826 x median absolute deviation)
  std::size_t points = 0;  ///< floor points the estimate rests on
};

/// Estimates the floor from the cloud's points (camera frame) in a thin band around the bin's
/// nominal floor, inside its footprint. Parts lying on the floor put their lowest faces in the
/// band too, always above the floor: the estimate starts at the lowest strong peak of the
/// heights and takes the median and MAD of the points within three sigmas of it. Not measured
/// when the cell has no bin or fewer than `minPoints` floor points are seen (a full bin).
FloorEstimate estimateFloor(const PointCloud& cloud, const cell::Bin& bin,
                            const Pose& worldFromCamera, const FloorBandOptions& options = {});

/// How a floor estimate becomes the height (m above the nominal floor) below which points are cut.
struct FloorCutOptions {
  double sigmas = 4;         ///< noise sigmas above the measured floor
  double minimum = 0.001;    ///< m: never closer to the measured floor than this
  double fallback = 0.005;   ///< m: above the nominal floor, when the floor was not measured
};

/// offset + max(sigmas x sigma, minimum) when measured, else fallback.
double floorCutHeight(const FloorEstimate& floor, const FloorCutOptions& options = {});

}  // namespace pdk::perception
