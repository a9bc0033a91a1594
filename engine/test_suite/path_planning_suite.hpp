#pragma once
// The PathPlanning conformance suite (GTest, header-only): what every PathPlanning
// implementation must do in a cell. An implementation's test instantiates it with a factory:
//
//   using pdk::test_suite::PathPlanningConformance;
//   INSTANTIATE_TEST_SUITE_P(MyPlanner, PathPlanningConformance,
//       ::testing::Values(pdk::test_suite::PathPlanningTarget{"MyPlanner", makeMine, {}}),
//       pdk::test_suite::targetName);
//
// The cell defaults to the demo cell (resources/cells/demo, found through PDK_SOURCE_DIR). A
// planner that does not search around obstacles says so with a capability flag: the tests that
// need a detour then check that it refuses the motion with a typed error instead.

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <numbers>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "engine/cell/cell_json.hpp"
#include "engine/collision/collision_world.hpp"
#include "engine/motion/time_parameterization.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/services/path_planning.hpp"

namespace pdk::test_suite {

/// What an implementation claims.
struct PathPlanningCapabilities {
  /// Finds paths around obstacles (a sampling planner); false: straight motions only.
  bool goesAroundObstacles = true;
};

/// The cell the suite plans in, with its robot.
struct PlanningCell {
  cell::Cell cell;
  std::filesystem::path dataDir;
  std::shared_ptr<const robot::RobotModel> robot;
};

/// An implementation under test.
struct PathPlanningTarget {
  std::string name;
  /// A configured planner for `context` (default parameters unless the test wants others).
  std::function<Result<std::shared_ptr<PathPlanning>>(const ServiceContext&)> create;
  PathPlanningCapabilities capabilities;
  /// The cell folder (cell.json and its models); empty: the demo cell.
  std::filesystem::path cellDir;
};

/// Name of a target for test names.
inline std::string targetName(const ::testing::TestParamInfo<PathPlanningTarget>& info) {
  return info.param.name;
}

/// Reads a cell folder and builds its robot.
inline Result<PlanningCell> loadPlanningCell(const std::filesystem::path& dir) {
  std::ifstream in(dir / "cell.json");
  if (!in) return fail(ErrorCode::NotFound, "no cell.json in " + dir.string());
  auto parsed = cell::cellFromJson(nlohmann::json::parse(in));
  if (!parsed) return std::unexpected(parsed.error());
  auto robot = robot::loadRobotModel(*parsed, dir);
  if (!robot) return std::unexpected(robot.error());
  return PlanningCell{*parsed, dir, *robot};
}

/// The suite.
class PathPlanningConformance : public ::testing::TestWithParam<PathPlanningTarget> {
 protected:
  void SetUp() override {
    std::filesystem::path dir = GetParam().cellDir;
#ifdef PDK_SOURCE_DIR
    if (dir.empty()) dir = std::filesystem::path(PDK_SOURCE_DIR) / "resources/cells/demo";
#endif
    ASSERT_FALSE(dir.empty()) << "give PathPlanningTarget::cellDir or define PDK_SOURCE_DIR";
    auto loaded = loadPlanningCell(dir);
    ASSERT_TRUE(loaded) << loaded.error().describe();
    cell_ = std::move(*loaded);
    context_.cell = &cell_.cell;
    context_.dataDir = cell_.dataDir;
    context_.robot = cell_.robot;
    auto planner = GetParam().create(context_);
    ASSERT_TRUE(planner) << planner.error().describe();
    planner_ = *planner;
    auto world = collision::CollisionWorld::build(cell_.cell, cell_.dataDir, cell_.robot);
    ASSERT_TRUE(world) << world.error().describe();
    world_.emplace(std::move(*world));
  }

  const robot::RobotModel& robot() const { return *cell_.robot; }
  const cell::Cell& cell() const { return cell_.cell; }
  bool goesAround() const { return GetParam().capabilities.goesAroundObstacles; }

  /// TCP pointing straight down at `offset` from the bin's inner floor centre.
  Pose inBin(const Eigen::Vector3d& offset) const {
    Pose p = Pose::Identity();
    p.translation() = cell().bin.pose * offset;
    p.linear() = cell().bin.pose.linear() *
                 Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
    return p;
  }
  /// Joints for a TCP pose, seeded at home.
  std::vector<double> ik(const Pose& pose) const {
    auto q = robot().inverseKinematics(pose, cell().homeJoints);
    EXPECT_TRUE(q) << q.error().describe();
    return q ? *q : cell().homeJoints;
  }
  MotionRequest request(std::vector<double> start, std::variant<std::vector<double>, Pose> goal,
                        MotionType type = MotionType::Free,
                        std::chrono::milliseconds budget = std::chrono::milliseconds(5000)) const {
    MotionRequest r;
    r.start = std::move(start);
    r.goal = std::move(goal);
    r.type = type;
    r.budget = budget;
    return r;
  }
  /// A start deep in the bin by its +y wall and a goal outside, beyond the -y wall, at the same
  /// height: the straight joint line cuts through the wall.
  std::pair<std::vector<double>, std::vector<double>> detour() const {
    const double half = 0.5 * cell().bin.innerSize.y();
    return {ik(inBin({0.0, half - 0.1, 0.10})), ik(inBin({0.0, -half - 0.25, 0.10}))};
  }

  /// Checks a returned trajectory: names, start, goal, increasing time, limits, and every state
  /// every 0.01 rad collision-free in an unpadded world (allowing the start's own contacts).
  void expectGoodTrajectory(const JointTrajectory& t, const MotionRequest& r) const {
    ASSERT_FALSE(t.empty());
    EXPECT_EQ(t.jointNames, robot().jointNames());
    for (std::size_t i = 0; i < robot().dof(); ++i)
      EXPECT_NEAR(t.points.front().positions[i], r.start[i], 1e-9) << "start joint " << i;
    if (std::holds_alternative<std::vector<double>>(r.goal)) {
      const auto& goal = std::get<std::vector<double>>(r.goal);
      for (std::size_t i = 0; i < robot().dof(); ++i)
        EXPECT_NEAR(t.points.back().positions[i], goal[i], 1e-6) << "goal joint " << i;
    } else {
      const Pose goal = std::get<Pose>(r.goal);
      const Pose reached = *robot().tcpPose(t.points.back().positions);
      EXPECT_LT((reached.translation() - goal.translation()).norm(), 1e-4);
      EXPECT_LT(rotationAngleBetween(reached, goal), 1e-4);
    }
    for (std::size_t k = 1; k < t.points.size(); ++k)
      ASSERT_GT(t.points[k].timeFromStart, t.points[k - 1].timeFromStart) << "point " << k;
    motion::TimingLimits limits;
    for (const auto& l : robot().limits()) {
      limits.velocity.push_back(l.velocity * r.speedScale);
      limits.acceleration.push_back(l.acceleration * r.speedScale);
    }
    const auto [velocity, acceleration] = motion::limitRatios(t, limits);
    EXPECT_LE(velocity, 1.0 + 1e-6);
    EXPECT_LE(acceleration, 1.0 + 1e-6);
    for (const auto& p : t.points) EXPECT_TRUE(robot().withinLimits(p.positions, 1e-6));
    expectDenselyFree(t, r.attachedPartInTcp);
  }

  /// Every state every 0.01 rad along the trajectory is free (start contacts allowed).
  void expectDenselyFree(const JointTrajectory& t, const std::optional<Pose>& part) const {
    std::set<collision::CollisionPair> allowed;
    for (const auto& c : world_->allCollisions(t.points.front().positions, part)) allowed.insert(c);
    int failures = 0;
    for (std::size_t k = 1; k < t.points.size() && failures < 3; ++k) {
      const auto& a = t.points[k - 1].positions;
      const auto& b = t.points[k].positions;
      double largest = 0;
      for (std::size_t i = 0; i < a.size(); ++i) largest = std::max(largest, std::abs(b[i] - a[i]));
      const int n = std::max(1, static_cast<int>(std::ceil(largest / 0.01)));
      for (int j = 1; j <= n; ++j) {
        std::vector<double> q(a.size());
        for (std::size_t i = 0; i < q.size(); ++i) q[i] = a[i] + (b[i] - a[i]) * j / n;
        if (auto hit = world_->firstCollision(q, part, allowed)) {
          ADD_FAILURE() << "trajectory collides between points " << k - 1 << " and " << k << ": "
                        << hit->describe();
          ++failures;
          break;
        }
      }
    }
  }

  PlanningCell cell_;
  ServiceContext context_;
  std::shared_ptr<PathPlanning> planner_;
  std::optional<collision::CollisionWorld> world_;
};

TEST_P(PathPlanningConformance, ReachesAJointGoal) {
  const auto r = request(cell().homeJoints, cell().dropJoints);
  auto t = planner_->plan(r, {});
  ASSERT_TRUE(t) << t.error().describe();
  expectGoodTrajectory(*t, r);
}

TEST_P(PathPlanningConformance, ReachesAPoseGoal) {
  const auto r = request(cell().homeJoints, inBin({0.05, -0.05, 0.30}));
  auto t = planner_->plan(r, {});
  ASSERT_TRUE(t) << t.error().describe();
  expectGoodTrajectory(*t, r);
}

TEST_P(PathPlanningConformance, FollowsAStraightTcpLine) {
  const auto start = ik(inBin({0.0, 0.0, 0.35}));
  const auto r = request(start, inBin({0.0, 0.0, 0.10}), MotionType::Linear);
  auto t = planner_->plan(r, {});
  ASSERT_TRUE(t) << t.error().describe();
  expectGoodTrajectory(*t, r);
  const Eigen::Vector3d axis = cell().bin.pose.linear().col(2);
  const Eigen::Vector3d top = robot().tcpPose(start)->translation();
  for (const auto& p : t->points) {
    const Eigen::Vector3d d = robot().tcpPose(p.positions)->translation() - top;
    EXPECT_LT((d - d.dot(axis) * axis).norm(), 1e-3) << "TCP leaves the line";
  }
}

TEST_P(PathPlanningConformance, SpeedScaleIsHonoured) {
  auto r = request(cell().homeJoints, cell().dropJoints);
  auto full = planner_->plan(r, {});
  r.speedScale = 0.5;
  auto half = planner_->plan(r, {});
  ASSERT_TRUE(full && half);
  EXPECT_GT(half->duration(), 1.3 * full->duration());
  expectGoodTrajectory(*half, r);
  r.speedScale = 0;
  auto zero = planner_->plan(r, {});
  ASSERT_FALSE(zero);
  EXPECT_EQ(zero.error().code, ErrorCode::InvalidInput);
}

TEST_P(PathPlanningConformance, StartInCollisionIsCollision) {
  const auto buried = ik(inBin({0.0, 0.0, -0.02}));  // the TCP 2 cm into the bin floor
  auto t = planner_->plan(request(buried, cell().homeJoints), {});
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().code, ErrorCode::Collision) << t.error().describe();
}

TEST_P(PathPlanningConformance, UnreachablePoseIsUnreachable) {
  const auto far = inBin({3.0, 0.0, 0.0});
  auto t = planner_->plan(request(cell().homeJoints, far), {});
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().code, ErrorCode::Unreachable) << t.error().describe();
}

TEST_P(PathPlanningConformance, GoesAroundABinWallOrRefusesTyped) {
  const auto [start, goal] = detour();
  const auto r = request(start, goal);
  auto t = planner_->plan(r, {});
  if (goesAround()) {
    ASSERT_TRUE(t) << t.error().describe();
    expectGoodTrajectory(*t, r);
  } else {
    ASSERT_FALSE(t) << GetParam().name << " claims no detours but went through the bin wall";
    EXPECT_EQ(t.error().code, ErrorCode::PlanningFailed) << t.error().describe();
  }
}

TEST_P(PathPlanningConformance, TinyBudgetIsPlanningFailedNotAHang) {
  // 1 ms for a detour around a bin wall: a planner that is done that fast must still return a good
  // trajectory; otherwise it must give up with PlanningFailed.
  const auto [start, goal] = detour();
  const auto r = request(start, goal, MotionType::Free, std::chrono::milliseconds(1));
  auto t = planner_->plan(r, {});
  if (t)
    expectGoodTrajectory(*t, r);
  else
    EXPECT_EQ(t.error().code, ErrorCode::PlanningFailed) << t.error().describe();
  auto none = planner_->plan(request(start, goal, MotionType::Free, std::chrono::milliseconds(0)), {});
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().code, ErrorCode::PlanningFailed);
}

TEST_P(PathPlanningConformance, StopTokenCancels) {
  const auto [start, goal] = detour();
  std::stop_source stopped;
  stopped.request_stop();
  auto t = planner_->plan(request(start, goal), stopped.get_token());
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().code, ErrorCode::Aborted) << t.error().describe();
  // Stopped while it works: cancelled, or done before the stop arrived.
  std::stop_source later;
  std::jthread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    later.request_stop();
  });
  auto racing = planner_->plan(request(start, goal, MotionType::Free, std::chrono::seconds(30)),
                               later.get_token());
  if (!racing) EXPECT_TRUE(racing.error().code == ErrorCode::Aborted ||
                           (!goesAround() && racing.error().code == ErrorCode::PlanningFailed))
      << racing.error().describe();
}

TEST_P(PathPlanningConformance, CarriedPartIsChecked) {
  // A part held 2 cm under the cup: lowering the TCP to 3 cm above the bin floor pushes the part
  // (25 mm high) through the floor, which without the part is a free motion.
  const auto start = ik(inBin({0.0, 0.0, 0.30}));
  auto r = request(start, inBin({0.0, 0.0, 0.03}), MotionType::Linear);
  auto free = planner_->plan(r, {});
  ASSERT_TRUE(free) << free.error().describe();
  Pose part = Pose::Identity();
  part.translation() = Eigen::Vector3d(0, 0, 0.02);
  r.attachedPartInTcp = part;
  auto carried = planner_->plan(r, {});
  ASSERT_FALSE(carried);
  EXPECT_TRUE(carried.error().code == ErrorCode::Collision ||
              carried.error().code == ErrorCode::PlanningFailed)
      << carried.error().describe();
}

}  // namespace pdk::test_suite
