#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <thread>

#include <gtest/gtest.h>

#include "engine/cell/cell.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/services/robot_control.hpp"
#include "engine/sim/simulated_cell.hpp"
#include "plugins/robot_virtual/trajectory_check.hpp"

namespace fs = std::filesystem;
using namespace pdk;

namespace {

const fs::path kDemo = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";

/// The virtual robot loaded through the plugin registry, on the demo cell's robot.
struct Fixture {
  cell::Cell cell;
  std::shared_ptr<const robot::RobotModel> model;
  std::shared_ptr<sim::SimulatedCell> simulation = std::make_shared<sim::SimulatedCell>();
  plugin::Registry registry;
  std::shared_ptr<RobotControl> robot;

  explicit Fixture(nlohmann::json params = nlohmann::json::object()) {
    cell.robot.urdf = "models/robot/kr20_r1810.urdf";
    cell.robot.baseLink = "base_link";
    cell.robot.tipLink = "flange";
    cell.tool.flangeFromTcp = poseFromXyzRpy({0, 0, 0.2}, {0, 0, 0});
    cell.homeJoints = {0.0, -0.3, 0.9, 0.0, 0.9, 0.0};
    auto loaded = robot::loadRobotModel(cell, kDemo);
    EXPECT_TRUE(loaded) << loaded.error().describe();
    model = *loaded;
    auto status = registry.loadLibrary(PDK_ROBOT_VIRTUAL_PLUGIN);
    EXPECT_TRUE(status) << status.error().describe();
    auto created = plugin::createAs<RobotControl>(registry, "VirtualRobotControl");
    EXPECT_TRUE(created) << created.error().describe();
    robot = *created;
    ServiceContext context;
    context.cell = &cell;
    context.dataDir = kDemo;
    context.robot = model;
    context.simulation = simulation;
    const auto* impl = registry.find(ServiceType::RobotControl, "VirtualRobotControl");
    EXPECT_TRUE(params::validate(impl->schema, params).empty());
    auto configured = robot->configure(params::withDefaults(impl->schema, params), context);
    EXPECT_TRUE(configured) << configured.error().describe();
  }
};

/// A smooth rest-to-rest motion q0 -> q1 in `seconds` (cosine profile), sampled every 10 ms.
JointTrajectory smoothMotion(const std::vector<double>& q0, const std::vector<double>& q1,
                             double seconds) {
  JointTrajectory t;
  const int steps = static_cast<int>(std::ceil(seconds / 0.01));
  for (int k = 0; k <= steps; ++k) {
    const double time = seconds * k / steps;
    const double s = 0.5 * (1 - std::cos(std::numbers::pi * time / seconds));
    TrajectoryPoint p;
    p.timeFromStart = time;
    for (std::size_t i = 0; i < q0.size(); ++i) p.positions.push_back(q0[i] + s * (q1[i] - q0[i]));
    t.points.push_back(std::move(p));
  }
  return t;
}

/// Waits until the simulated clock passes `seconds` (or 10 s of wall time pass, if it never does).
void waitForClock(const sim::SimulatedCell& simulation, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (simulation.now() < seconds && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

void expectJointsNear(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << "joint " << i;
}

const std::vector<double> kHome{0.0, -0.3, 0.9, 0.0, 0.9, 0.0};
const std::vector<double> kTarget{0.6, 0.1, 0.5, 0.3, 1.2, -0.4};

}  // namespace

TEST(VirtualRobotControl, NotConnectedBeforeConnect) {
  Fixture f;
  auto state = f.robot->jointState();
  ASSERT_FALSE(state);
  EXPECT_EQ(state.error().code, ErrorCode::NotConnected);
  auto run = f.robot->execute(smoothMotion(kHome, kTarget, 1.0), {});
  ASSERT_FALSE(run);
  EXPECT_EQ(run.error().code, ErrorCode::NotConnected);
}

TEST(VirtualRobotControl, StartsAtHomeAndPublishesTheTcp) {
  Fixture f;
  ASSERT_TRUE(f.robot->connect({}));
  auto state = f.robot->jointState();
  ASSERT_TRUE(state);
  EXPECT_EQ(state->positions, kHome);
  EXPECT_EQ(f.simulation->joints(), kHome);
  ASSERT_TRUE(f.simulation->tcpPose());
  EXPECT_TRUE(f.simulation->tcpPose()->isApprox(*f.model->tcpPose(kHome), 1e-12));
  f.robot->disconnect();
  EXPECT_FALSE(f.robot->jointState());
}

TEST(VirtualRobotControl, MovesAlongTheTrajectoryOnTheSimulatedClock) {
  Fixture f;
  ASSERT_TRUE(f.robot->connect({}));
  const auto motion = smoothMotion(kHome, kTarget, 1.5);
  auto result = f.robot->execute(motion, {});
  ASSERT_TRUE(result) << result.error().describe();
  EXPECT_NEAR(result->durationSeconds, 1.5, 1e-12);
  expectJointsNear(result->finalState.positions, kTarget);
  expectJointsNear(f.robot->jointState()->positions, kTarget);
  EXPECT_NEAR(f.simulation->now(), 1.5, 1e-9);
  EXPECT_TRUE(f.simulation->tcpPose()->isApprox(*f.model->tcpPose(kTarget), 1e-12));
  // Back again from where it stopped.
  auto back = f.robot->execute(smoothMotion(kTarget, kHome, 1.5), {});
  ASSERT_TRUE(back) << back.error().describe();
  expectJointsNear(back->finalState.positions, kHome);
}

TEST(VirtualRobotControl, SpeedOverrideStretchesTheDuration) {
  for (double percent : {100.0, 50.0, 20.0}) {
    Fixture f;
    ASSERT_TRUE(f.robot->connect({}));
    ASSERT_TRUE(f.robot->setSpeedOverride(percent));
    auto result = f.robot->execute(smoothMotion(kHome, kTarget, 1.2), {});
    ASSERT_TRUE(result) << result.error().describe();
    EXPECT_NEAR(result->durationSeconds, 1.2 / (percent / 100.0), 1e-9) << percent;
    EXPECT_NEAR(f.simulation->now(), result->durationSeconds, 1e-9);
    expectJointsNear(result->finalState.positions, kTarget);
  }
  Fixture f;
  EXPECT_EQ(f.robot->setSpeedOverride(0).error().code, ErrorCode::InvalidInput);
  EXPECT_EQ(f.robot->setSpeedOverride(150).error().code, ErrorCode::InvalidInput);
}

TEST(VirtualRobotControl, RefusesMotionsBeyondTheLimits) {
  Fixture f;
  ASSERT_TRUE(f.robot->connect({}));
  // joint_1 through 3 rad in 0.6 s peaks at 7.9 rad/s, its limit is 3.49 rad/s.
  auto fast = smoothMotion(kHome, {3.0, -0.3, 0.9, 0.0, 0.9, 0.0}, 0.6);
  auto result = f.robot->execute(fast, {});
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(result.error().message.find("joint_1"), std::string::npos) << result.error().message;
  EXPECT_NE(result.error().message.find("velocity limit"), std::string::npos);

  // 0.5 rad in 0.3 s stays under the velocity limit but needs 27 rad/s^2 (limit 7).
  auto abrupt = smoothMotion(kHome, {0.5, -0.3, 0.9, 0.0, 0.9, 0.0}, 0.3);
  result = f.robot->execute(abrupt, {});
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("acceleration limit"), std::string::npos)
      << result.error().message;
  EXPECT_NE(result.error().message.find("joint_1"), std::string::npos);

  // Out of joint_5's +-130 deg range.
  result = f.robot->execute(smoothMotion(kHome, {0, -0.3, 0.9, 0, 2.5, 0}, 3.0), {});
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("joint_5"), std::string::npos);
  // Nothing moved.
  EXPECT_EQ(f.robot->jointState()->positions, kHome);
  EXPECT_NEAR(f.simulation->now(), 0.0, 1e-12);

  // The same fast motion is fine when it is slow enough.
  EXPECT_TRUE(f.robot->execute(smoothMotion(kHome, {3.0, -0.3, 0.9, 0.0, 0.9, 0.0}, 2.5), {}));
}

TEST(VirtualRobotControl, RefusesMalformedTrajectories) {
  Fixture f;
  ASSERT_TRUE(f.robot->connect({}));
  auto elsewhere = smoothMotion({0.2, -0.3, 0.9, 0, 0.9, 0}, kTarget, 2.0);
  auto result = f.robot->execute(elsewhere, {});
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(result.error().message.find("starts at joint 'joint_1'"), std::string::npos);

  EXPECT_FALSE(f.robot->execute(JointTrajectory{}, {}));
  auto shortPoint = smoothMotion(kHome, kTarget, 1.0);
  shortPoint.points[3].positions.pop_back();
  EXPECT_FALSE(f.robot->execute(shortPoint, {}));
  auto nan = smoothMotion(kHome, kTarget, 1.0);
  nan.points[5].positions[2] = std::nan("");
  EXPECT_FALSE(f.robot->execute(nan, {}));
  auto backwards = smoothMotion(kHome, kTarget, 1.0);
  backwards.points[7].timeFromStart = 0.01;
  EXPECT_FALSE(f.robot->execute(backwards, {}));
  auto named = smoothMotion(kHome, kTarget, 2.0);
  named.jointNames = {"a1", "a2", "a3", "a4", "a5", "a6"};
  result = f.robot->execute(named, {});
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("'a1'"), std::string::npos);
  named.jointNames = f.model->jointNames();
  EXPECT_TRUE(f.robot->execute(named, {}));
}

TEST(VirtualRobotControl, HaltFromAnotherThreadStopsWithinOneControlPeriod) {
  Fixture f(nlohmann::json{{"real_time_factor", 1.0}, {"control_period", 4.0}});
  ASSERT_TRUE(f.robot->connect({}));
  const auto motion = smoothMotion(kHome, kTarget, 3.0);
  double clockAfterHalt = -1;
  std::thread stopper([&] {
    waitForClock(*f.simulation, 0.2);
    f.robot->halt();
    clockAfterHalt = f.simulation->now();
  });
  auto result = f.robot->execute(motion, {});
  stopper.join();
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::Aborted);
  EXPECT_NE(result.error().message.find("motion halted at t="), std::string::npos);
  // At most the control period in progress when halt() came was completed.
  EXPECT_LE(f.simulation->now(), clockAfterHalt + 0.004 + 1e-9);
  // The robot stands where the trajectory was at that time, short of the goal.
  const auto stoppedAt = motion.positionsAt(f.simulation->now());
  const auto state = f.robot->jointState()->positions;
  for (std::size_t i = 0; i < state.size(); ++i) EXPECT_NEAR(state[i], stoppedAt[i], 1e-9);
  EXPECT_GT(std::abs(state[0] - kTarget[0]), 0.1);
  // The next motion is accepted from there.
  EXPECT_TRUE(f.robot->execute(smoothMotion(state, kHome, 0.8), {}));
}

TEST(VirtualRobotControl, StopTokenStopsWithinOneControlPeriod) {
  Fixture f(nlohmann::json{{"real_time_factor", 1.0}});
  ASSERT_TRUE(f.robot->connect({}));
  std::stop_source source;
  double clockAfterStop = -1;
  std::thread stopper([&] {
    waitForClock(*f.simulation, 0.1);
    source.request_stop();
    clockAfterStop = f.simulation->now();
  });
  auto result = f.robot->execute(smoothMotion(kHome, kTarget, 3.0), source.get_token());
  stopper.join();
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::Aborted);
  EXPECT_LE(f.simulation->now(), clockAfterStop + 0.004 + 1e-9);
}

TEST(VirtualRobotControl, InjectedFaultAtTheNthExecution) {
  Fixture f(nlohmann::json{{"fault_at_execution", 2}});
  ASSERT_TRUE(f.robot->connect({}));
  ASSERT_TRUE(f.robot->execute(smoothMotion(kHome, kTarget, 1.5), {}));
  auto second = f.robot->execute(smoothMotion(kTarget, kHome, 1.5), {});
  ASSERT_FALSE(second);
  EXPECT_EQ(second.error().code, ErrorCode::HardwareFault);
  EXPECT_NE(second.error().message.find("virtual controller fault"), std::string::npos);
  EXPECT_NE(second.error().message.find("(injected)"), std::string::npos);
  // It stopped half-way; the third execution, from there, runs.
  const auto state = f.robot->jointState()->positions;
  EXPECT_GT(std::abs(state[0] - kHome[0]), 0.1);
  EXPECT_GT(std::abs(state[0] - kTarget[0]), 0.1);
  EXPECT_TRUE(f.robot->execute(smoothMotion(state, kHome, 1.5), {}));
}

TEST(VirtualRobotControl, FaultProbabilityOneFaultsEveryExecution) {
  Fixture f(nlohmann::json{{"fault_probability", 1.0}});
  ASSERT_TRUE(f.robot->connect({}));
  for (int i = 0; i < 3; ++i) {
    const auto from = f.robot->jointState()->positions;
    auto result = f.robot->execute(smoothMotion(from, kTarget, 1.5), {});
    ASSERT_FALSE(result);
    EXPECT_EQ(result.error().code, ErrorCode::HardwareFault);
  }
  Fixture never;
  ASSERT_TRUE(never.robot->connect({}));
  EXPECT_TRUE(never.robot->execute(smoothMotion(kHome, kTarget, 1.5), {}));
}

TEST(TrajectoryCheck, RetimingScalesTimesAndVelocities) {
  JointTrajectory t;
  t.points = {{{0.0}, {0.0}, 0.0}, {{1.0}, {2.0}, 1.0}};
  const auto slow = plugins::retimed(t, 0.5);
  EXPECT_DOUBLE_EQ(slow.points[1].timeFromStart, 2.0);
  EXPECT_DOUBLE_EQ(slow.points[1].velocities[0], 1.0);
  EXPECT_DOUBLE_EQ(slow.points[1].positions[0], 1.0);
}

TEST(VirtualRobotControl, TheBinVibratorOutputShakesTheSimulatedBin) {
  Fixture f;
  EXPECT_EQ(f.robot->setOutput("bin_vibrator", true).error().code, ErrorCode::NotConnected);
  ASSERT_TRUE(f.robot->connect({}));
  const auto version = f.simulation->pileVersion();
  ASSERT_TRUE(f.robot->setOutput("bin_vibrator", true));
  ASSERT_TRUE(f.robot->setOutput("bin_vibrator", false));
  EXPECT_GT(f.simulation->pileVersion(), version);
  const auto shake = f.simulation->takeAgitation();
  ASSERT_TRUE(shake);
  EXPECT_DOUBLE_EQ(*shake, 0.4);  // the default strength
  // Another name is refused with the output the controller has.
  const auto other = f.robot->setOutput("gripper_valve", true);
  ASSERT_FALSE(other);
  EXPECT_EQ(other.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(other.error().message.find("'bin_vibrator'"), std::string::npos);
  EXPECT_FALSE(f.simulation->takeAgitation());
}

TEST(VirtualRobotControl, WithoutOutputsSwitchingOneIsUnsupported) {
  Fixture f(nlohmann::json{{"bin_vibrator_output", ""}});
  ASSERT_TRUE(f.robot->connect({}));
  const auto status = f.robot->setOutput("bin_vibrator", true);
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::Unsupported);
  EXPECT_FALSE(f.simulation->takeAgitation());
}
