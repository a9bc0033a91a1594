#pragma once
// Reads CAD meshes (STL, OBJ, PLY and whatever else assimp reads) into a triangle soup in metres.

#include <filesystem>
#include <string>

#include "engine/core/error.hpp"
#include "plugins/capture_virtual/triangle_mesh.hpp"

namespace pdk::capture_virtual {

/// Loads every triangle of `path` (node transforms applied, identical vertices merged) and scales
/// it by `scale` (mesh units to metres). `what` names the file's role in errors, e.g.
/// "cell.part.mesh". NotFound when the file is missing, FormatError when assimp cannot read it or
/// it holds no triangles.
Result<TriangleMesh> loadMesh(const std::filesystem::path& path, double scale,
                              const std::string& what);

}  // namespace pdk::capture_virtual
