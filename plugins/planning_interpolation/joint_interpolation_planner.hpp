#pragma once
// JointInterpolationPlanner: the simple planner. It does not search: a free motion is the straight
// line in joint space, a linear motion the straight line of the TCP (inverse kinematics every few
// millimetres, seeded by the previous step). Both are checked densely for collisions of the robot's
// links, the tool and a carried part with the bin's walls and floor, the cell floor and the
// environment meshes (FCL), and refused when they collide: a path around an obstacle needs a
// sampling planner (OMPL). The parts in the bin and the scene cloud are not obstacles here.
// Timing: one trapezoidal velocity profile synchronised over the joints, within the robot's
// velocity and acceleration limits scaled by the request's speed scale.

#include <chrono>
#include <mutex>
#include <optional>
#include <set>

#include "engine/cell/cell.hpp"
#include "engine/params/schema.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/services/path_planning.hpp"
#include "engine/collision/collision_world.hpp"
#include "engine/motion/linear_motion.hpp"

namespace pdk::plugins {

using collision::CollisionPair;
using collision::CollisionWorld;

class JointInterpolationPlanner : public PathPlanning {
 public:
  static params::Schema schema();
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Result<JointTrajectory> plan(const MotionRequest& request, std::stop_token stop) override;

 private:
  using Clock = std::chrono::steady_clock;
  /// Aborted or time-out when the stop token or the budget says so.
  Status keepGoing(const std::stop_token& stop, Clock::time_point deadline,
                   std::chrono::milliseconds budget) const;
  /// Checks the path densely; `allowed` holds the carried part's contacts at the start, which
  /// are allowed until the part has left them.
  Status checkPath(const std::vector<std::vector<double>>& path, const MotionRequest& request,
                   std::set<CollisionPair> allowed, const std::stop_token& stop,
                   Clock::time_point deadline, std::chrono::milliseconds budget) const;

  cell::Cell cell_;
  std::shared_ptr<const robot::RobotModel> robot_;
  std::optional<CollisionWorld> world_;
  motion::LinearOptions linear_;
  double collisionStep_ = 0.01;
  double samplePeriod_ = 0.01;
  int ikRestarts_ = 24;
  std::mutex planMutex_;  // the collision world is posed per query: one plan at a time
};

}  // namespace pdk::plugins
