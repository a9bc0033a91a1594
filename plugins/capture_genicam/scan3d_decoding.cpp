#include "plugins/capture_genicam/scan3d_decoding.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace pdk::capture_genicam {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

Status checkSize(std::span<const std::uint8_t> data, std::size_t width, std::size_t height,
                 std::size_t bytesPerPixel, const char* format) {
  if (width == 0 || height == 0)
    return fail(ErrorCode::FormatError,
                std::string(format) + " buffer of size 0: the camera sent an empty image");
  const std::size_t expected = width * height * bytesPerPixel;
  if (data.size() != expected)
    return fail(ErrorCode::FormatError,
                std::string(format) + " buffer of " + std::to_string(data.size()) +
                    " bytes, expected " + std::to_string(expected) + " for " +
                    std::to_string(width) + " x " + std::to_string(height) +
                    " pixels; the frame was cut short or the pixel format is not what the "
                    "camera announced");
  return {};
}

Decoded3D emptyResult(std::size_t width, std::size_t height) {
  Decoded3D out;
  out.cloud.width = width;
  out.cloud.height = height;
  out.cloud.points.assign(width * height, Eigen::Vector3f::Constant(kNaN));
  out.depth = Image::zeros(width, height, PixelFormat::Depth32F);
  return out;
}

void store(Decoded3D& out, std::size_t index, const Eigen::Vector3f& point) {
  out.cloud.points[index] = point;
  const float z = point.z();
  std::memcpy(out.depth.data.data() + index * sizeof(float), &z, sizeof(float));
}

}  // namespace

Result<Decoded3D> decodeCoord3dC16(std::span<const std::uint8_t> data, std::size_t width,
                                   std::size_t height, const Scan3dParameters& parameters,
                                   const CameraIntrinsics& intrinsics) {
  if (auto status = checkSize(data, width, height, 2, "Coord3D_C16"); !status)
    return std::unexpected(status.error());
  if (!intrinsics.isValid() || intrinsics.width != width || intrinsics.height != height)
    return fail(ErrorCode::InvalidInput,
                "Coord3D_C16 depth needs the camera's intrinsics for " + std::to_string(width) +
                    " x " + std::to_string(height) + " pixels, but they are " +
                    (intrinsics.isValid() ? "for " + std::to_string(intrinsics.width) + " x " +
                                                std::to_string(intrinsics.height)
                                          : std::string("missing")) +
                    "; give them in the cell's camera or use a camera that reports "
                    "Scan3dFocalLength and Scan3dPrincipalPoint");
  Decoded3D out = emptyResult(width, height);
  const double metresPerRaw = parameters.c.scale * parameters.metresPerUnit;
  const double metresOffset = parameters.c.offset * parameters.metresPerUnit;
  const auto invalidRaw = static_cast<long>(std::lround(parameters.invalidDataValue));
  for (std::size_t v = 0; v < height; ++v)
    for (std::size_t u = 0; u < width; ++u) {
      const std::size_t index = v * width + u;
      const std::uint16_t raw = static_cast<std::uint16_t>(data[2 * index] |
                                                           (data[2 * index + 1] << 8));
      if (parameters.invalidDataFlag && static_cast<long>(raw) == invalidRaw) continue;
      const double z = raw * metresPerRaw + metresOffset;
      if (!(z > 0)) continue;
      const Eigen::Vector3d point = z * intrinsics.ray(static_cast<double>(u),
                                                       static_cast<double>(v));
      store(out, index, point.cast<float>());
    }
  return out;
}

Result<Decoded3D> decodeCoord3dAbc32f(std::span<const std::uint8_t> data, std::size_t width,
                                      std::size_t height, const Scan3dParameters& parameters) {
  if (auto status = checkSize(data, width, height, 12, "Coord3D_ABC32f"); !status)
    return std::unexpected(status.error());
  Decoded3D out = emptyResult(width, height);
  const double unit = parameters.metresPerUnit;
  for (std::size_t index = 0; index < width * height; ++index) {
    float raw[3];
    std::memcpy(raw, data.data() + 12 * index, sizeof(raw));
    if (parameters.invalidDataFlag && static_cast<double>(raw[2]) == parameters.invalidDataValue)
      continue;
    const Eigen::Vector3d point{(raw[0] * parameters.a.scale + parameters.a.offset) * unit,
                                (raw[1] * parameters.b.scale + parameters.b.offset) * unit,
                                (raw[2] * parameters.c.scale + parameters.c.offset) * unit};
    if (!point.allFinite() || !(point.z() > 0)) continue;
    store(out, index, point.cast<float>());
  }
  return out;
}

}  // namespace pdk::capture_genicam
