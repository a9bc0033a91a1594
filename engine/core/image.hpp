#pragma once
// A 2D image owned by the engine (grey, colour, 16-bit depth or float depth).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace pdk {

/// Pixel layout of an Image.
enum class PixelFormat {
  Gray8,    ///< 1 byte per pixel
  Rgb8,     ///< 3 bytes per pixel
  Gray16,   ///< 2 bytes per pixel, e.g. depth in 0.1 mm units
  Depth32F  ///< 4 bytes per pixel, depth in metres, 0 where unknown
};

/// Bytes per pixel of a format.
std::size_t bytesPerPixel(PixelFormat format);

/// A row-major image with tightly packed rows.
struct Image {
  std::size_t width = 0;
  std::size_t height = 0;
  PixelFormat format = PixelFormat::Gray8;
  std::vector<std::uint8_t> data;

  /// An image of the given size, zero-filled.
  static Image zeros(std::size_t width, std::size_t height, PixelFormat format);

  bool empty() const { return data.empty(); }
  /// Typed access to pixel (x, y); T must match the format's pixel size.
  template <class T>
  T at(std::size_t x, std::size_t y) const {
    T value;
    std::memcpy(&value, data.data() + (y * width + x) * sizeof(T), sizeof(T));
    return value;
  }
  template <class T>
  void set(std::size_t x, std::size_t y, T value) {
    std::memcpy(data.data() + (y * width + x) * sizeof(T), &value, sizeof(T));
  }
};

}  // namespace pdk
