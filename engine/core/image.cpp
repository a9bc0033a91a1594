#include "engine/core/image.hpp"

namespace pdk {

std::size_t bytesPerPixel(PixelFormat format) {
  switch (format) {
    case PixelFormat::Gray8: return 1;
    case PixelFormat::Rgb8: return 3;
    case PixelFormat::Gray16: return 2;
    case PixelFormat::Depth32F: return 4;
  }
  return 1;
}

Image Image::zeros(std::size_t width, std::size_t height, PixelFormat format) {
  Image image;
  image.width = width;
  image.height = height;
  image.format = format;
  image.data.assign(width * height * bytesPerPixel(format), 0);
  return image;
}

}  // namespace pdk
