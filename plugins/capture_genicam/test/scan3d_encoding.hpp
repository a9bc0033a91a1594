#pragma once
// Test helpers: a known cloud written as a GenICam 3D buffer, the inverse of what
// scan3d_decoding reads, so decoding is checked by a round trip.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "engine/core/point_cloud.hpp"
#include "plugins/capture_genicam/scan3d_decoding.hpp"

namespace pdk::capture_genicam::test {

/// Coord3D_C16: each valid point's depth quantized to raw = round((z / unit - offset) / scale);
/// invalid points get the invalid value.
inline std::vector<std::uint8_t> encodeCoord3dC16(const PointCloud& cloud,
                                                  const Scan3dParameters& p) {
  std::vector<std::uint8_t> out(cloud.size() * 2);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    long raw = std::lround(p.invalidDataValue);
    if (cloud.isValid(i))
      raw = std::lround((cloud.points[i].z() / p.metresPerUnit - p.c.offset) / p.c.scale);
    out[2 * i] = static_cast<std::uint8_t>(raw & 0xff);
    out[2 * i + 1] = static_cast<std::uint8_t>((raw >> 8) & 0xff);
  }
  return out;
}

/// Coord3D_ABC32f: each valid point's coordinates as raw = (x / unit - offset) / scale; invalid
/// points get the invalid value in all three.
inline std::vector<std::uint8_t> encodeCoord3dAbc32f(const PointCloud& cloud,
                                                     const Scan3dParameters& p) {
  std::vector<std::uint8_t> out(cloud.size() * 12);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    float raw[3];
    const CoordinateTransform* transforms[3] = {&p.a, &p.b, &p.c};
    for (int k = 0; k < 3; ++k)
      raw[k] = cloud.isValid(i) ? static_cast<float>((cloud.points[i][k] / p.metresPerUnit -
                                                      transforms[k]->offset) /
                                                     transforms[k]->scale)
                                : static_cast<float>(p.invalidDataValue);
    std::memcpy(out.data() + 12 * i, raw, sizeof(raw));
  }
  return out;
}

}  // namespace pdk::capture_genicam::test
