#include "engine/geometry/part_surface.hpp"

#include <limits>

#include <Eigen/Geometry>

#include "engine/geometry/mesh_loader.hpp"

namespace pdk::geometry {

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

Result<PartSurface> PartSurface::load(const std::filesystem::path& file, double scale,
                                      const std::string& what) {
  auto soup = geometry::loadTriangleMesh(file, scale, what);
  if (!soup) return std::unexpected(soup.error());
  return fromTriangles(std::move(soup->vertices), std::move(soup->triangles));
}

PartSurface PartSurface::fromTriangles(std::vector<Eigen::Vector3d> vertices,
                                       std::vector<std::array<std::uint32_t, 3>> triangles) {
  PartSurface s;
  s.vertices_ = std::move(vertices);
  s.triangles_ = std::move(triangles);
  s.prepare();
  return s;
}

void PartSurface::prepare() {
  double signedVolume = 0;
  for (const auto& t : triangles_)
    signedVolume += vertices_[t[0]].dot(vertices_[t[1]].cross(vertices_[t[2]])) / 6.0;
  const double orientation = signedVolume < 0 ? -1.0 : 1.0;
  normals_.clear();
  samples_ = vertices_;
  for (const auto& t : triangles_) {
    const auto &a = vertices_[t[0]], &b = vertices_[t[1]], &c = vertices_[t[2]];
    Eigen::Vector3d n = (b - a).cross(c - a);
    const double length = n.norm();
    normals_.push_back(length > 0 ? Eigen::Vector3d(orientation * n / length)
                                  : Eigen::Vector3d::Zero());
    samples_.push_back((a + b + c) / 3.0);
    samples_.push_back(0.5 * (a + b));
    samples_.push_back(0.5 * (b + c));
    samples_.push_back(0.5 * (c + a));
  }
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices_) box.extend(v);
  centre_ = vertices_.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(box.center());
  radius_ = 0;
  for (const auto& v : vertices_) radius_ = std::max(radius_, (v - centre_).norm());
}

double PartSurface::distanceBound(const Eigen::Vector3d& p) const {
  return std::max(0.0, (p - centre_).norm() - radius_);
}

SurfaceHit PartSurface::closest(const Eigen::Vector3d& p) const {
  SurfaceHit best;
  best.distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < triangles_.size(); ++i) {
    const auto& t = triangles_[i];
    if (normals_[i].isZero()) continue;
    const Eigen::Vector3d q =
        closestPointOnTriangle(p, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]);
    const double d = (q - p).norm();
    // On a shared edge or vertex prefer the face the point lies in front of.
    const bool better =
        d < best.distance - 1e-12 ||
        (d < best.distance + 1e-12 && normals_[i].dot(p - q) > best.normal.dot(p - q));
    if (better) {
      best.distance = std::min(d, best.distance);
      best.point = q;
      best.normal = normals_[i];
    }
  }
  return best;
}

}  // namespace pdk::geometry
