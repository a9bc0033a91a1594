#pragma once
// Part models as BOP wants them: a triangle mesh in millimetres written as a PLY file with
// per-vertex normals, and its diameter and extent for models_info.json.

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

#include "engine/core/error.hpp"

namespace pdk::io {

/// An indexed triangle mesh with one normal per vertex.
struct IndexedMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::array<std::uint32_t, 3>> faces;
};

/// Loads a mesh file (STL, OBJ, PLY, ... through assimp), node transforms applied, scaled by
/// `scale`. Normals are the file's where it has usable ones, else the faces' own (so sharp edges
/// stay sharp); vertices equal in position and normal are merged.
Result<IndexedMesh> loadIndexedMesh(const std::filesystem::path& path, double scale);

/// Writes a binary little-endian PLY: vertex x y z nx ny nz (float), face vertex_indices
/// (uchar count, int indices), through a temporary file and a rename.
Status writePlyMesh(const std::filesystem::path& path, const IndexedMesh& mesh);

/// Largest distance between two vertices (exact up to 20000 distinct vertices, else taken over
/// the extreme vertices along 1000 directions, which the true diameter's ends are among as the
/// directions get dense).
double meshDiameter(const std::vector<Eigen::Vector3f>& vertices);

}  // namespace pdk::io
