#include "plugins/localization_edge/plate_footprint.hpp"

#include <algorithm>
#include <array>
#include <numeric>

#include <Eigen/Geometry>

#include "engine/core/text.hpp"
#include "engine/geometry/mesh_loader.hpp"

namespace pdk::plugins::localization_edge {

Result<PlateFootprint> plateFootprint(const std::filesystem::path& mesh, double scale,
                                      double maxThicknessRatio) {
  auto soup = geometry::loadTriangleMesh(mesh, scale, "cell.part.mesh");
  if (!soup) return std::unexpected(soup.error());
  Eigen::AlignedBox3d box;
  for (const auto& v : soup->vertices) box.extend(v);
  const Eigen::Vector3d size = box.sizes();
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return size(a) > size(b); });
  PlateFootprint f;
  f.lengthAxis = order[0];
  f.widthAxis = order[1];
  f.normalAxis = order[2];
  f.length = size(order[0]);
  f.width = size(order[1]);
  f.thickness = size(order[2]);
  f.centre = box.center();
  if (f.width <= 0 || f.thickness > maxThicknessRatio * f.width)
    return fail(ErrorCode::InvalidInput,
                formatText("the part (%.1f x %.1f x %.1f mm) is not a thin plate: "
                           "EdgeMatchingLocalization needs a thickness below %.0f%% of the width; "
                           "use LCCPLocalization or PPFLocalization for this part",
                           f.length * 1e3, f.width * 1e3, f.thickness * 1e3,
                           maxThicknessRatio * 100));
  return f;
}

}  // namespace pdk::plugins::localization_edge
