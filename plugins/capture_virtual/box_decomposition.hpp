#pragma once
// Splits a closed, non-convex part into axis-aligned boxes that fill its volume, so a physics
// engine can collide it as a compound of convex pieces (a hat profile is five boxes).

#include <vector>

#include <Eigen/Core>

#include "plugins/capture_virtual/triangle_mesh.hpp"

namespace pdk::capture_virtual {

/// One box of a decomposition, axis-aligned in the mesh frame.
struct CollisionBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

/// Voxelizes the inside of a closed mesh (parity of ray crossings along z, one ray per voxel
/// column) on a grid of `voxelSize` anchored at the mesh's minimum corner, then merges filled
/// voxels greedily into maximal boxes (x first, then y, then z). The grid is coarsened when it
/// would exceed `maxVoxels`. Empty for an empty or open mesh that encloses nothing.
std::vector<CollisionBox> decomposeIntoBoxes(const TriangleMesh& mesh, double voxelSize,
                                             std::size_t maxVoxels = 4'000'000);

}  // namespace pdk::capture_virtual
