#include "plugins/capture_virtual/bin_geometry.hpp"

namespace pdk::capture_virtual {

Status checkBin(const cell::Bin& bin) {
  if ((bin.innerSize.array() <= 0).any())
    return fail(ErrorCode::InvalidInput,
                "the cell has no bin (bin.inner_size must be > 0 in x, y and z); define the bin "
                "the parts lie in before using a virtual camera");
  if (!(bin.wallThickness > 0) || !(bin.floorThickness > 0))
    return fail(ErrorCode::InvalidInput,
                "the cell's bin has no walls or floor (bin.wall_thickness and "
                "bin.floor_thickness must be > 0)");
  return {};
}

std::vector<WorldBox> binBoxes(const cell::Bin& bin) {
  const Eigen::Vector3d in = bin.innerSize;
  const double w = bin.wallThickness, f = bin.floorThickness;
  auto at = [&](const Eigen::Vector3d& centre) {
    Pose p = bin.pose;
    p.translate(centre);
    return p;
  };
  const double wallHeight = in.z() + f;
  const double wallZ = in.z() / 2 - f / 2;
  return {
      {{in.x() + 2 * w, in.y() + 2 * w, f}, at({0, 0, -f / 2})},
      {{w, in.y() + 2 * w, wallHeight}, at({-(in.x() + w) / 2, 0, wallZ})},
      {{w, in.y() + 2 * w, wallHeight}, at({(in.x() + w) / 2, 0, wallZ})},
      {{in.x(), w, wallHeight}, at({0, -(in.y() + w) / 2, wallZ})},
      {{in.x(), w, wallHeight}, at({0, (in.y() + w) / 2, wallZ})},
  };
}

TriangleMesh binMesh(const cell::Bin& bin) {
  TriangleMesh mesh;
  for (const auto& box : binBoxes(bin)) mesh.append(makeBox(box.size, box.pose));
  return mesh;
}

bool insideInnerVolume(const cell::Bin& bin, const Eigen::Vector3d& world, double tolerance) {
  const Eigen::Vector3d local = bin.pose.inverse() * world;
  const Eigen::Vector3d half = bin.innerSize / 2;
  return std::abs(local.x()) <= half.x() + tolerance &&
         std::abs(local.y()) <= half.y() + tolerance && local.z() >= -tolerance &&
         local.z() <= bin.innerSize.z() + tolerance;
}

}  // namespace pdk::capture_virtual
