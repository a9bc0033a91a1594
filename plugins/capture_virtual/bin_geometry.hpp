#pragma once
// The bin of a cell as solid boxes (floor and four walls), shared by the physics and the
// renderer so that both see the same container.

#include <vector>

#include <Eigen/Core>

#include "engine/cell/cell.hpp"
#include "engine/core/error.hpp"
#include "plugins/capture_virtual/triangle_mesh.hpp"

namespace pdk::capture_virtual {

/// A solid box in the world.
struct WorldBox {
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< full edge lengths, m
  Pose pose = Pose::Identity();                    ///< world pose of the box centre
};

/// InvalidInput when the cell has no usable bin (a zero or negative inner size or thickness).
Status checkBin(const cell::Bin& bin);

/// Floor first, then the walls at -x, +x, -y, +y. The floor lies below the inner floor plane
/// (bin.pose); the walls reach from the floor's underside to the inner height, around it.
std::vector<WorldBox> binBoxes(const cell::Bin& bin);

/// The bin's boxes as one closed triangle mesh, world frame.
TriangleMesh binMesh(const cell::Bin& bin);

/// True when a world point lies inside the bin's inner volume, grown by `tolerance` (m).
bool insideInnerVolume(const cell::Bin& bin, const Eigen::Vector3d& world, double tolerance);

}  // namespace pdk::capture_virtual
