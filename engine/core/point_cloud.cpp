#include "engine/core/point_cloud.hpp"

#include <algorithm>

namespace pdk {

std::size_t PointCloud::validCount() const {
  return static_cast<std::size_t>(
      std::count_if(points.begin(), points.end(), [](const auto& p) { return p.allFinite(); }));
}

bool PointCloud::isConsistent() const {
  if (width * height != points.size()) return false;
  if (!normals.empty() && normals.size() != points.size()) return false;
  if (!intensity.empty() && intensity.size() != points.size()) return false;
  return true;
}

}  // namespace pdk
