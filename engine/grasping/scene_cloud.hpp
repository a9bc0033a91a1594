#pragma once
// The scene cloud of a frame in the world frame, thinned for the grasp checks.

#include <cstddef>

#include "engine/core/frame.hpp"
#include "engine/core/point_cloud.hpp"

namespace pdk::grasping {

/// Every `stride`-th valid point of the frame's cloud, moved to the world frame (unorganized).
PointCloud worldCloud(const Frame& frame, std::size_t stride = 4);

}  // namespace pdk::grasping
