// PlcRobotControl against the PLC emulator (tests/devices/plc_emulator.py) on loopback: the
// RobotControl conformance suite in the demo cell, and every fault the PLC or the link can raise
// as a typed error naming the device, with the robot left standing.

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <map>
#include <thread>

#include "engine/test_suite/robot_control_suite.hpp"
#include "tests/devices/loopback_port.hpp"
#include "tests/devices/plc_emulator_process.hpp"

using namespace pdk;
using pdk::test_devices::PlcEmulator;
namespace fs = std::filesystem;

namespace {

constexpr int kBusy = 0, kFaultCode = 1, kActualJoints = 10;  // the emulator's default map
constexpr int kHaltCoil = 0, kFaultResetCoil = 1, kVibratorCoil = 8, kOverride = 2;

test_suite::Subject demoCell() {
  test_suite::Subject s;
  s.label = "PlcRobotControl";
  s.plugin = "PlcRobotControl";
  s.cellDir = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";
  s.pluginDirs = {PDK_BUILD_PLUGIN_DIR};
  return s;
}

class PlcRobot : public ::testing::Test {
 protected:
  void SetUp() override {
    harness_ = std::make_unique<test_suite::Harness>(demoCell());
    ASSERT_TRUE(harness_->ok()) << harness_->problem();
    std::string problem;
    emulator_ = PlcEmulator::start({harness_->cell().homeJoints}, problem);
    ASSERT_TRUE(emulator_) << problem;
    connectWith({});
  }
  /// A fresh PlcRobotControl on the emulator with `params`, connected.
  void connectWith(nlohmann::json params) {
    if (robot_) robot_->disconnect();
    params["port"] = emulator_->port();
    auto robot = harness_->create<RobotControl>("PlcRobotControl", params);
    ASSERT_TRUE(robot) << robot.error().describe();
    robot_ = *robot;
    auto connected = robot_->connect({});
    ASSERT_TRUE(connected) << connected.error().describe();
  }
  std::vector<double> joints() {
    auto state = robot_->jointState();
    EXPECT_TRUE(state) << state.error().describe();
    return state ? state->positions : std::vector<double>{};
  }
  /// A 2 s turn of the first joint by 0.6 rad, from where the robot is.
  JointTrajectory longMotion() {
    const auto q0 = joints();
    auto q1 = q0;
    q1[0] += 0.6;
    return test_suite::smoothMotion(harness_->context().robot->jointNames(), q0, q1, 2.0);
  }
  /// Runs `motion` and, once the PLC reports busy, calls `during`.
  Result<ExecutionResult> runAndThen(const JointTrajectory& motion,
                                     const std::function<void()>& during) {
    auto running = std::async(std::launch::async, [&] { return robot_->execute(motion, {}); });
    bool busy = false;
    for (int i = 0; i < 200 && !busy; ++i) {
      busy = emulator_->input(kBusy);
      if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(busy) << "the PLC never reported the axes busy";
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    during();
    EXPECT_EQ(running.wait_for(std::chrono::seconds(10)), std::future_status::ready)
        << "execute() must end when the PLC faults or the link is lost";
    return running.get();
  }
  /// The robot stands (the PLC does not report busy) short of the motion's goal.
  void expectStoodShortOf(const JointTrajectory& motion) {
    EXPECT_FALSE(emulator_->input(kBusy)) << "the axes still move";
    auto words = emulator_->bench().readInputRegisters(kActualJoints, 2, "test bench");
    ASSERT_TRUE(words);
    const double q0 = static_cast<std::int32_t>((std::uint32_t((*words)[0]) << 16) | (*words)[1]) / 1e6;
    EXPECT_GT(std::abs(motion.points.back().positions[0] - q0), 0.05)
        << "the robot went on to the goal";
  }

  std::unique_ptr<test_suite::Harness> harness_;
  std::unique_ptr<PlcEmulator> emulator_;
  std::shared_ptr<RobotControl> robot_;
};

}  // namespace

TEST(PlcRobotLink, NoPlcAtTheAddressIsNotFoundNamingIt) {
  test_suite::Harness harness(demoCell());
  ASSERT_TRUE(harness.ok()) << harness.problem();
  const int port = test_devices::unusedLoopbackPort();
  auto robot = harness.create<RobotControl>("PlcRobotControl", {{"port", port}});
  ASSERT_TRUE(robot) << robot.error().describe();
  auto connected = (*robot)->connect({});
  ASSERT_FALSE(connected);
  EXPECT_EQ(connected.error().code, ErrorCode::NotFound) << connected.error().describe();
  EXPECT_NE(connected.error().message.find("PlcRobotControl at 127.0.0.1:" + std::to_string(port)),
            std::string::npos)
      << connected.error().message;
  EXPECT_NE(connected.error().message.find("check"), std::string::npos);
  auto state = (*robot)->jointState();
  ASSERT_FALSE(state);
  EXPECT_EQ(state.error().code, ErrorCode::NotConnected);
}

TEST(PlcRobotMap, APlcProgramWithItsOwnMapAndWordOrderIsDrivenThroughTheParameters) {
  test_suite::Harness harness(demoCell());
  ASSERT_TRUE(harness.ok()) << harness.problem();
  PlcEmulator::Options options{harness.cell().homeJoints};
  options.robotOffset = 200;
  options.lowWordFirst = true;
  std::string problem;
  auto emulator = PlcEmulator::start(options, problem);
  ASSERT_TRUE(emulator) << problem;
  nlohmann::json map;
  for (const auto& [key, address] :
       std::map<std::string, int>{{"move_sequence", 0}, {"segment_time", 1}, {"speed_override", 2},
                                  {"heartbeat", 3}, {"target_joints", 10}, {"acknowledge", 0},
                                  {"fault_code", 1}, {"actual_joints", 10}, {"busy", 0},
                                  {"in_position", 1}, {"safety_ok", 2}, {"estop", 3},
                                  {"halt", 0}, {"fault_reset", 1}})
    map[key] = address + 200;
  auto robot = harness.create<RobotControl>(
      "PlcRobotControl", {{"port", emulator->port()}, {"map", map}, {"word_order", "low_first"},
                          {"outputs", {{{"name", "bin_vibrator"}, {"coil", 208}}}}});
  ASSERT_TRUE(robot) << robot.error().describe();
  ASSERT_TRUE((*robot)->connect({}));
  auto start = (*robot)->jointState();
  ASSERT_TRUE(start) << start.error().describe();
  for (std::size_t i = 0; i < start->positions.size(); ++i)
    EXPECT_NEAR(start->positions[i], harness.cell().homeJoints[i], 1e-6)
        << "joint " << i << " read low word first";
  auto goal = start->positions;
  goal[0] -= 0.2;
  goal[2] += 0.1;
  auto moved = (*robot)->execute(
      test_suite::smoothMotion(harness.context().robot->jointNames(), start->positions, goal, 0.4),
      {});
  ASSERT_TRUE(moved) << moved.error().describe();
  for (std::size_t i = 0; i < goal.size(); ++i)
    EXPECT_NEAR(moved->finalState.positions[i], goal[i], 1e-6) << "joint " << i;
  ASSERT_TRUE((*robot)->setOutput("bin_vibrator", true));
  EXPECT_TRUE(emulator->coil(208));
}

TEST_F(PlcRobot, APlcFaultDuringAMotionIsAHardwareFaultNamingItAndTheRobotStands) {
  const auto motion = longMotion();
  auto result = runAndThen(motion, [&] { ASSERT_TRUE(emulator_->setRig(test_devices::kRigFault, 2)); });
  ASSERT_FALSE(result) << "a faulted motion does not report success";
  EXPECT_EQ(result.error().code, ErrorCode::HardwareFault) << result.error().describe();
  EXPECT_NE(result.error().message.find("PLC fault 2 (following error too large)"),
            std::string::npos)
      << result.error().message;
  EXPECT_NE(result.error().message.find("acknowledge"), std::string::npos);
  expectStoodShortOf(motion);
  EXPECT_TRUE(emulator_->coil(kHaltCoil)) << "PickingDK set the halt coil";

  // Until the fault is acknowledged on the PLC, no motion starts.
  const auto before = joints();
  auto refused = robot_->execute(test_suite::smoothMotion(harness_->context().robot->jointNames(),
                                                          before, before, 0.2),
                                 {});
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, ErrorCode::HardwareFault) << refused.error().describe();
  EXPECT_NE(refused.error().message.find("before the motion"), std::string::npos);

  ASSERT_TRUE(emulator_->writeCoil(kFaultResetCoil, true));
  for (int i = 0; i < 100 && emulator_->inputRegister(kFaultCode) != 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  auto q = joints();
  auto q1 = q;
  q1[0] -= 0.1;
  auto resumed = robot_->execute(
      test_suite::smoothMotion(harness_->context().robot->jointNames(), q, q1, 0.3), {});
  EXPECT_TRUE(resumed) << "after the fault reset the robot moves again: "
                       << resumed.error().describe();
}

TEST_F(PlcRobot, AnEmergencyStopDuringAMotionIsAHardwareFaultAndTheRobotStands) {
  const auto motion = longMotion();
  auto result =
      runAndThen(motion, [&] { ASSERT_TRUE(emulator_->setRig(test_devices::kRigEstop, 1)); });
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::HardwareFault) << result.error().describe();
  EXPECT_NE(result.error().message.find("emergency stop pressed"), std::string::npos)
      << result.error().message;
  expectStoodShortOf(motion);
}

TEST_F(PlcRobot, ALinkLostDuringAMotionIsNotConnectedAndThePlcStopsTheRobot) {
  // The whole motion in one waypoint: the PLC has a target 2 s away when the link goes, and only
  // its watchdog can stop the axes.
  connectWith({{"waypoint_spacing", 5000.0}});
  const auto motion = longMotion();
  auto result = runAndThen(
      motion, [&] { ASSERT_TRUE(emulator_->setRig(test_devices::kRigCutLinkMs, 1500)); });
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::NotConnected) << result.error().describe();
  EXPECT_NE(result.error().message.find("PlcRobotControl at 127.0.0.1"), std::string::npos)
      << result.error().message;
  EXPECT_NE(result.error().message.find("Restore the link"), std::string::npos);
  // Once the link is back: the PLC's watchdog stopped the axes when the heartbeat stalled.
  EXPECT_EQ(emulator_->inputRegister(kFaultCode), 4) << "watchdog fault";
  expectStoodShortOf(motion);
}

TEST_F(PlcRobot, OutputsAreCoilsOfThePlcAndUnknownOnesAreNamed) {
  ASSERT_TRUE(robot_->setOutput("bin_vibrator", true));
  EXPECT_TRUE(emulator_->coil(kVibratorCoil));
  ASSERT_TRUE(robot_->setOutput("bin_vibrator", false));
  EXPECT_FALSE(emulator_->coil(kVibratorCoil));
  auto unknown = robot_->setOutput("light", true);
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(unknown.error().message.find("'bin_vibrator'"), std::string::npos)
      << unknown.error().message;
}

TEST_F(PlcRobot, TheSpeedOverrideIsWrittenToThePlc) {
  ASSERT_TRUE(robot_->setSpeedOverride(40));
  auto value = emulator_->bench().readHoldingRegisters(kOverride, 1, "test bench");
  ASSERT_TRUE(value);
  EXPECT_EQ(value->front(), 40);
}

TEST_F(PlcRobot, ARegisterMapThatDoesNotFitThePlcIsRefusedAtConnect) {
  auto robot = harness_->create<RobotControl>(
      "PlcRobotControl", {{"port", emulator_->port()}, {"map", {{"estop", 4000}}}});
  ASSERT_TRUE(robot) << robot.error().describe();
  auto connected = (*robot)->connect({});
  ASSERT_FALSE(connected);
  EXPECT_EQ(connected.error().code, ErrorCode::InvalidParameter) << connected.error().describe();
  EXPECT_NE(connected.error().message.find("register map"), std::string::npos)
      << connected.error().message;
}

namespace {

pdk::test_suite::Subject plcRobotInDemoCell() {
  pdk::test_suite::Subject s;
  s.label = "PlcRobotControl";
  s.plugin = "PlcRobotControl";
  s.cellDir = std::filesystem::path(PDK_SOURCE_DIR) / "resources/cells/demo";
  s.pluginDirs = {PDK_BUILD_PLUGIN_DIR};
  s.prepare = [](pdk::test_suite::Harness& harness, nlohmann::json& params) {
    // One emulator per test process (ctest runs each test in its own), standing at home.
    static std::unique_ptr<pdk::test_devices::PlcEmulator> emulator;
    if (!emulator) {
      std::string problem;
      emulator = pdk::test_devices::PlcEmulator::start({harness.cell().homeJoints}, problem);
      ASSERT_TRUE(emulator) << problem;
    }
    params["port"] = emulator->port();
  };
  return s;
}

}  // namespace

namespace pdk::test_suite {

INSTANTIATE_TEST_SUITE_P(Emulated, RobotControlConformance, ::testing::Values(plcRobotInDemoCell()),
                         SubjectName{});

}  // namespace pdk::test_suite
