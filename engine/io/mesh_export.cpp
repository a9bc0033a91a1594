#include "engine/io/mesh_export.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <string>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <Eigen/Geometry>
#include <assimp/Importer.hpp>

#include "engine/geometry/part_geometry.hpp"
#include "engine/io/atomic_file.hpp"

namespace pdk::io {

namespace fs = std::filesystem;

namespace {

struct VertexKey {
  std::array<float, 6> v;
  bool operator<(const VertexKey& o) const {
    return std::memcmp(v.data(), o.v.data(), sizeof(v)) < 0;
  }
};

template <class T>
void append(std::vector<std::uint8_t>& out, const T& value) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
  out.insert(out.end(), p, p + sizeof(T));
}

}  // namespace

Result<IndexedMesh> loadIndexedMesh(const fs::path& path, double scale) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    return fail(ErrorCode::NotFound, "mesh file '" + path.string() + "' does not exist");
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_PreTransformVertices |
                                           aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    return fail(ErrorCode::FormatError,
                "cannot read the mesh '" + path.string() + "': " + importer.GetErrorString());
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  // STL "normals" are the facets': the face's own is as good and never garbage.
  const bool fileNormals = ext != ".stl";
  IndexedMesh mesh;
  std::map<VertexKey, std::uint32_t> index;
  const float s = static_cast<float>(scale);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;
      Eigen::Vector3f corner[3];
      for (int k = 0; k < 3; ++k) {
        const aiVector3D& v = am->mVertices[face.mIndices[k]];
        corner[k] = Eigen::Vector3f(v.x, v.y, v.z) * s;
      }
      Eigen::Vector3f faceNormal = (corner[1] - corner[0]).cross(corner[2] - corner[0]);
      if (faceNormal.squaredNorm() == 0) continue;  // degenerate triangle
      faceNormal.normalize();
      std::array<std::uint32_t, 3> tri{};
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector3f n = faceNormal;
        if (fileNormals && am->HasNormals()) {
          const aiVector3D& an = am->mNormals[face.mIndices[k]];
          Eigen::Vector3f fileNormal(an.x, an.y, an.z);
          if (fileNormal.allFinite() && fileNormal.squaredNorm() > 1e-12f)
            n = fileNormal.normalized();
        }
        VertexKey key{{corner[k].x(), corner[k].y(), corner[k].z(), n.x(), n.y(), n.z()}};
        auto [it, inserted] =
            index.try_emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
        if (inserted) {
          mesh.vertices.push_back(corner[k]);
          mesh.normals.push_back(n);
        }
        tri[static_cast<std::size_t>(k)] = it->second;
      }
      mesh.faces.push_back(tri);
    }
  }
  if (mesh.faces.empty())
    return fail(ErrorCode::FormatError, "the mesh '" + path.string() + "' has no triangles");
  return mesh;
}

Status writePlyMesh(const fs::path& path, const IndexedMesh& mesh) {
  std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment PickingDK part model, millimetres\n"
      "element vertex " +
      std::to_string(mesh.vertices.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\n"
      "property float nx\nproperty float ny\nproperty float nz\n"
      "element face " +
      std::to_string(mesh.faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  std::vector<std::uint8_t> bytes(header.begin(), header.end());
  bytes.reserve(bytes.size() + mesh.vertices.size() * 24 + mesh.faces.size() * 13);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) append(bytes, mesh.vertices[i][k]);
    for (int k = 0; k < 3; ++k) append(bytes, mesh.normals[i][k]);
  }
  for (const auto& f : mesh.faces) {
    append(bytes, std::uint8_t{3});
    for (auto v : f) append(bytes, static_cast<std::int32_t>(v));
  }
  return writeBytesAtomic(path, bytes);
}

double meshDiameter(const std::vector<Eigen::Vector3f>& vertices) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(vertices.size());
  for (const auto& v : vertices) points.push_back(v.cast<double>());
  return geometry::diameter(std::move(points));
}

}  // namespace pdk::io
