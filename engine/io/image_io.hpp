#pragma once
// Image files: PNG for Gray8, Gray16 and Rgb8; depth as a 16-bit PNG in 0.1 mm units (the BOP
// convention, depth_scale 0.1) or exactly as a 32-bit float TIFF in metres.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/core/image.hpp"

namespace pdk::io {

/// Millimetres per unit of a 16-bit depth PNG (BOP's depth_scale).
inline constexpr double kDepthScaleMm = 0.1;
/// Largest depth a 16-bit depth PNG can hold, metres (65535 * 0.1 mm).
inline constexpr double kMaxPngDepth = 65535 * kDepthScaleMm / 1000.0;

/// PNG bytes of a Gray8, Gray16 or Rgb8 image (Depth32F: use depthToPng16 first).
Result<std::vector<std::uint8_t>> encodePng(const Image& image);
/// An image from PNG bytes: 8-bit grey -> Gray8, 16-bit grey -> Gray16, 8-bit colour -> Rgb8
/// (alpha dropped); other layouts are Unsupported.
Result<Image> decodePng(const std::vector<std::uint8_t>& bytes,
                        const std::string& what = "PNG data");

/// Writes a PNG file through a temporary file and a rename.
Status writePng(const std::filesystem::path& path, const Image& image);
/// Reads a PNG file; NotFound when it does not exist, FormatError when it is not a valid PNG.
Result<Image> readPng(const std::filesystem::path& path);

/// Depth32F (metres) -> Gray16 in 0.1 mm units, rounded to nearest. Unknown (0, NaN, negative)
/// and depths beyond kMaxPngDepth become 0.
Result<Image> depthToPng16(const Image& depth);
/// Gray16 in 0.1 mm units -> Depth32F in metres (0 stays 0: unknown).
Result<Image> depthFromPng16(const Image& png16);

/// Depth as a 16-bit PNG in 0.1 mm units, and back.
Status writeDepthPng(const std::filesystem::path& path, const Image& depth);
Result<Image> readDepthPng(const std::filesystem::path& path);

/// Depth32F as a single-channel 32-bit float TIFF, bit for bit, and back.
Status writeDepthTiff(const std::filesystem::path& path, const Image& depth);
Result<Image> readDepthTiff(const std::filesystem::path& path);

}  // namespace pdk::io
