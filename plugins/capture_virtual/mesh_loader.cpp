#include "plugins/capture_virtual/mesh_loader.hpp"

#include "engine/geometry/mesh_loader.hpp"

namespace pdk::capture_virtual {

Result<TriangleMesh> loadMesh(const std::filesystem::path& path, double scale,
                              const std::string& what) {
  auto soup = geometry::loadTriangleMesh(path, scale, what);
  if (!soup) return std::unexpected(soup.error());
  TriangleMesh mesh;
  mesh.vertices.reserve(soup->vertices.size());
  for (const auto& v : soup->vertices) mesh.vertices.push_back(v.cast<float>());
  mesh.triangles = std::move(soup->triangles);
  return mesh;
}

}  // namespace pdk::capture_virtual
