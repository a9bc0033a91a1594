#pragma once
// Point cloud files: PCD (ascii, binary, binary_compressed) and PLY (ascii, binary), organized
// or not, with optional normals and intensity.
//
// Fields: x y z; normal_x normal_y normal_z (PLY also nx ny nz); intensity. Any numeric field
// type is read. Stored normals are renormalised when their length is not 1 (a unit normal is
// kept bit for bit); a zero or non-finite normal becomes NaN; a file whose normals are all
// zero gives a cloud without normals.

#include <filesystem>

#include "engine/core/error.hpp"
#include "engine/core/point_cloud.hpp"

namespace pdk::io {

/// Length unit of the coordinates in a file; the engine's clouds are always in metres.
enum class LengthUnit { Metres, Millimetres };

/// How a PCD file stores its data.
enum class PcdEncoding { Ascii, Binary, BinaryCompressed };

/// How a PLY file stores its data.
enum class PlyEncoding { Ascii, Binary };

/// Options for reading a cloud file.
struct CloudReadOptions {
  LengthUnit unit = LengthUnit::Metres;  ///< unit of the file's coordinates
};

/// Options for writing a cloud file.
struct CloudWriteOptions {
  LengthUnit unit = LengthUnit::Metres;  ///< unit the file's coordinates are written in
  PcdEncoding pcd = PcdEncoding::BinaryCompressed;
  PlyEncoding ply = PlyEncoding::Binary;
};

/// Parses "m"/"metres"/"mm"/"millimetres" (as the CLI and plugin parameters spell them).
Result<LengthUnit> lengthUnitFromString(const std::string& text);

/// Reads a .pcd or .ply file (chosen by extension). NotFound when it does not exist,
/// FormatError when it is truncated, malformed or has no x, y, z fields.
Result<PointCloud> readCloud(const std::filesystem::path& path,
                             const CloudReadOptions& options = {});
Result<PointCloud> readPcd(const std::filesystem::path& path, const CloudReadOptions& options = {});
Result<PointCloud> readPly(const std::filesystem::path& path, const CloudReadOptions& options = {});

/// Writes a .pcd or .ply file (chosen by extension) through a temporary file and a rename.
/// Only the fields the cloud has are written; ascii keeps every float exactly (9 digits).
Status writeCloud(const std::filesystem::path& path, const PointCloud& cloud,
                  const CloudWriteOptions& options = {});
Status writePcd(const std::filesystem::path& path, const PointCloud& cloud,
                const CloudWriteOptions& options = {});
Status writePly(const std::filesystem::path& path, const PointCloud& cloud,
                const CloudWriteOptions& options = {});

}  // namespace pdk::io
