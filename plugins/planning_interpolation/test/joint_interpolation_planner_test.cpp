#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/cell/cell_json.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/services/path_planning.hpp"
#include "engine/motion/time_parameterization.hpp"

namespace fs = std::filesystem;
using namespace pdk;

namespace {

constexpr double kPi = std::numbers::pi;
const fs::path kDemo = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";

cell::Cell demoCell() {
  std::ifstream in(kDemo / "cell.json");
  auto cell = cell::cellFromJson(nlohmann::json::parse(in));
  EXPECT_TRUE(cell) << cell.error().describe();
  return *cell;
}

/// The planner from the plugin registry on the demo cell.
struct Fixture {
  cell::Cell cell = demoCell();
  std::shared_ptr<const robot::RobotModel> model;
  plugin::Registry registry;
  std::shared_ptr<PathPlanning> planner;

  explicit Fixture(nlohmann::json params = nlohmann::json::object()) {
    auto loaded = robot::loadRobotModel(cell, kDemo);
    EXPECT_TRUE(loaded) << loaded.error().describe();
    model = *loaded;
    auto status = registry.loadLibrary(PDK_PLANNING_INTERPOLATION_PLUGIN);
    EXPECT_TRUE(status) << status.error().describe();
    auto created = plugin::createAs<PathPlanning>(registry, "JointInterpolationPlanner");
    EXPECT_TRUE(created) << created.error().describe();
    planner = *created;
    ServiceContext context;
    context.cell = &cell;
    context.dataDir = kDemo;
    context.robot = model;
    const auto* impl = registry.find(ServiceType::PathPlanning, "JointInterpolationPlanner");
    EXPECT_TRUE(params::validate(impl->schema, params).empty());
    auto configured = planner->configure(params::withDefaults(impl->schema, params), context);
    EXPECT_TRUE(configured) << configured.error().describe();
  }

  /// TCP pointing straight down at `position`, turned `yaw` about the vertical.
  static Pose down(const Eigen::Vector3d& position, double yaw = 0) {
    return poseFromXyzRpy(position, {kPi, 0, yaw});
  }
  std::vector<double> ik(const Pose& pose) const {
    auto q = model->inverseKinematics(pose, cell.homeJoints);
    EXPECT_TRUE(q) << q.error().describe();
    return q ? *q : cell.homeJoints;
  }
  MotionRequest request(const std::vector<double>& start,
                        std::variant<std::vector<double>, Pose> goal, MotionType type) const {
    MotionRequest r;
    r.start = start;
    r.goal = std::move(goal);
    r.type = type;
    r.budget = std::chrono::milliseconds(5000);
    return r;
  }
};

/// Every finite-difference joint velocity is within the scaled limit.
void expectWithinVelocityLimits(const JointTrajectory& t, const robot::RobotModel& model,
                                double scale) {
  for (std::size_t k = 1; k < t.points.size(); ++k) {
    const double dt = t.points[k].timeFromStart - t.points[k - 1].timeFromStart;
    ASSERT_GT(dt, 0) << "point " << k;
    for (std::size_t i = 0; i < model.dof(); ++i) {
      const double v = std::abs(t.points[k].positions[i] - t.points[k - 1].positions[i]) / dt;
      EXPECT_LE(v, model.limits()[i].velocity * scale * (1 + 1e-6))
          << "joint " << i << " point " << k;
    }
  }
}

void expectTcpAt(const robot::RobotModel& model, const std::vector<double>& q, const Pose& goal) {
  const Pose reached = *model.tcpPose(q);
  EXPECT_LT((reached.translation() - goal.translation()).norm(), 1e-4);
  EXPECT_LT(rotationAngleBetween(reached, goal), 1e-4);
}

}  // namespace

TEST(JointInterpolationPlanner, FreeMotionToJointGoal) {
  Fixture f;
  auto t = f.planner->plan(f.request(f.cell.homeJoints, f.cell.dropJoints, MotionType::Free), {});
  ASSERT_TRUE(t) << t.error().describe();
  EXPECT_EQ(t->jointNames, f.model->jointNames());
  ASSERT_GE(t->points.size(), 3u);
  EXPECT_EQ(t->points.front().positions, f.cell.homeJoints);
  EXPECT_EQ(t->points.back().positions, f.cell.dropJoints);
  expectTcpAt(*f.model, t->points.back().positions, *f.model->tcpPose(f.cell.dropJoints));
  expectWithinVelocityLimits(*t, *f.model, 1.0);
  // About 10 ms between points.
  EXPECT_NEAR(t->points[1].timeFromStart - t->points[0].timeFromStart, 0.01, 0.002);
  // A straight line in joint space: every point is on the segment home -> drop.
  for (const auto& p : t->points) {
    const double s =
        (p.positions[0] - f.cell.homeJoints[0]) / (f.cell.dropJoints[0] - f.cell.homeJoints[0]);
    for (std::size_t i = 0; i < 6; ++i)
      EXPECT_NEAR(p.positions[i],
                  f.cell.homeJoints[i] + s * (f.cell.dropJoints[i] - f.cell.homeJoints[i]), 1e-9);
  }
}

TEST(JointInterpolationPlanner, FreeMotionToPoseGoal) {
  Fixture f;
  const Pose goal = Fixture::down({1.05, 0.05, 0.80}, 0.4);
  auto t = f.planner->plan(f.request(f.cell.homeJoints, goal, MotionType::Free), {});
  ASSERT_TRUE(t) << t.error().describe();
  expectTcpAt(*f.model, t->points.back().positions, goal);
  expectWithinVelocityLimits(*t, *f.model, 1.0);
}

TEST(JointInterpolationPlanner, LinearMotionIsAStraightTcpLine) {
  Fixture f;
  const Pose above = Fixture::down({1.10, -0.05, 0.80});
  const Pose below = Fixture::down({1.10, -0.05, 0.48});
  const auto start = f.ik(above);
  auto t = f.planner->plan(f.request(start, below, MotionType::Linear), {});
  ASSERT_TRUE(t) << t.error().describe();
  expectTcpAt(*f.model, t->points.back().positions, below);
  for (const auto& p : t->points) {
    const Eigen::Vector3d tcp = f.model->tcpPose(p.positions)->translation();
    EXPECT_NEAR(tcp.x(), 1.10, 5e-4);
    EXPECT_NEAR(tcp.y(), -0.05, 5e-4);
  }
  expectWithinVelocityLimits(*t, *f.model, 1.0);
  motion::TimingLimits limits;
  for (const auto& l : f.model->limits()) {
    limits.velocity.push_back(l.velocity);
    limits.acceleration.push_back(l.acceleration);
  }
  const auto [velocity, acceleration] = motion::limitRatios(*t, limits);
  EXPECT_LE(velocity, 1.0 + 1e-6);
  EXPECT_LE(acceleration, 1.0 + 1e-6);
  // The same line with the goal given as joints.
  auto joints =
      f.planner->plan(f.request(start, t->points.back().positions, MotionType::Linear), {});
  ASSERT_TRUE(joints) << joints.error().describe();
  expectTcpAt(*f.model, joints->points.back().positions, below);
}

TEST(JointInterpolationPlanner, MotionThroughABinWallIsRejected) {
  Fixture f;
  // Inside the bin, 10 cm below the wall tops, straight out through the +x wall.
  const auto start = f.ik(Fixture::down({1.15, 0.0, 0.55}));
  auto t =
      f.planner->plan(f.request(start, Fixture::down({1.55, 0.0, 0.55}), MotionType::Linear), {});
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().code, ErrorCode::PlanningFailed);
  EXPECT_NE(t.error().message.find("bin wall +x"), std::string::npos) << t.error().message;
  EXPECT_NE(t.error().message.find("collides at s="), std::string::npos);

  // Over the wall is fine (to just beyond the wall: with the 350 mm tool 1.55 m is out of reach).
  const auto high = f.ik(Fixture::down({1.15, 0.0, 0.95}));
  const auto over =
      f.planner->plan(f.request(high, Fixture::down({1.45, 0.0, 0.95}), MotionType::Linear), {});
  EXPECT_TRUE(over) << over.error().describe();

  // A free motion whose straight joint line cuts through the -y wall.
  const auto inside = f.ik(Fixture::down({1.05, 0.10, 0.50}));
  const auto outside = f.ik(Fixture::down({1.05, -0.45, 0.50}));
  auto free = f.planner->plan(f.request(inside, outside, MotionType::Free), {});
  ASSERT_FALSE(free);
  EXPECT_EQ(free.error().code, ErrorCode::PlanningFailed);
  EXPECT_NE(free.error().message.find("bin wall -y"), std::string::npos) << free.error().message;
}

TEST(JointInterpolationPlanner, StartAndGoalInCollision) {
  Fixture f;
  // The cup 2 cm into the bin floor.
  const auto buried = f.ik(Fixture::down({1.05, 0.0, 0.38}));
  auto fromBuried = f.planner->plan(f.request(buried, f.cell.homeJoints, MotionType::Free), {});
  ASSERT_FALSE(fromBuried);
  EXPECT_EQ(fromBuried.error().code, ErrorCode::Collision);
  EXPECT_NE(fromBuried.error().message.find("start state collides: tool with bin floor"),
            std::string::npos)
      << fromBuried.error().message;
  auto toBuried = f.planner->plan(f.request(f.cell.homeJoints, buried, MotionType::Free), {});
  ASSERT_FALSE(toBuried);
  EXPECT_EQ(toBuried.error().code, ErrorCode::Collision);
  EXPECT_NE(toBuried.error().message.find("goal state collides"), std::string::npos);
}

TEST(JointInterpolationPlanner, CarriedPartMayLeaveItsRestButNotHitAWall) {
  Fixture f;
  // Picked from the top of a flat-lying part: the part rests on the bin floor at the start.
  const Pose tcp = Fixture::down({1.0, 0.0, 0.425});
  const Pose part = poseFromXyzRpy({1.0, 0.0, 0.40}, {0, 0, 0});
  const auto start = f.ik(tcp);
  auto r = f.request(start, Fixture::down({1.0, 0.0, 0.60}), MotionType::Linear);
  r.attachedPartInTcp = tcp.inverse() * part;
  auto up = f.planner->plan(r, {});
  ASSERT_TRUE(up) << up.error().describe();

  // Dragged along the floor into the -x wall, the part collides.
  auto drag = f.request(start, Fixture::down({0.6, 0.0, 0.43}), MotionType::Linear);
  drag.attachedPartInTcp = r.attachedPartInTcp;
  auto blocked = f.planner->plan(drag, {});
  ASSERT_FALSE(blocked);
  EXPECT_NE(blocked.error().message.find("bin wall -x"), std::string::npos)
      << blocked.error().message;
}

TEST(JointInterpolationPlanner, SpeedScaleSlowsTheMotion) {
  Fixture f;
  auto full =
      f.planner->plan(f.request(f.cell.homeJoints, f.cell.dropJoints, MotionType::Free), {});
  auto r = f.request(f.cell.homeJoints, f.cell.dropJoints, MotionType::Free);
  r.speedScale = 0.5;
  auto half = f.planner->plan(r, {});
  ASSERT_TRUE(full && half);
  EXPECT_GT(half->duration(), 1.4 * full->duration());
  expectWithinVelocityLimits(*half, *f.model, 0.5);
  r.speedScale = 0;
  EXPECT_EQ(f.planner->plan(r, {}).error().code, ErrorCode::InvalidInput);
}

TEST(JointInterpolationPlanner, TimeOutIsATypedErrorAndStopAborts) {
  // A 0.4 m line in 0.01 mm steps is 40000 IK solutions: far more than 5 ms.
  Fixture f(nlohmann::json{{"linear_step", 0.01}});
  const auto start = f.ik(Fixture::down({1.10, 0.0, 0.95}));
  auto r = f.request(start, Fixture::down({1.10, 0.0, 0.55}), MotionType::Linear);
  r.budget = std::chrono::milliseconds(5);
  auto t = f.planner->plan(r, {});
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().code, ErrorCode::PlanningFailed);
  EXPECT_NE(t.error().message.find("planning time-out after 5 ms"), std::string::npos);
  r.budget = std::chrono::milliseconds(0);
  EXPECT_EQ(f.planner->plan(r, {}).error().code, ErrorCode::PlanningFailed);

  std::stop_source stop;
  stop.request_stop();
  r.budget = std::chrono::milliseconds(5000);
  auto aborted = f.planner->plan(r, stop.get_token());
  ASSERT_FALSE(aborted);
  EXPECT_EQ(aborted.error().code, ErrorCode::Aborted);
}

TEST(JointInterpolationPlanner, BadRequestsAreTypedErrors) {
  Fixture f;
  auto unreachable = f.planner->plan(
      f.request(f.cell.homeJoints, Fixture::down({3.5, 0, 0.5}), MotionType::Free), {});
  ASSERT_FALSE(unreachable);
  EXPECT_EQ(unreachable.error().code, ErrorCode::Unreachable);
  auto outOfLimits = f.planner->plan(
      f.request(f.cell.homeJoints, std::vector<double>{0, 0, 0, 0, 3.0, 0}, MotionType::Free), {});
  ASSERT_FALSE(outOfLimits);
  EXPECT_EQ(outOfLimits.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(outOfLimits.error().message.find("joint_5"), std::string::npos);
  auto shortStart = f.planner->plan(f.request({0, 0}, f.cell.dropJoints, MotionType::Free), {});
  EXPECT_EQ(shortStart.error().code, ErrorCode::InvalidInput);
}

TEST(DemoCell, HomeAndDropAreFreeWithinLimitsAndClearOfTheCamera) {
  Fixture f;
  ASSERT_EQ(f.cell.homeJoints.size(), 6u);
  ASSERT_EQ(f.cell.dropJoints.size(), 6u);
  EXPECT_TRUE(f.model->withinLimits(f.cell.homeJoints));
  EXPECT_TRUE(f.model->withinLimits(f.cell.dropJoints));
  // Both are collision-free: the planner accepts them as start and goal.
  EXPECT_TRUE(
      f.planner->plan(f.request(f.cell.homeJoints, f.cell.dropJoints, MotionType::Free), {}));
  EXPECT_TRUE(
      f.planner->plan(f.request(f.cell.dropJoints, f.cell.homeJoints, MotionType::Free), {}));

  const Pose drop = *f.model->tcpPose(f.cell.dropJoints);
  // Over the drop place at (0, -1.0), the 350 mm tool's cup 0.45 m above the floor.
  EXPECT_LT((drop.translation() - Eigen::Vector3d(0, -1.0, 0.45)).norm(), 0.05);
  EXPECT_LT((drop.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 0.05);  // tool down

  // At home no link origin, wrist point or point of the tool is in the camera's view (with 10 %
  // of the image added around it).
  const auto& cam = f.cell.camera;
  auto inView = [&](const Eigen::Vector3d& world) {
    const Eigen::Vector3d p = cam.worldFromCamera.inverse() * world;
    if (p.z() <= 0) return false;
    const double u = cam.intrinsics.fx * p.x() / p.z() + cam.intrinsics.cx;
    const double v = cam.intrinsics.fy * p.y() / p.z() + cam.intrinsics.cy;
    const double mu = 0.1 * cam.intrinsics.width, mv = 0.1 * cam.intrinsics.height;
    return u > -mu && u < cam.intrinsics.width + mu && v > -mv && v < cam.intrinsics.height + mv;
  };
  const auto links = *f.model->linkPoses(f.cell.homeJoints);
  for (std::size_t i = 0; i < links.size(); ++i)
    EXPECT_FALSE(inView(links[i].translation())) << f.model->links()[i].name;
  const Pose flange = *f.model->flangePose(f.cell.homeJoints);
  for (double z = 0; z <= 0.2; z += 0.01)
    EXPECT_FALSE(inView(flange * Eigen::Vector3d(0, 0, z))) << "tool at " << z;
}
