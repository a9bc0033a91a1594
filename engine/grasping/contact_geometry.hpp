#pragma once
// Geometry of the part's CAD model as a tool sees it at a grasp: where a suction cup or magnet
// face finds surface to rest on, and how wide the part is between a parallel jaw's fingers.

#include <optional>
#include <vector>

#include "engine/core/pose.hpp"
#include "engine/geometry/mesh_loader.hpp"

namespace pdk::grasping {

/// Distance along `direction` (unit) from `origin` to the nearest triangle of `mesh` in front
/// of it (Moller-Trumbore), if any.
std::optional<double> castRay(const geometry::TriangleSoup& mesh, const Eigen::Vector3d& origin,
                              const Eigen::Vector3d& direction);

/// How a flat contact face of radius `radius` in the TCP's xy plane rests on the part.
struct ContactSupport {
  double fraction = 0;     ///< of the face's sample points that find surface
  bool rimClosed = false;  ///< every sample on the rim finds surface (a vacuum seal)
  double area = 0;         ///< m^2, fraction times the face area
};

/// Probes the face with rays along the TCP's +Z from `probe` m behind it: a sample is supported
/// when the part's surface lies within `tolerance` m of the TCP plane. `tcpFromPart` places the
/// part (mesh in the part frame) in the TCP frame.
ContactSupport contactSupport(const geometry::TriangleSoup& mesh, const Pose& tcpFromPart,
                              double radius, double tolerance, double probe = 0.02);

/// Extent of the part between the jaw's fingers: the largest |x| (TCP frame) of the part's
/// surface within the slab |y| <= halfWidth, zMin <= z <= zMax, separately on the +x and -x
/// sides (negative when that side holds no surface).
struct JawSpan {
  double plusX = -1;
  double minusX = -1;
};
JawSpan jawSpan(const geometry::TriangleSoup& mesh, const Pose& tcpFromPart, double halfWidth,
                double zMin, double zMax);

/// Whether any part surface lies inside the box |x| <= half.x, |y| <= half.y, zMin <= z <= zMax
/// of the TCP frame.
bool surfaceInBox(const geometry::TriangleSoup& mesh, const Pose& tcpFromPart,
                  const Eigen::Vector2d& half, double zMin, double zMax);

}  // namespace pdk::grasping
