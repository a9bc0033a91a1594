#include "plugins/capture_genicam/gray_decoding.hpp"

#include <algorithm>
#include <string>

namespace pdk::capture_genicam {

int monoBits(std::string_view pixelFormat) {
  if (pixelFormat == "Mono8") return 8;
  if (pixelFormat == "Mono10") return 10;
  if (pixelFormat == "Mono12") return 12;
  if (pixelFormat == "Mono14") return 14;
  if (pixelFormat == "Mono16") return 16;
  return 0;
}

Result<Image> decodeMono(std::span<const std::uint8_t> data, std::size_t width,
                         std::size_t height, std::string_view pixelFormat) {
  const int bits = monoBits(pixelFormat);
  if (bits == 0)
    return fail(ErrorCode::Unsupported,
                "pixel format " + std::string(pixelFormat) +
                    " is not a monochrome format; use Mono8, Mono10, Mono12, Mono14 or Mono16");
  const std::size_t bytes = bits == 8 ? 1 : 2;
  if (width == 0 || height == 0 || data.size() != width * height * bytes)
    return fail(ErrorCode::FormatError,
                std::string(pixelFormat) + " buffer of " + std::to_string(data.size()) +
                    " bytes, expected " + std::to_string(width * height * bytes) + " for " +
                    std::to_string(width) + " x " + std::to_string(height) +
                    " pixels; the frame was cut short");
  Image image = Image::zeros(width, height, PixelFormat::Gray8);
  if (bytes == 1) {
    image.data.assign(data.begin(), data.end());
    return image;
  }
  const int shift = bits - 8;
  for (std::size_t i = 0; i < width * height; ++i) {
    const unsigned value = data[2 * i] | (static_cast<unsigned>(data[2 * i + 1]) << 8);
    image.data[i] = static_cast<std::uint8_t>(std::min(255u, value >> shift));
  }
  return image;
}

}  // namespace pdk::capture_genicam
