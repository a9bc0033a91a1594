#include "plugins/planning_ompl/ompl_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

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

std::string joinedPlanners() {
  std::string s;
  for (const auto& n : searchPlannerNames()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

params::Schema OmplPlanner::schema() {
  using namespace params;
  Schema schema{
      choice("planner", searchPlannerNames())
          .withLabel("Planner")
          .defaults("rrt_connect")
          .withDoc("OMPL planner used when the straight joint line is blocked: " +
                   joinedPlanners() + "."),
      real("range")
          .withLabel("Planner range")
          .withUnit("rad")
          .range(0, 10)
          .defaults(0.0)
          .isAdvanced()
          .withDoc("Longest edge the planner adds in one step; 0 lets OMPL choose."),
      real("collision_step")
          .withLabel("Collision check step")
          .withUnit("rad")
          .range(0.001, 0.2)
          .defaults(0.01)
          .withDoc("Largest joint step between two collision-checked states of a motion."),
      real("padding")
          .withLabel("Padding")
          .withUnit("mm")
          .range(0, 200)
          .defaults(5.0)
          .withDoc("Clearance added around the bin's walls and floor, the cell floor and the "
                   "scene cloud's voxels."),
      real("target_clearance")
          .withLabel("Target clearance")
          .withUnit("mm")
          .range(0, 500)
          .defaults(60.0)
          .withDoc("Scene points within this distance of the goal TCP belong to the part being "
                   "picked and are not obstacles, for requests that do not give the part's pose. "
                   "The pipeline gives it: then the points inside the part's box, grown by a "
                   "voxel's diagonal, are left out."),
      real("octree_resolution")
          .withLabel("Octree resolution")
          .withUnit("mm")
          .range(1, 100)
          .defaults(5.0)
          .isAdvanced()
          .withDoc("Voxel edge of the scene cloud's octree."),
      boolean("direct_first")
          .withLabel("Try the straight line first")
          .defaults(true)
          .withDoc("A free motion whose straight joint line is free needs no search."),
      real("via_lift")
          .withLabel("Lift over the bin")
          .withUnit("mm")
          .range(0, 2000)
          .defaults(100.0)
          .withDoc("Before searching, tries the paths up to this height above the bin's walls "
                   "(above the start and/or the goal), across, and down; 0: search at once."),
      real("optimize_time")
          .withLabel("Optimization time")
          .withUnit("ms")
          .range(0, 10000)
          .defaults(50.0)
          .isAdvanced()
          .withDoc("How long an optimizing planner (rrt_star, lazy_prm_star, prm) improves a "
                   "found path."),
      integer("shortcut_attempts")
          .withLabel("Shortcut attempts")
          .range(0, 10000)
          .defaults(60)
          .withDoc("Random shortcuts tried on a found path (after dropping skippable vertices)."),
      integer("goal_ik_solutions")
          .withLabel("Goal IK solutions")
          .range(1, 32)
          .defaults(4)
          .isAdvanced()
          .withDoc("Inverse-kinematics solutions of a goal pose given to the planner as goals."),
      integer("ik_restarts")
          .withLabel("IK restarts")
          .range(0, 1000)
          .defaults(24)
          .isAdvanced()
          .withDoc("Random seeds tried when the start state does not lead to a goal solution."),
      boolean("check_floor").withLabel("Cell floor is an obstacle").defaults(true),
      boolean("self_collision")
          .withLabel("Self-collision")
          .defaults(true)
          .withDoc("Links, tool and carried part against each other (pairs that never collide "
                   "are found by sampling and skipped)."),
      integer("self_collision_samples")
          .withLabel("Self-collision samples")
          .range(0, 100000)
          .defaults(2000)
          .isAdvanced()
          .withDoc("Random states that decide which link pairs never collide."),
      boolean("tool_as_cylinder")
          .withLabel("Tool as a cylinder")
          .defaults(false)
          .isAdvanced()
          .withDoc("Checks a cylinder of the cup radius from the flange to the TCP instead of the "
                   "tool mesh."),
      integer("seed")
          .withLabel("Seed")
          .range(0, 2147483647)
          .defaults(0)
          .isAdvanced()
          .withDoc("Seed of the planner's sampling; 0 takes the pipeline's seed."),
  };
  // The straight-line and sampling parameters, shared with the other planners, after ik_restarts.
  const auto at = std::find_if(schema.begin(), schema.end(),
                               [](const Descriptor& d) { return d.key == "ik_restarts"; });
  const auto shared = motion::motionParameters();
  schema.insert(at + 1, shared.begin(), shared.end());
  return schema;
}

Status OmplPlanner::configure(const nlohmann::json& p, const ServiceContext& context) {
  if (!context.cell) return fail(ErrorCode::InvalidInput, "OMPLPlanner needs the cell");
  if (!context.robot)
    return fail(ErrorCode::InvalidInput, "OMPLPlanner needs the robot model: set cell.robot.urdf");
  try {
    cell_ = *context.cell;
    robot_ = context.robot;
    search_.planner = p.at("planner").get<std::string>();
    if (std::find(searchPlannerNames().begin(), searchPlannerNames().end(), search_.planner) ==
        searchPlannerNames().end())
      return fail(ErrorCode::InvalidParameter,
                  "planner '" + search_.planner + "' is unknown; use one of " + joinedPlanners());
    search_.range = p.at("range").get<double>();
    search_.optimizeTime = p.at("optimize_time").get<double>() * 1e-3;
    search_.shortcutAttempts = p.at("shortcut_attempts").get<int>();
    const int seed = p.at("seed").get<int>();
    seed_ = seed > 0 ? static_cast<std::uint64_t>(seed) : context.seed;
    search_.seed = seed_;
    seedOmpl(seed_);
    linear_ = motion::linearOptionsFrom(p);
    directFirst_ = p.at("direct_first").get<bool>();
    viaLift_ = p.at("via_lift").get<double>() * 1e-3;
    goalSolutions_ = p.at("goal_ik_solutions").get<int>();
    ikRestarts_ = p.at("ik_restarts").get<int>();
    samplePeriod_ = motion::samplePeriodFrom(p);
    targetClearance_ = p.at("target_clearance").get<double>() * 1e-3;
    collision::WorldOptions options;
    options.padding = p.at("padding").get<double>() * 1e-3;
    options.checkFloor = p.at("check_floor").get<bool>();
    options.selfCollision = p.at("self_collision").get<bool>();
    options.selfCollisionSamples = p.at("self_collision_samples").get<int>();
    options.toolAsCylinder = p.at("tool_as_cylinder").get<bool>();
    options.octreeResolution = p.at("octree_resolution").get<double>() * 1e-3;
    octreeResolution_ = options.octreeResolution;
    options.seed = seed_;
    checker_.reset();
    contactChecker_.reset();
    auto world = collision::CollisionWorld::build(cell_, context.dataDir, robot_, options);
    if (!world) return std::unexpected(world.error());
    world_ = std::move(*world);
    checker_.emplace(*world_, p.at("collision_step").get<double>());
    if (options.padding > 0) {
      options.padding = 0;
      auto contact = collision::CollisionWorld::build(cell_, context.dataDir, robot_, options);
      if (!contact) return std::unexpected(contact.error());
      contactWorld_ = std::move(*contact);
      contactChecker_.emplace(*contactWorld_, p.at("collision_step").get<double>());
    } else {
      contactWorld_.reset();
    }
    if (context.log)
      context.log(LogLevel::Debug,
                  formatText("OMPLPlanner: %zu bodies, %zu obstacles, %zu self pairs checked",
                             world_->bodyCount(), world_->obstacleCount(),
                             world_->checkedSelfPairCount()));
  } catch (const std::exception& e) {
    return fail(ErrorCode::InvalidParameter, std::string("OMPLPlanner parameters: ") + e.what());
  }
  return {};
}

Status OmplPlanner::keepGoing(const std::stop_token& stop, Clock::time_point deadline,
                              std::chrono::milliseconds budget) const {
  return motion::withinPlanningBudget(
      stop, deadline, budget,
      " (the planning budget); raise cycle.planning_budget_ms or simplify the motion");
}

std::vector<std::vector<double>> OmplPlanner::moreGoalSolutions(
    const Pose& pose, const std::vector<std::vector<double>>& known, const CheckContext& context,
    int count, Clock::time_point deadline) {
  std::vector<std::vector<double>> found;
  std::mt19937_64 rng(seed_ ^ 0x9e3779b97f4a7c15ULL);
  robot::IkOptions options;
  options.randomRestarts = 0;
  for (int attempt = 0; attempt < 4 * count && static_cast<int>(found.size()) < count &&
                        Clock::now() < deadline;
       ++attempt) {
    std::vector<double> seed;
    for (const auto& l : robot_->limits()) {
      const double lo = std::isfinite(l.lower) ? l.lower : -std::numbers::pi;
      const double hi = std::isfinite(l.upper) ? l.upper : std::numbers::pi;
      seed.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
    }
    auto q = robot_->inverseKinematics(pose, seed, options);
    if (!q) continue;
    auto distinct = [&](const std::vector<std::vector<double>>& list) {
      return std::none_of(list.begin(), list.end(),
                          [&](const auto& other) { return maxDifference(other, *q) < 0.05; });
    };
    if (!distinct(known) || !distinct(found)) continue;
    if (!activeChecker_->stateValid(*q, context)) continue;
    found.push_back(std::move(*q));
  }
  return found;
}

Result<std::vector<std::vector<double>>> OmplPlanner::planFree(
    const MotionRequest& request, std::vector<std::vector<double>> goals, const Pose& goalPose,
    const CheckContext& context, const std::stop_token& stop, Clock::time_point deadline) {
  auto segment = [&](const std::vector<double>& a, const std::vector<double>& b) {
    return activeChecker_->segmentValid(a, b, context);
  };
  if (directFirst_)
    for (const auto& goal : goals)
      if (segment(request.start, goal)) {
        stats_.direct = true;
        return std::vector<std::vector<double>>{request.start, goal};
      }
  if (auto going = keepGoing(stop, deadline, request.budget); !going)
    return std::unexpected(going.error());
  // Bin picking's usual way round the walls: up over the bin, across, straight down.
  if (directFirst_ && viaLift_ > 0) {
    const double top = (cell_.bin.pose * Eigen::Vector3d(0, 0, cell_.bin.innerSize.z())).z();
    auto lifted = [&](const std::vector<double>& q) -> std::optional<std::vector<double>> {
      auto pose = robot_->tcpPose(q);
      if (!pose) return std::nullopt;
      Pose up = *pose;
      up.translation().z() = std::max(up.translation().z(), top + viaLift_);
      robot::IkOptions options;
      options.randomRestarts = 0;
      auto solved = robot_->inverseKinematics(up, q, options);
      if (!solved || maxDifference(*solved, q) > 1.5) return std::nullopt;
      return *solved;
    };
    const auto startUp = lifted(request.start);
    for (const auto& goal : goals) {
      const auto goalUp = lifted(goal);
      std::vector<std::vector<std::vector<double>>> candidates;
      if (goalUp) candidates.push_back({request.start, *goalUp, goal});
      if (startUp) candidates.push_back({request.start, *startUp, goal});
      if (startUp && goalUp) candidates.push_back({request.start, *startUp, *goalUp, goal});
      for (auto& path : candidates) {
        bool free = true;
        for (std::size_t k = 1; k < path.size() && free; ++k)
          free = (k == 1 || activeChecker_->stateValid(path[k - 1], context)) &&
                 segment(path[k - 1], path[k]);
        if (!free) continue;
        stats_.direct = true;
        JointSpaceSearch::shortcut(path, segment, 0, seed_, deadline);
        return path;
      }
      if (auto going = keepGoing(stop, deadline, request.budget); !going)
        return std::unexpected(going.error());
    }
  }
  // A pose goal: more IK branches give the planner more ways in.
  if (std::holds_alternative<Pose>(request.goal) && goalSolutions_ > 1) {
    auto more = moreGoalSolutions(goalPose, goals, context, goalSolutions_ - 1, deadline);
    goals.insert(goals.end(), more.begin(), more.end());
  }
  std::vector<std::pair<double, double>> bounds;
  for (const auto& l : robot_->limits())
    bounds.emplace_back(std::isfinite(l.lower) ? l.lower : -2 * std::numbers::pi,
                        std::isfinite(l.upper) ? l.upper : 2 * std::numbers::pi);
  JointSpaceSearch search(bounds, search_);
  auto valid = [&](const std::vector<double>& q) { return activeChecker_->stateValid(q, context); };
  auto result = search.solve(request.start, goals, valid, segment, deadline, stop);
  if (result.solved()) return result.path;
  switch (result.stop) {
    case SearchStop::Stopped: return fail(ErrorCode::Aborted, "planning cancelled");
    case SearchStop::TimeOut:
      return fail(ErrorCode::PlanningFailed,
                  formatText("planning time-out after %lld ms (the planning budget): %s found no "
                             "collision-free path; raise cycle.planning_budget_ms, lower the "
                             "padding or choose another planner",
                             static_cast<long long>(request.budget.count()),
                             search_.planner.c_str()));
    case SearchStop::NoPath: break;
  }
  return fail(ErrorCode::PlanningFailed,
              search_.planner + " stopped without a collision-free path; try another planner");
}

Status OmplPlanner::checkLinear(const std::vector<std::vector<double>>& path, CheckContext context,
                                const std::stop_token& stop, Clock::time_point deadline,
                                std::chrono::milliseconds budget) {
  const std::size_t segments = path.size() - 1;
  int checked = 0;
  for (std::size_t k = 0; k < segments; ++k) {
    const auto& a = path[k];
    const auto& b = path[k + 1];
    const int steps = activeChecker_->substeps(a, b);
    for (int j = 1; j <= steps; ++j) {
      if (++checked % 16 == 0)
        if (auto going = keepGoing(stop, deadline, budget); !going) return going;
      const double u = static_cast<double>(j) / steps;
      std::vector<double> q(a.size());
      for (std::size_t i = 0; i < q.size(); ++i) q[i] = a[i] + u * (b[i] - a[i]);
      std::optional<collision::CollisionPair> hit;
      if (context.allowed.empty()) {
        hit = activeChecker_->check(q, context).reason;
      } else {
        // Contacts of the start are allowed only while they last.
        const auto all = activeWorld_->allCollisions(q, context.tcpFromPart);
        std::erase_if(context.allowed, [&](const collision::CollisionPair& c) {
          return std::find(all.begin(), all.end(), c) == all.end();
        });
        for (const auto& c : all)
          if (!context.allowed.contains(c)) {
            hit = c;
            break;
          }
      }
      if (hit) {
        const double s = (static_cast<double>(k) + u) / static_cast<double>(segments);
        return fail(ErrorCode::PlanningFailed,
                    formatText("linear motion collides at s=%.2f: %s; plan a free motion or "
                               "choose another grasp",
                               s, hit->describe().c_str()));
      }
    }
  }
  return {};
}

Result<JointTrajectory> OmplPlanner::plan(const MotionRequest& request, std::stop_token stop) {
  const auto deadline = Clock::now() + request.budget;
  std::lock_guard oneAtATime(planMutex_);
  stats_ = {};
  try {
    if (!world_ || !checker_)
      return fail(ErrorCode::InvalidInput, "OMPLPlanner is not configured");
    const bool linear = request.type == MotionType::Linear && contactWorld_;
    activeWorld_ = linear ? &*contactWorld_ : &*world_;
    activeChecker_ = linear ? &*contactChecker_ : &*checker_;
    if (!(request.speedScale > 0 && request.speedScale <= 1))
      return fail(ErrorCode::InvalidInput,
                  formatText("speed scale %g is outside (0, 1]", request.speedScale));
    if (request.budget.count() <= 0)
      return fail(ErrorCode::PlanningFailed,
                  formatText("planning time-out after %lld ms: the planning budget is empty",
                             static_cast<long long>(request.budget.count())));
    if (auto ok = robot_->checkJoints(request.start, 1e-6); !ok)
      return fail(ErrorCode::InvalidInput, "start state: " + ok.error().message);
    const std::size_t checksBefore = activeChecker_->checks();

    // The goal as joints (a free motion to a pose: the IK solution nearest the start's branch).
    std::vector<std::vector<double>> goals;
    Pose goalPose;
    const bool jointGoal = std::holds_alternative<std::vector<double>>(request.goal);
    if (jointGoal) {
      const auto& q = std::get<std::vector<double>>(request.goal);
      if (auto ok = robot_->checkJoints(q, 1e-6); !ok)
        return fail(ErrorCode::InvalidInput, "goal: " + ok.error().message);
      goals.push_back(q);
      goalPose = *robot_->tcpPose(q);
    } else {
      goalPose = std::get<Pose>(request.goal);
    }

    // Obstacles of this query: the scene cloud without the part being picked. With the part's
    // pose, its points are those in its box grown by a voxel's diagonal (as the grasp search has
    // it: a voxel holding a surface point reaches that far); without it, those within
    // target_clearance of the goal TCP.
    if (request.targetPartPose && activeWorld_->partBox()) {
      const auto& box = *activeWorld_->partBox();
      Pose boxPose = *request.targetPartPose;
      boxPose.translation() = *request.targetPartPose * box.center();
      activeWorld_->setSceneCloud(
          request.sceneCloud, boxPose,
          box.sizes() + Eigen::Vector3d::Constant(2 * std::sqrt(3.0) * octreeResolution_));
    } else {
      activeWorld_->setSceneCloud(request.sceneCloud, goalPose.translation(),
                                  request.targetObjectId ? targetClearance_ : 0.0);
    }
    if (auto going = keepGoing(stop, deadline, request.budget); !going)
      return std::unexpected(going.error());

    // The start must be free, except for a carried part still resting where it was picked.
    CheckContext context;
    context.tcpFromPart = request.attachedPartInTcp;
    // A start inside the padding only (where a linear approach ended) is let go too.
    const bool startTrulyFree =
        contactWorld_ && activeWorld_ != &*contactWorld_ &&
        !contactWorld_->firstCollision(request.start, request.attachedPartInTcp);
    for (const auto& c : activeWorld_->allCollisions(request.start, request.attachedPartInTcp)) {
      if (c.bodyIndex == activeWorld_->attachedPartBody() || startTrulyFree) {
        context.allowed.insert(c);
        continue;
      }
      return fail(ErrorCode::Collision,
                  "start state collides: " + c.describe() + "; move the robot clear before planning");
    }

    std::vector<std::vector<double>> path;
    if (request.type == MotionType::Free) {
      if (!jointGoal) {
        robot::IkOptions options;
        options.randomRestarts = ikRestarts_;
        options.restartSeed = seed_;
        auto q = robot_->inverseKinematics(goalPose, request.start, options);
        if (!q) return fail(ErrorCode::Unreachable, "goal pose: " + q.error().message);
        goals.push_back(std::move(*q));
      }
      if (auto hit = activeChecker_->check(goals.front(), context); !hit.valid) {
        // Another IK branch of a pose goal may be free.
        std::vector<std::vector<double>> other;
        if (!jointGoal)
          other = moreGoalSolutions(goalPose, goals, context, goalSolutions_, deadline);
        if (other.empty())
          return fail(ErrorCode::Collision,
                      "goal state collides: " +
                          (hit.reason ? hit.reason->describe() : std::string("out of limits")));
        goals = std::move(other);
      }
      auto found = planFree(request, goals, goalPose, context, stop, deadline);
      if (!found) return std::unexpected(found.error());
      path = std::move(*found);
    } else {
      auto line = motion::linearJointPath(*robot_, request.start, goalPose, linear_,
                                  [&] { return keepGoing(stop, deadline, request.budget); });
      if (!line) {
        // No IK at the goal at all: unreachable rather than a broken line.
        if (line.error().code == ErrorCode::PlanningFailed && !jointGoal) {
          robot::IkOptions options;
          options.randomRestarts = ikRestarts_;
          if (!robot_->inverseKinematics(goalPose, request.start, options))
            return fail(ErrorCode::Unreachable,
                        "goal pose of the linear motion has no inverse-kinematics solution");
        }
        return std::unexpected(line.error());
      }
      path = std::move(*line);
      if (jointGoal) {
        if (maxDifference(path.back(), goals.front()) > 1e-3)
          return fail(ErrorCode::PlanningFailed,
                      "linear motion reaches the goal's TCP pose on another IK branch than the "
                      "goal joints; plan a free motion there or give the goal as a pose");
        path.back() = goals.front();
      }
      if (auto hit = activeWorld_->firstCollision(path.back(), context.tcpFromPart, context.allowed))
        return fail(ErrorCode::Collision, "goal state collides: " + hit->describe());
      if (auto ok = checkLinear(path, context, stop, deadline, request.budget); !ok)
        return std::unexpected(ok.error());
    }
    stats_.waypoints = path.size();
    stats_.stateChecks = activeChecker_->checks() - checksBefore;

    motion::TimingLimits limits;
    for (const auto& l : robot_->limits()) {
      limits.velocity.push_back(l.velocity * request.speedScale);
      limits.acceleration.push_back(l.acceleration * request.speedScale);
    }
    auto trajectory = request.type == MotionType::Free
                          ? motion::timeParameterizeWithStops(path, limits, samplePeriod_)
                          : motion::timeParameterize(path, limits, samplePeriod_);
    if (!trajectory && request.type == MotionType::Linear)
      trajectory = motion::timeParameterizeWithStops(path, limits, samplePeriod_);
    if (!trajectory) return std::unexpected(trajectory.error());
    trajectory->jointNames = robot_->jointNames();
    return trajectory;
  } catch (const std::exception& e) {
    return fail(ErrorCode::Internal, std::string("OMPLPlanner: ") + e.what());
  }
}

}  // namespace pdk::plugins
