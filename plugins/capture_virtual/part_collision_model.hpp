#pragma once
// How a part collides and moves: its convex pieces, mass and principal inertia, derived from
// its CAD mesh once, then shared by every simulated instance.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/core/error.hpp"
#include "engine/core/pose.hpp"
#include "plugins/capture_virtual/box_decomposition.hpp"
#include "plugins/capture_virtual/triangle_mesh.hpp"

namespace pdk::capture_virtual {

/// The convex pieces a part is collided with.
enum class CollisionShapeKind {
  ConvexHull,  ///< one convex hull of the mesh: fast, right for nearly convex parts
  VoxelBoxes   ///< a compound of boxes filling the volume: right for sheet metal, brackets, ...
};

/// Everything a physics engine needs about one part type.
struct PartCollisionModel {
  CollisionShapeKind kind = CollisionShapeKind::ConvexHull;
  std::vector<Eigen::Vector3d> hullPoints;  ///< model frame, vertices of the convex hull
  std::vector<CollisionBox> boxes;          ///< model frame, when kind is VoxelBoxes
  double massKg = 0;
  Pose modelFromBody = Pose::Identity();  ///< centre of mass and principal axes in the model
  Eigen::Vector3d principalInertia = Eigen::Vector3d::Zero();  ///< kg m^2 about the body axes
  double volume = 0;      ///< m^3 of the mesh (or of its hull when it is open)
  double hullVolume = 0;  ///< m^3 of the convex hull
  Eigen::Vector3d boundsCenter = Eigen::Vector3d::Zero();  ///< model-frame centre of the bounds
  double boundingRadius = 0;  ///< radius of the sphere about boundsCenter holding the mesh
};

/// Builds the collision model. `shape` is "auto" (boxes when the mesh fills less than 70 % of its
/// convex hull, else the hull), "convex_hull" or "voxel_boxes"; `voxelSize` in metres is the grid
/// of the box decomposition. An open mesh falls back to its convex hull.
Result<PartCollisionModel> buildCollisionModel(const TriangleMesh& mesh, double massKg,
                                               const std::string& shape, double voxelSize);

}  // namespace pdk::capture_virtual
