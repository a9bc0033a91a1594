#pragma once
// The part's surface as a triangle mesh in the part frame, with closest-point queries: what the
// virtual gripper asks to decide whether its cup, magnet or fingers touch a part.

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/core/error.hpp"

namespace pdk::geometry {

/// The closest surface point to a query point.
struct SurfaceHit {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< on the surface, part frame
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< outward unit normal of that triangle
  double distance = 0;                                ///< from the query point, m
};

/// A closed (or at least consistently wound) triangle mesh in metres.
class PartSurface {
 public:
  /// Reads a mesh (engine/geometry/mesh_loader.hpp) and scales it to metres. Normals are flipped when the mesh is wound
  /// inside-out (negative signed volume). NotFound / FormatError name `what` and the file.
  static Result<PartSurface> load(const std::filesystem::path& file, double scale,
                                  const std::string& what);
  /// From vertices (m) and counter-clockwise triangles.
  static PartSurface fromTriangles(std::vector<Eigen::Vector3d> vertices,
                                   std::vector<std::array<std::uint32_t, 3>> triangles);

  /// Closest point of the surface to `p` (part frame).
  SurfaceHit closest(const Eigen::Vector3d& p) const;
  /// Lower bound of the distance from `p` to the surface (bounding sphere), for quick rejection.
  double distanceBound(const Eigen::Vector3d& p) const;
  /// Vertices plus edge midpoints and triangle centroids: points spread over the surface.
  const std::vector<Eigen::Vector3d>& samples() const { return samples_; }
  std::size_t triangleCount() const { return triangles_.size(); }

 private:
  void prepare();

  std::vector<Eigen::Vector3d> vertices_;
  std::vector<std::array<std::uint32_t, 3>> triangles_;
  std::vector<Eigen::Vector3d> normals_;
  std::vector<Eigen::Vector3d> samples_;
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
  double radius_ = 0;
};

/// Closest point to `p` on the triangle (a, b, c) (Ericson, Real-Time Collision Detection 5.1.5).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace pdk::geometry
