#pragma once
// The grey image of a 2D GenICam buffer: Mono8 as it is, Mono10 / Mono12 / Mono16 (unpacked,
// 16 bits per pixel) reduced to their 8 most significant bits, since frames carry Gray8.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "engine/core/error.hpp"
#include "engine/core/image.hpp"

namespace pdk::capture_genicam {

/// Significant bits per pixel of a monochrome pixel format name (Mono8 -> 8, Mono12 -> 12), or 0
/// for a format this decoder does not read.
int monoBits(std::string_view pixelFormat);

/// The Gray8 image of a monochrome buffer of width * height pixels; FormatError when the buffer
/// has the wrong size, Unsupported for a format monoBits() does not know.
Result<Image> decodeMono(std::span<const std::uint8_t> data, std::size_t width,
                         std::size_t height, std::string_view pixelFormat);

}  // namespace pdk::capture_genicam
