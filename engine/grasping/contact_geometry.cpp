#include "engine/grasping/contact_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pdk::grasping {

namespace {

using Polygon = std::vector<Eigen::Vector3d>;

/// Sutherland-Hodgman: the part of `poly` where axis `a` of the point times `sign` <= `limit`.
Polygon clip(const Polygon& poly, int a, double sign, double limit) {
  Polygon out;
  if (poly.empty()) return out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector3d& p = poly[i];
    const Eigen::Vector3d& q = poly[(i + 1) % poly.size()];
    const double dp = sign * p[a] - limit, dq = sign * q[a] - limit;
    if (dp <= 0) out.push_back(p);
    if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) out.push_back(p + (q - p) * (dp / (dp - dq)));
  }
  return out;
}

/// The triangle's part inside |x| <= hx (when hx > 0), |y| <= hy, zMin <= z <= zMax.
Polygon clipToBox(const Polygon& triangle, double hx, double hy, double zMin, double zMax) {
  Polygon p = triangle;
  if (hx > 0) {
    p = clip(p, 0, 1, hx);
    p = clip(p, 0, -1, hx);
  }
  p = clip(p, 1, 1, hy);
  p = clip(p, 1, -1, hy);
  p = clip(p, 2, 1, zMax);
  p = clip(p, 2, -1, -zMin);
  return p;
}

template <typename F>
void forEachTriangle(const geometry::TriangleSoup& mesh, const Pose& tcpFromPart, F&& f) {
  for (const auto& t : mesh.triangles)
    f(Polygon{tcpFromPart * mesh.vertices[t[0]], tcpFromPart * mesh.vertices[t[1]],
              tcpFromPart * mesh.vertices[t[2]]});
}

}  // namespace

std::optional<double> castRay(const geometry::TriangleSoup& mesh, const Eigen::Vector3d& origin,
                              const Eigen::Vector3d& direction) {
  std::optional<double> best;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d e1 = mesh.vertices[t[1]] - a, e2 = mesh.vertices[t[2]] - a;
    const Eigen::Vector3d p = direction.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-15) continue;
    const Eigen::Vector3d s = origin - a;
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = direction.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    const double distance = e2.dot(q) / det;
    if (distance >= 0 && (!best || distance < *best)) best = distance;
  }
  return best;
}

ContactSupport contactSupport(const geometry::TriangleSoup& mesh, const Pose& tcpFromPart,
                              double radius, double tolerance, double probe) {
  const Pose partFromTcp = tcpFromPart.inverse();
  const Eigen::Vector3d direction = partFromTcp.linear().col(2);
  // The centre, a ring at half radius (8 samples) and the rim (16 samples).
  std::vector<std::pair<Eigen::Vector2d, bool>> samples{{Eigen::Vector2d::Zero(), false}};
  for (int k = 0; k < 8; ++k) {
    const double a = 2 * std::numbers::pi * k / 8 + std::numbers::pi / 8;
    samples.push_back({0.5 * radius * Eigen::Vector2d(std::cos(a), std::sin(a)), false});
  }
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * std::numbers::pi * k / 16;
    samples.push_back({radius * Eigen::Vector2d(std::cos(a), std::sin(a)), true});
  }
  std::size_t supported = 0, rimSupported = 0, rim = 0;
  for (const auto& [xy, onRim] : samples) {
    const Eigen::Vector3d origin = partFromTcp * Eigen::Vector3d(xy.x(), xy.y(), -probe);
    const auto hit = castRay(mesh, origin, direction);
    const bool ok = hit && std::abs(*hit - probe) <= tolerance;
    supported += ok;
    if (onRim) {
      ++rim;
      rimSupported += ok;
    }
  }
  ContactSupport out;
  out.fraction = static_cast<double>(supported) / static_cast<double>(samples.size());
  out.rimClosed = rimSupported == rim;
  out.area = out.fraction * std::numbers::pi * radius * radius;
  return out;
}

JawSpan jawSpan(const geometry::TriangleSoup& mesh, const Pose& tcpFromPart, double halfWidth,
                double zMin, double zMax) {
  JawSpan span;
  forEachTriangle(mesh, tcpFromPart, [&](const Polygon& triangle) {
    for (const auto& p : clipToBox(triangle, 0, halfWidth, zMin, zMax)) {
      if (p.x() >= 0) span.plusX = std::max(span.plusX, p.x());
      if (p.x() <= 0) span.minusX = std::max(span.minusX, -p.x());
    }
  });
  return span;
}

bool surfaceInBox(const geometry::TriangleSoup& mesh, const Pose& tcpFromPart,
                  const Eigen::Vector2d& half, double zMin, double zMax) {
  bool found = false;
  forEachTriangle(mesh, tcpFromPart, [&](const Polygon& triangle) {
    if (!found && !clipToBox(triangle, half.x(), half.y(), zMin, zMax).empty()) found = true;
  });
  return found;
}

}  // namespace pdk::grasping
