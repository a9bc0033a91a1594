#pragma once
// A grasp: where the tool centre point must be to pick one part.

#include <cstdint>

#include "engine/core/pose.hpp"

namespace pdk {

/// A grasp in the world frame. The TCP's +Z axis points along the approach direction.
struct Grasp {
  std::int64_t objectId = -1;   ///< ObjectPose::id of the part to pick
  int graspPointIndex = -1;     ///< index into the part's grasp points
  Pose tcpPose = Pose::Identity();  ///< world pose the TCP must reach to grip
  Pose partInTcp = Pose::Identity();  ///< pose of the part relative to the TCP once gripped
  double approachDistance = 0.1;  ///< metres travelled along the approach axis (pre-pick offset)
  double score = 0;               ///< higher is better; grasps come ordered by this
};

}  // namespace pdk
