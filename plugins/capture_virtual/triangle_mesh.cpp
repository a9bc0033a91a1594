#include "plugins/capture_virtual/triangle_mesh.hpp"

namespace pdk::capture_virtual {

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (const auto& v : vertices) box.extend(v.cast<double>());
  return box;
}

TriangleMesh TriangleMesh::transformed(const Pose& pose) const {
  TriangleMesh out;
  out.triangles = triangles;
  out.vertices.reserve(vertices.size());
  for (const auto& v : vertices) out.vertices.push_back((pose * v.cast<double>()).cast<float>());
  return out;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const auto offset = static_cast<std::uint32_t>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles)
    triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

Eigen::Vector3f TriangleMesh::normal(std::size_t index) const {
  const auto& t = triangles[index];
  const Eigen::Vector3f n =
      (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
  const float length = n.norm();
  return length > 0 ? Eigen::Vector3f(n / length) : Eigen::Vector3f::Zero();
}

MassProperties massProperties(const TriangleMesh& mesh) {
  // Sum over the tetrahedra (origin, a, b, c): signed volume, first and second moments.
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
    const double v = a.dot(b.cross(c)) / 6.0;
    const Eigen::Vector3d s = a + b + c;
    volume += v;
    first += v * s / 4.0;
    second +=
        v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  MassProperties out;
  out.volume = volume;
  if (volume == 0) return out;
  out.centroid = first / volume;
  const Eigen::Matrix3d central = second - volume * out.centroid * out.centroid.transpose();
  out.inertiaPerDensity = central.trace() * Eigen::Matrix3d::Identity() - central;
  return out;
}

TriangleMesh makeBox(const Eigen::Vector3d& size, const Pose& pose) {
  TriangleMesh box;
  const Eigen::Vector3d h = size / 2;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                                 (i & 4) ? h.z() : -h.z());
    box.vertices.push_back((pose * corner).cast<float>());
  }
  // Two triangles per face, counter-clockwise seen from outside.
  box.triangles = {{0, 2, 3}, {0, 3, 1},   // -z
                   {4, 5, 7}, {4, 7, 6},   // +z
                   {0, 1, 5}, {0, 5, 4},   // -y
                   {2, 6, 7}, {2, 7, 3},   // +y
                   {0, 4, 6}, {0, 6, 2},   // -x
                   {1, 3, 7}, {1, 7, 5}};  // +x
  return box;
}

}  // namespace pdk::capture_virtual
