#include "plugins/planning_interpolation/joint_interpolation_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/core/text.hpp"
#include "engine/motion/motion_parameters.hpp"
#include "engine/motion/time_parameterization.hpp"

namespace pdk::plugins {

namespace {

double maxDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double best = 0;
  for (std::size_t i = 0; i < a.size(); ++i) best = std::max(best, std::abs(a[i] - b[i]));
  return best;
}

}  // namespace

params::Schema JointInterpolationPlanner::schema() {
  using namespace params;
  Schema schema = motion::motionParameters();  // shared with the other planners
  const Schema own{
      real("collision_step")
          .withLabel("Collision check step")
          .withUnit("rad")
          .range(0.001, 0.5)
          .defaults(0.01)
          .withDoc("Largest joint step between two collision-checked states."),
      real("safety_margin")
          .withLabel("Safety margin")
          .withUnit("mm")
          .range(0, 200)
          .defaults(0.0)
          .withDoc("Clearance added around the bin's walls and floor and the cell floor."),
      boolean("check_floor").withLabel("Cell floor is an obstacle").defaults(true),
      boolean("check_robot_links")
          .withLabel("Check the robot's links")
          .defaults(true)
          .withDoc("Off: only the tool and a carried part are checked."),
      boolean("tool_as_cylinder")
          .withLabel("Tool as a cylinder")
          .defaults(false)
          .isAdvanced()
          .withDoc("Checks a cylinder of the cup radius from the flange to the TCP instead of the "
                   "tool mesh."),
      integer("ik_restarts")
          .withLabel("IK restarts")
          .range(0, 1000)
          .defaults(24)
          .isAdvanced()
          .withDoc("Random seeds tried after the start state when solving a goal pose."),
  };
  schema.insert(schema.end(), own.begin(), own.end());
  return schema;
}

Status JointInterpolationPlanner::configure(const nlohmann::json& p,
                                            const ServiceContext& context) {
  if (!context.cell)
    return fail(ErrorCode::InvalidInput, "JointInterpolationPlanner needs the cell");
  if (!context.robot)
    return fail(ErrorCode::InvalidInput,
                "JointInterpolationPlanner needs the robot model: set cell.robot.urdf");
  cell_ = *context.cell;
  robot_ = context.robot;
  linear_ = motion::linearOptionsFrom(p);
  collisionStep_ = p.at("collision_step").get<double>();
  samplePeriod_ = motion::samplePeriodFrom(p);
  ikRestarts_ = p.at("ik_restarts").get<int>();
  collision::WorldOptions options;
  options.padding = p.at("safety_margin").get<double>() * 1e-3;
  options.checkFloor = p.at("check_floor").get<bool>();
  options.checkRobotLinks = p.at("check_robot_links").get<bool>();
  options.toolAsCylinder = p.at("tool_as_cylinder").get<bool>();
  auto world = CollisionWorld::build(cell_, context.dataDir, robot_, options);
  if (!world) return std::unexpected(world.error());
  world_ = std::move(*world);
  return {};
}

Status JointInterpolationPlanner::keepGoing(const std::stop_token& stop, Clock::time_point deadline,
                                            std::chrono::milliseconds budget) const {
  return motion::withinPlanningBudget(
      stop, deadline, budget, "; raise the planning budget or use coarser steps");
}

Status JointInterpolationPlanner::checkPath(const std::vector<std::vector<double>>& path,
                                            const MotionRequest& request,
                                            std::set<CollisionPair> allowed,
                                            const std::stop_token& stop, Clock::time_point deadline,
                                            std::chrono::milliseconds budget) const {
  const std::size_t segments = path.size() - 1;
  int checked = 0;
  for (std::size_t k = 0; k < segments; ++k) {
    const auto& a = path[k];
    const auto& b = path[k + 1];
    const int steps =
        std::max(1, static_cast<int>(std::ceil(maxDifference(a, b) / collisionStep_)));
    for (int j = 1; j <= steps; ++j) {
      if (++checked % 16 == 0)
        if (auto going = keepGoing(stop, deadline, budget); !going) return going;
      const double u = static_cast<double>(j) / steps;
      std::vector<double> q(a.size());
      for (std::size_t i = 0; i < q.size(); ++i) q[i] = a[i] + u * (b[i] - a[i]);
      std::optional<CollisionPair> hit;
      if (allowed.empty()) {
        hit = world_->firstCollision(q, request.attachedPartInTcp);
      } else {
        const auto all = world_->allCollisions(q, request.attachedPartInTcp);
        std::erase_if(allowed, [&](const CollisionPair& c) {
          return std::find_if(all.begin(), all.end(), [&](const CollisionPair& x) {
                   return !(x < c) && !(c < x);
                 }) == all.end();
        });
        for (const auto& c : all)
          if (!allowed.contains(c)) {
            hit = c;
            break;
          }
      }
      if (hit) {
        const double s = (static_cast<double>(k) + u) / static_cast<double>(segments);
        return fail(ErrorCode::PlanningFailed,
                    request.type == MotionType::Free
                        ? formatText("the straight joint path collides at s=%.2f: %s "
                               "(JointInterpolationPlanner does not plan around obstacles)",
                               s, hit->describe().c_str())
                        : formatText("linear motion collides at s=%.2f: %s", s, hit->describe().c_str()));
      }
    }
  }
  return {};
}

Result<JointTrajectory> JointInterpolationPlanner::plan(const MotionRequest& request,
                                                        std::stop_token stop) {
  const auto deadline = Clock::now() + request.budget;
  std::lock_guard oneAtATime(planMutex_);
  if (!world_) return fail(ErrorCode::InvalidInput, "JointInterpolationPlanner is not configured");
  if (!(request.speedScale > 0 && request.speedScale <= 1))
    return fail(ErrorCode::InvalidInput,
                formatText("speed scale %g is outside (0, 1]", request.speedScale));
  if (request.budget.count() <= 0)
    return fail(ErrorCode::PlanningFailed,
                formatText("planning time-out after %lld ms: the budget is empty",
                     static_cast<long long>(request.budget.count())));
  if (auto ok = robot_->checkJoints(request.start, 1e-6); !ok)
    return fail(ErrorCode::InvalidInput, "start state: " + ok.error().message);

  std::vector<double> goalJoints;
  Pose goalPose;
  const bool jointGoal = std::holds_alternative<std::vector<double>>(request.goal);
  if (jointGoal) {
    goalJoints = std::get<std::vector<double>>(request.goal);
    if (auto ok = robot_->checkJoints(goalJoints, 1e-6); !ok)
      return fail(ErrorCode::InvalidInput, "goal: " + ok.error().message);
    goalPose = *robot_->tcpPose(goalJoints);
  } else {
    goalPose = std::get<Pose>(request.goal);
    if (request.type == MotionType::Free) {
      robot::IkOptions options;
      options.randomRestarts = ikRestarts_;
      options.exhaustive = true;  // the solution closest to the start, not just the first found
      auto q = robot_->inverseKinematics(goalPose, request.start, options);
      if (!q) return fail(q.error().code, "goal pose: " + q.error().message);
      goalJoints = std::move(*q);
    }
  }
  if (auto going = keepGoing(stop, deadline, request.budget); !going)
    return std::unexpected(going.error());

  // The start must be free, except for a carried part still resting where it was picked.
  std::set<CollisionPair> allowed;
  for (const auto& c : world_->allCollisions(request.start, request.attachedPartInTcp)) {
    if (c.bodyIndex == world_->attachedPartBody()) {
      allowed.insert(c);
      continue;
    }
    return fail(ErrorCode::Collision,
                "start state collides: " + c.describe() + "; move the robot clear before planning");
  }

  std::vector<std::vector<double>> path;
  if (request.type == MotionType::Free) {
    path = {request.start, goalJoints};
  } else {
    auto line = motion::linearJointPath(*robot_, request.start, goalPose, linear_, [&] {
      return keepGoing(stop, deadline, request.budget);
    });
    if (!line) return std::unexpected(line.error());
    path = std::move(*line);
    if (jointGoal) {
      if (maxDifference(path.back(), goalJoints) > 1e-3)
        return fail(ErrorCode::PlanningFailed,
                    "linear motion reaches the goal's TCP pose on another IK branch than the goal "
                    "joints; plan a free motion there or give the goal as a pose");
      path.back() = goalJoints;
    }
  }
  if (auto hit = world_->firstCollision(path.back(), request.attachedPartInTcp, allowed))
    return fail(ErrorCode::Collision, "goal state collides: " + hit->describe());
  if (auto ok = checkPath(path, request, allowed, stop, deadline, request.budget); !ok)
    return std::unexpected(ok.error());

  motion::TimingLimits limits;
  for (const auto& l : robot_->limits()) {
    limits.velocity.push_back(l.velocity * request.speedScale);
    limits.acceleration.push_back(l.acceleration * request.speedScale);
  }
  auto trajectory = motion::timeParameterize(path, limits, samplePeriod_);
  if (!trajectory) return std::unexpected(trajectory.error());
  trajectory->jointNames = robot_->jointNames();
  return trajectory;
}

}  // namespace pdk::plugins
