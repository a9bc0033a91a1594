#include "engine/grasping/scene_cloud.hpp"

#include <algorithm>

namespace pdk::grasping {

PointCloud worldCloud(const Frame& frame, std::size_t stride) {
  PointCloud world;
  const Eigen::Isometry3f t = frame.worldFromCamera.cast<float>();
  stride = std::max<std::size_t>(stride, 1);
  for (std::size_t i = 0; i < frame.cloud.points.size(); i += stride)
    if (frame.cloud.points[i].allFinite()) world.points.push_back(t * frame.cloud.points[i]);
  world.width = world.points.size();
  world.height = 1;
  return world;
}

}  // namespace pdk::grasping
