#pragma once
// A strict check of a PCD file's header before PCL reads it: PCL's reader crashes on some
// malformed headers (no FIELDS line, for one) instead of returning an error.

#include <filesystem>

#include <optional>

#include "engine/core/error.hpp"
#include "engine/core/pose.hpp"

namespace pdk::io {

/// FormatError naming the problem when the header of `path` is not a complete, consistent PCD
/// header (FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, POINTS, DATA).
Status checkPcdHeader(const std::filesystem::path& path);

/// The sensor pose in the cloud's frame from the header's VIEWPOINT line (tx ty tz qw qx qy qz,
/// translation in the file's unit times `toMetres`); nullopt when the file has none or the PCD
/// default (0 0 0 1 0 0 0), which every writer puts there whatever the sensor was, so it says
/// nothing. FormatError for a VIEWPOINT that is not seven numbers with a unit quaternion.
Result<std::optional<Pose>> readPcdViewpoint(const std::filesystem::path& path,
                                             double toMetres = 1.0);

}  // namespace pdk::io
