#include "engine/geometry/mesh_loader.hpp"

#include <system_error>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

namespace pdk::geometry {

Result<TriangleSoup> loadTriangleMesh(const std::filesystem::path& path,
                                      const Eigen::Vector3d& scale, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    return fail(ErrorCode::NotFound, what + ": mesh file '" + path.string() +
                                         "' does not exist; check the path (it is relative to "
                                         "the cell's data folder)");
  if (!(scale.array() > 0).all())
    return fail(ErrorCode::InvalidParameter,
                what + ": mesh scale must be > 0 (mesh units to metres, 0.001 for millimetres)");

  Assimp::Importer importer;
  // Points and lines are of no use to a renderer, a physics engine or a collision checker.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // Normals, colours and texture coordinates go before vertices are joined: STL's per-face
  // normals would otherwise keep every corner apart and leave the mesh without shared edges.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS);
  // COLLADA files keep their own axes, as in ROS (RViz, MoveIt): assimp would otherwise turn a
  // Z_UP file onto Y up, and a robot's DAE links would no longer match their STL twins.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_RemoveComponent | aiProcess_Triangulate |
                                           aiProcess_JoinIdenticalVertices |
                                           aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (scene == nullptr)
    return fail(ErrorCode::FormatError, what + ": cannot read mesh '" + path.string() + "' (" +
                                            importer.GetErrorString() +
                                            "); export it as STL, OBJ or PLY");

  TriangleSoup soup;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    const auto offset = static_cast<std::uint32_t>(soup.vertices.size());
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      const aiVector3D& p = in->mVertices[v];
      soup.vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;
      soup.triangles.push_back(
          {offset + face.mIndices[0], offset + face.mIndices[1], offset + face.mIndices[2]});
    }
  }
  if (soup.triangles.empty())
    return fail(ErrorCode::FormatError,
                what + ": mesh '" + path.string() + "' holds no triangles; export a surface mesh");
  return soup;
}

}  // namespace pdk::geometry
