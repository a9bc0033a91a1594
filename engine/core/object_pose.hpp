#pragma once
// A localized part.

#include <cstdint>

#include "engine/core/pose.hpp"

namespace pdk {

/// A part instance with its pose in the world frame (model to world) and a score in [0, 1].
struct ObjectPose {
  std::int64_t id = -1;          ///< instance id (ground-truth id in simulation, else index)
  Pose pose = Pose::Identity();
  double score = 0;
  double visibleFraction = -1;   ///< fraction of the surface the camera sees, -1 if unknown
};

}  // namespace pdk
