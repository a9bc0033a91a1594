#pragma once
// The part and environment meshes as the renderer and physics use them (float vertices, metres),
// read by the engine's mesh loader (engine/geometry/mesh_loader.hpp).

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
