#pragma once
// Action planning: collision-free joint trajectories.

#include <chrono>
#include <optional>
#include <variant>
#include <vector>

#include "engine/core/joint.hpp"
#include "engine/core/point_cloud.hpp"
#include "engine/core/pose.hpp"
#include "engine/services/service.hpp"

namespace pdk {

/// How the robot must move.
enum class MotionType {
  Free,   ///< any collision-free joint path
  Linear  ///< straight TCP line (approach and retreat)
};

/// A motion to plan. The goal is either joint positions or a TCP pose in the world frame.
struct MotionRequest {
  std::vector<double> start;
  std::variant<std::vector<double>, Pose> goal;
  MotionType type = MotionType::Free;
  /// Part carried by the tool, expressed in the TCP frame (checked for collisions while moving).
  std::optional<Pose> attachedPartInTcp;
  /// Scene cloud in the world frame, so the tool does not plunge into neighbouring parts.
  const PointCloud* sceneCloud = nullptr;
  /// Parts that may be touched (the one being picked).
  std::optional<std::int64_t> targetObjectId;
  /// World pose of the part being picked: planners leave the scene points it covers out of the
  /// obstacles. Without it they fall back to a distance around the goal TCP.
  std::optional<Pose> targetPartPose;
  /// Scale of the robot's velocity and acceleration limits, (0, 1].
  double speedScale = 1.0;
  /// Planning time budget; PlanningFailed with a time-out message when exceeded.
  std::chrono::milliseconds budget{1000};
};

/// Plans timed joint trajectories.
class PathPlanning : public virtual Service {
 public:
  static constexpr ServiceType kType = ServiceType::PathPlanning;
  ~PathPlanning() override;  // defined in the engine, so its type information is too
  /// A collision-free, time-parameterized trajectory from start to goal; Unreachable when no IK
  /// solution exists, Collision when start or goal collide, PlanningFailed on time-out.
  virtual Result<JointTrajectory> plan(const MotionRequest& request, std::stop_token stop) = 0;
};

}  // namespace pdk
