#pragma once
// A strict check of a PCD file's header before PCL reads it: PCL's reader crashes on some
// malformed headers (no FIELDS line, for one) instead of returning an error.

#include <filesystem>

#include "engine/core/error.hpp"

namespace pdk::io {

/// FormatError naming the problem when the header of `path` is not a complete, consistent PCD
/// header (FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, POINTS, DATA).
Status checkPcdHeader(const std::filesystem::path& path);

}  // namespace pdk::io
