#pragma once
// Reads CAD meshes (STL, OBJ, PLY, COLLADA and whatever else assimp reads) into a triangle soup
// in metres: the one mesh reader of the engine and its plugins.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/core/error.hpp"

namespace pdk::geometry {

/// Vertices in metres and triangles as vertex indices (winding as in the file).
struct TriangleSoup {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

/// Loads every triangle of `path` (node transforms applied, identical vertices merged, points
/// and lines dropped) and scales it per axis by `scale` (mesh units to metres). `what` names the
/// file's role in errors, e.g. "cell.part.mesh". NotFound when the file is missing,
/// InvalidParameter for a scale that is not > 0, FormatError when assimp cannot read it or it
/// holds no triangles.
Result<TriangleSoup> loadTriangleMesh(const std::filesystem::path& path,
                                      const Eigen::Vector3d& scale, const std::string& what);

/// The same with one scale for all axes.
inline Result<TriangleSoup> loadTriangleMesh(const std::filesystem::path& path, double scale,
                                             const std::string& what) {
  return loadTriangleMesh(path, Eigen::Vector3d::Constant(scale), what);
}

}  // namespace pdk::geometry
