#pragma once
// Decoding of the GenICam 3D pixel formats into the engine's point cloud, as the GenICam
// standard features (SFNC "Scan3d") describe them: Coord3D_C16, a depth map of 16-bit values of
// coordinate C along the optical axis, and Coord3D_ABC32f, a point map of three floats per
// pixel. Pure functions on a buffer, so they are tested without a camera.

#include <cstddef>
#include <cstdint>
#include <span>

#include "engine/core/camera.hpp"
#include "engine/core/error.hpp"
#include "engine/core/image.hpp"
#include "engine/core/point_cloud.hpp"

namespace pdk::capture_genicam {

/// One coordinate's transfer (Scan3dCoordinateScale / Scan3dCoordinateOffset of the coordinate
/// Scan3dCoordinateSelector names): value in the device's distance unit = raw * scale + offset.
struct CoordinateTransform {
  double scale = 1.0;
  double offset = 0.0;
};

/// What the Scan3d features say about a 3D buffer.
struct Scan3dParameters {
  CoordinateTransform a, b, c;    ///< CoordinateA (X), CoordinateB (Y), CoordinateC (Z)
  double metresPerUnit = 0.001;   ///< Scan3dDistanceUnit: Millimeter is 0.001
  bool invalidDataFlag = false;   ///< Scan3dInvalidDataFlag: invalidDataValue marks no measurement
  double invalidDataValue = 0.0;  ///< Scan3dInvalidDataValue, a raw value of coordinate C
};

/// A decoded 3D buffer: the organized cloud in metres in the camera frame (NaN where a pixel
/// holds no measurement) and the depth image (Depth32F, metres, 0 where none).
struct Decoded3D {
  PointCloud cloud;
  Image depth;
};

/// Coord3D_C16: `data` holds width * height little-endian uint16 raw values of coordinate C.
/// Depth z = (raw * c.scale + c.offset) * metresPerUnit, and the point is z times the pinhole ray
/// of its pixel, so `intrinsics` must be valid and of the buffer's size. A pixel is invalid when
/// the flag is set and its raw value is the invalid value, or when z <= 0 (at or behind the
/// camera). FormatError when the buffer is not width * height * 2 bytes.
Result<Decoded3D> decodeCoord3dC16(std::span<const std::uint8_t> data, std::size_t width,
                                   std::size_t height, const Scan3dParameters& parameters,
                                   const CameraIntrinsics& intrinsics);

/// Coord3D_ABC32f: `data` holds width * height points of three little-endian floats (A, B, C),
/// each transformed by its coordinate's scale and offset, then by metresPerUnit. A pixel is
/// invalid when the flag is set and C is the invalid value, when any coordinate is not finite,
/// or when z <= 0. FormatError when the buffer is not width * height * 12 bytes.
Result<Decoded3D> decodeCoord3dAbc32f(std::span<const std::uint8_t> data, std::size_t width,
                                      std::size_t height, const Scan3dParameters& parameters);

}  // namespace pdk::capture_genicam
