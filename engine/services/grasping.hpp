#pragma once
// Cognition, part two: turn part poses into ordered, feasible grasps.

#include <set>
#include <vector>

#include "engine/core/frame.hpp"
#include "engine/core/grasp.hpp"
#include "engine/core/joint.hpp"
#include "engine/core/object_pose.hpp"
#include "engine/services/service.hpp"

namespace pdk {

/// Everything a grasp planner may use.
struct GraspRequest {
  const Frame* frame = nullptr;            ///< the frame the poses came from (may be null)
  std::vector<ObjectPose> objects;         ///< localized parts, world frame
  std::set<std::int64_t> avoidObjectIds;   ///< parts that failed before in this run
  JointState robotState;                   ///< current robot joints, as an IK seed
};

/// Computes grasps for localized parts, ordered best first.
class Grasping : public virtual Service {
 public:
  static constexpr ServiceType kType = ServiceType::Grasping;
  ~Grasping() override;  // defined in the engine, so its type information is too
  /// Candidate grasps, best first; an empty list means none is feasible.
  virtual Result<std::vector<Grasp>> computeGrasps(const GraspRequest& request,
                                                   std::stop_token stop) = 0;
};

}  // namespace pdk
