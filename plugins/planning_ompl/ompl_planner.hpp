#pragma once
// OMPLPlanner: joint-space planning around obstacles. A free motion first tries the straight
// joint line, then searches with an OMPL planner (RRTConnect by default) whose states and motions
// are checked by the engine's FCL collision world (bin, floor, environment, robot links and
// self-collision, tool, carried part, scene cloud octree) every `collision_step` rad, and
// shortens the path by shortcuts. A linear motion follows the straight TCP line by inverse
// kinematics. Both are timed within the robot's velocity and acceleration limits.

#include <chrono>
#include <mutex>
#include <optional>
#include <set>

#include "engine/cell/cell.hpp"
#include "engine/collision/collision_world.hpp"
#include "engine/params/schema.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/services/path_planning.hpp"
#include "plugins/planning_ompl/joint_space_search.hpp"
#include "engine/motion/linear_motion.hpp"
#include "plugins/planning_ompl/motion_checker.hpp"

namespace pdk::plugins {

/// Figures of the last plan, for benchmarks and logs.
struct PlanStats {
  bool direct = false;         ///< no search: the straight joint line or a lift over the bin
  std::size_t waypoints = 0;   ///< of the path before timing
  std::size_t stateChecks = 0; ///< collision-checked states
};

class OmplPlanner : public PathPlanning {
 public:
  static params::Schema schema();
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Result<JointTrajectory> plan(const MotionRequest& request, std::stop_token stop) override;
  /// Figures of the last successful or failed plan.
  PlanStats lastStats() const { return stats_; }
  /// The collision world the planner checks with (for tests and benchmarks).
  const collision::CollisionWorld* world() const { return world_ ? &*world_ : nullptr; }

 private:
  using Clock = std::chrono::steady_clock;
  Status keepGoing(const std::stop_token& stop, Clock::time_point deadline,
                   std::chrono::milliseconds budget) const;
  Result<std::vector<std::vector<double>>> planFree(const MotionRequest& request,
                                                    std::vector<std::vector<double>> goals,
                                                    const Pose& goalPose, const CheckContext& context,
                                                    const std::stop_token& stop,
                                                    Clock::time_point deadline);
  /// Checks a linear path densely; the carried part's contacts at the start are allowed until it
  /// has left them.
  Status checkLinear(const std::vector<std::vector<double>>& path, CheckContext context,
                     const std::stop_token& stop, Clock::time_point deadline,
                     std::chrono::milliseconds budget);
  /// Up to `count` more collision-free IK solutions of `pose`, distinct from `known`.
  std::vector<std::vector<double>> moreGoalSolutions(const Pose& pose,
                                                     const std::vector<std::vector<double>>& known,
                                                     const CheckContext& context, int count,
                                                     Clock::time_point deadline);

  cell::Cell cell_;
  std::shared_ptr<const robot::RobotModel> robot_;
  std::optional<collision::CollisionWorld> world_;  ///< padded: free motions
  std::optional<MotionChecker> checker_;
  /// Unpadded, for linear approach and retreat (the cup touches the part on the bin floor).
  std::optional<collision::CollisionWorld> contactWorld_;
  std::optional<MotionChecker> contactChecker_;
  collision::CollisionWorld* activeWorld_ = nullptr;  ///< the world of the current plan
  MotionChecker* activeChecker_ = nullptr;
  SearchOptions search_;
  motion::LinearOptions linear_;
  bool directFirst_ = true;
  double viaLift_ = 0.1;
  int goalSolutions_ = 4;
  int ikRestarts_ = 24;
  double samplePeriod_ = 0.01;
  double targetClearance_ = 0.06;
  double octreeResolution_ = 0.005;
  std::uint64_t seed_ = 1;
  PlanStats stats_;
  std::mutex planMutex_;  // the collision world is posed per query: one plan at a time
};

}  // namespace pdk::plugins
