#pragma once
// A plain triangle soup with shared vertices, in metres: what the loader produces and the physics
// and the renderer consume.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "engine/core/pose.hpp"

namespace pdk::capture_virtual {

/// Indexed triangles; counter-clockwise seen from outside for closed meshes.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  bool empty() const { return triangles.empty(); }
  /// Axis-aligned bounds of the vertices (empty box for an empty mesh).
  Eigen::AlignedBox3d bounds() const;
  /// The mesh with every vertex mapped through `pose`.
  TriangleMesh transformed(const Pose& pose) const;
  /// Adds `other` (already in this mesh's frame).
  void append(const TriangleMesh& other);
  /// Unit normal of triangle `index` from its winding (zero for a degenerate triangle).
  Eigen::Vector3f normal(std::size_t index) const;
};

/// Mass properties of a closed mesh of uniform density, from its signed tetrahedra.
struct MassProperties {
  double volume = 0;  ///< m^3, negative when normals point inwards
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertiaPerDensity =
      Eigen::Matrix3d::Zero();  ///< about the centroid, kg m^2 / (kg/m^3)
};

/// Volume, centroid and inertia of a closed mesh.
MassProperties massProperties(const TriangleMesh& mesh);

/// A closed box of the given full size, centred at `pose`.
TriangleMesh makeBox(const Eigen::Vector3d& size, const Pose& pose = Pose::Identity());

}  // namespace pdk::capture_virtual
