// SocketRobotControl against `pdk robot-sim` (the virtual robot behind the robot link protocol)
// on loopback: the RobotControl conformance suite in the demo cell, state, outputs and inputs,
// and every fault of the link as a typed error naming the device, with the robot left standing.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>

#include <chrono>
#include <future>
#include <thread>

#include "engine/test_suite/robot_control_suite.hpp"
#include "plugins/robot_socket/socket_robot_control.hpp"
#include "tests/devices/loopback_port.hpp"
#include "tests/devices/robot_sim_process.hpp"

using namespace pdk;
using pdk::test_devices::RobotSim;
namespace fs = std::filesystem;

namespace {

const std::string kDemoCell = PDK_SOURCE_DIR "/resources/cells/demo";

test_suite::Subject demoCell() {
  test_suite::Subject s;
  s.label = "SocketRobotControl";
  s.plugin = "SocketRobotControl";
  s.cellDir = kDemoCell;
  s.pluginDirs = {PDK_BUILD_PLUGIN_DIR};
  return s;
}

class SocketRobot : public ::testing::Test {
 protected:
  /// Starts robot-sim with `options` and connects a SocketRobotControl to it.
  void startWith(const std::vector<std::string>& options) {
    harness_ = std::make_unique<test_suite::Harness>(demoCell());
    ASSERT_TRUE(harness_->ok()) << harness_->problem();
    std::string problem;
    sim_ = RobotSim::start(kDemoCell, options, problem);
    ASSERT_TRUE(sim_) << problem;
    robot_ = connected();
    ASSERT_TRUE(robot_);
  }
  /// A new SocketRobotControl on the simulator, connected.
  std::shared_ptr<plugins::SocketRobotControl> connected(nlohmann::json params = {}) {
    params["port"] = sim_->port();
    auto robot = harness_->create<RobotControl>("SocketRobotControl", params);
    EXPECT_TRUE(robot) << robot.error().describe();
    if (!robot) return nullptr;
    auto socket = std::dynamic_pointer_cast<plugins::SocketRobotControl>(*robot);
    auto status = socket->connect({});
    EXPECT_TRUE(status) << status.error().describe();
    return status ? socket : nullptr;
  }
  const std::vector<std::string>& names() { return harness_->context().robot->jointNames(); }
  std::vector<double> joints(plugins::SocketRobotControl& robot) {
    auto state = robot.jointState();
    EXPECT_TRUE(state) << state.error().describe();
    return state ? state->positions : std::vector<double>{};
  }
  /// A 2 s turn of the first joint by 0.6 rad, from where the robot is.
  JointTrajectory longMotion() {
    const auto q0 = joints(*robot_);
    auto q1 = q0;
    q1[0] += 0.6;
    return test_suite::smoothMotion(names(), q0, q1, 2.0);
  }
  /// The motion's error, which must come within 10 s.
  Error failedMotion(const JointTrajectory& motion) {
    const auto start = std::chrono::steady_clock::now();
    auto result = robot_->execute(motion, {});
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
    EXPECT_FALSE(result) << "the motion must not report success";
    return result ? Error{} : result.error();
  }
  /// Through a new connection: the robot stands, halted, short of the motion's goal.
  void expectHaltedShortOf(const JointTrajectory& motion) {
    std::shared_ptr<plugins::SocketRobotControl> fresh;
    for (int attempt = 0; attempt < 50 && !fresh; ++attempt) {  // a stalled robot answers late
      params_["port"] = sim_->port();
      auto robot = harness_->create<RobotControl>("SocketRobotControl", params_);
      ASSERT_TRUE(robot);
      fresh = std::dynamic_pointer_cast<plugins::SocketRobotControl>(*robot);
      if (!fresh->connect({})) {
        fresh.reset();
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
    ASSERT_TRUE(fresh) << "the robot accepts a new connection after the fault";
    auto first = fresh->robotState();
    ASSERT_TRUE(first) << first.error().describe();
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    auto second = fresh->robotState();
    ASSERT_TRUE(second) << second.error().describe();
    EXPECT_FALSE(second->flags & robot_link::kMoving) << "the robot still moves";
    EXPECT_EQ(first->positions, second->positions) << "the robot stands";
    EXPECT_GT(std::abs(motion.points.back().positions[0] - second->positions[0]), 0.05)
        << "the robot went on to the goal";
  }

  nlohmann::json params_ = nlohmann::json::object();
  std::unique_ptr<test_suite::Harness> harness_;
  std::unique_ptr<RobotSim> sim_;
  std::shared_ptr<plugins::SocketRobotControl> robot_;
};

}  // namespace

TEST(SocketRobotLink, NoRobotAtTheAddressIsNotFoundNamingIt) {
  test_suite::Harness harness(demoCell());
  ASSERT_TRUE(harness.ok()) << harness.problem();
  const int port = test_devices::unusedLoopbackPort();
  auto robot = harness.create<RobotControl>("SocketRobotControl", {{"port", port}});
  ASSERT_TRUE(robot) << robot.error().describe();
  auto connected = (*robot)->connect({});
  ASSERT_FALSE(connected);
  EXPECT_EQ(connected.error().code, ErrorCode::NotFound) << connected.error().describe();
  EXPECT_NE(connected.error().message.find("SocketRobotControl at 127.0.0.1:" + std::to_string(port)),
            std::string::npos)
      << connected.error().message;
  EXPECT_NE(connected.error().message.find("check"), std::string::npos);
  auto state = (*robot)->jointState();
  ASSERT_FALSE(state);
  EXPECT_EQ(state.error().code, ErrorCode::NotConnected);
}

TEST_F(SocketRobot, MovesStreamsItsStateAndSwitchesOutputsAndReadsInputs) {
  startWith({"--input", "door_closed=1", "--input", "part_sensor=0"});
  const auto motion = longMotion();
  std::vector<robot_link::State> seen;
  auto watcher = connected();  // a second client watches the motion
  ASSERT_TRUE(watcher);
  std::jthread watching([&](std::stop_token stop) {
    while (!stop.stop_requested()) {
      if (auto s = watcher->robotState()) seen.push_back(*s);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  auto moved = robot_->execute(motion, {});
  watching.request_stop();
  watching.join();
  ASSERT_TRUE(moved) << moved.error().describe();
  EXPECT_GT(moved->durationSeconds, 1.9);
  for (std::size_t i = 0; i < names().size(); ++i)
    EXPECT_NEAR(moved->finalState.positions[i], motion.points.back().positions[i], 1e-6);
  std::size_t moving = 0;
  for (const auto& s : seen)
    if (s.flags & robot_link::kMoving) ++moving;
  EXPECT_GT(moving, 5u) << "the watcher saw the robot move";

  // The state carries the TCP of the robot's joints, in the robot's base frame.
  auto state = robot_->robotState();
  ASSERT_TRUE(state) << state.error().describe();
  ASSERT_TRUE(state->flags & robot_link::kTcpValid);
  const auto& model = *harness_->context().robot;
  const auto world = model.tcpPose(state->positions);
  ASSERT_TRUE(world);
  const Pose tcp = model.worldFromBase().inverse() * *world;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(state->tcp[i], tcp.translation()[i], 1e-9);
  const Eigen::Quaterniond q(tcp.rotation());
  EXPECT_NEAR(std::abs(q.dot(Eigen::Quaterniond(state->tcp[6], state->tcp[3], state->tcp[4],
                                                state->tcp[5]))),
              1.0, 1e-9);

  EXPECT_TRUE(robot_->setOutput("bin_vibrator", true));
  auto unknown = robot_->setOutput("coffee_machine", true);
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().code, ErrorCode::InvalidInput) << unknown.error().describe();
  EXPECT_NE(unknown.error().message.find("bin_vibrator"), std::string::npos)
      << unknown.error().message;
  auto door = robot_->readInput("door_closed");
  ASSERT_TRUE(door) << door.error().describe();
  EXPECT_TRUE(*door);
  auto sensor = robot_->readInput("part_sensor");
  ASSERT_TRUE(sensor);
  EXPECT_FALSE(*sensor);
  auto none = robot_->readInput("nothing");
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("door_closed"), std::string::npos) << none.error().message;
}

TEST_F(SocketRobot, AMotionFromASecondClientWhileOneRunsIsRefusedAsBusy) {
  startWith({});
  const auto motion = longMotion();
  auto second = connected();
  ASSERT_TRUE(second);
  auto running = std::async(std::launch::async, [&] { return robot_->execute(motion, {}); });
  bool moving = false;  // the second client sees the first one's motion under way
  for (int i = 0; i < 500 && !moving; ++i) {
    auto state = second->robotState();
    moving = state && (state->flags & robot_link::kMoving);
    if (!moving) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(moving) << "the first motion never started";
  const auto q = joints(*second);
  auto refused = second->execute(test_suite::smoothMotion(names(), q, q, 0.2), {});
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, ErrorCode::HardwareFault) << refused.error().describe();
  EXPECT_NE(refused.error().message.find("still runs"), std::string::npos)
      << refused.error().message;
  ASSERT_EQ(running.wait_for(std::chrono::seconds(10)), std::future_status::ready);
  EXPECT_TRUE(running.get()) << "the first motion was not disturbed";
}

TEST_F(SocketRobot, ARobotFaultDuringAMotionIsAHardwareFaultAndTheRobotStands) {
  startWith({"--fault-at-motion", "1"});
  const auto motion = longMotion();
  const auto error = failedMotion(motion);
  EXPECT_EQ(error.code, ErrorCode::HardwareFault) << error.describe();
  EXPECT_NE(error.message.find("SocketRobotControl at 127.0.0.1"), std::string::npos)
      << error.message;
  EXPECT_NE(error.message.find("robot fault 1"), std::string::npos) << error.message;
  auto state = robot_->robotState();
  ASSERT_TRUE(state) << "the link stays up after a robot fault: " << state.error().describe();
  EXPECT_TRUE(state->flags & robot_link::kFaulted);
  expectHaltedShortOf(motion);
  // The next motion runs.
  const auto q = joints(*robot_);
  auto q1 = q;
  q1[0] -= 0.05;
  auto resumed = robot_->execute(test_suite::smoothMotion(names(), q, q1, 0.3), {});
  EXPECT_TRUE(resumed) << resumed.error().describe();
}

TEST_F(SocketRobot, ALinkLostDuringAMotionIsNotConnectedAndTheRobotHalts) {
  startWith({"--drop-link-at-motion", "1"});
  const auto motion = longMotion();
  const auto error = failedMotion(motion);
  EXPECT_EQ(error.code, ErrorCode::NotConnected) << error.describe();
  EXPECT_NE(error.message.find("SocketRobotControl at 127.0.0.1"), std::string::npos)
      << error.message;
  EXPECT_NE(error.message.find("connect again"), std::string::npos) << error.message;
  auto state = robot_->jointState();
  ASSERT_FALSE(state);
  EXPECT_EQ(state.error().code, ErrorCode::NotConnected);
  expectHaltedShortOf(motion);
  // connect() opens a new link and the robot moves again.
  ASSERT_TRUE(robot_->connect({}));
  const auto q = joints(*robot_);
  auto q1 = q;
  q1[0] -= 0.05;
  auto resumed = robot_->execute(test_suite::smoothMotion(names(), q, q1, 0.3), {});
  EXPECT_TRUE(resumed) << resumed.error().describe();
}

TEST_F(SocketRobot, GarbageFromTheRobotIsAFormatErrorAndTheRobotHalts) {
  startWith({"--garbage-at-motion", "1"});
  const auto motion = longMotion();
  const auto error = failedMotion(motion);
  EXPECT_EQ(error.code, ErrorCode::FormatError) << error.describe();
  EXPECT_NE(error.message.find("magic"), std::string::npos) << error.message;
  EXPECT_NE(error.message.find("SocketRobotControl at 127.0.0.1"), std::string::npos);
  expectHaltedShortOf(motion);
}

TEST_F(SocketRobot, AnOversizedMessageIsLimitExceededAndTheRobotHalts) {
  startWith({"--oversized-at-motion", "1"});
  const auto motion = longMotion();
  const auto error = failedMotion(motion);
  EXPECT_EQ(error.code, ErrorCode::LimitExceeded) << error.describe();
  EXPECT_NE(error.message.find("limit"), std::string::npos) << error.message;
  expectHaltedShortOf(motion);
}

TEST_F(SocketRobot, AStalledStateStreamIsATimeoutAndTheRobotHalts) {
  startWith({"--stall-at-motion", "1", "--stall-seconds", "1.5"});
  const auto motion = longMotion();
  const auto error = failedMotion(motion);
  // The state time-out noticed it (not the motion's own time-out, "did not end within").
  EXPECT_EQ(error.code, ErrorCode::Timeout) << error.describe();
  EXPECT_NE(error.message.find("no state"), std::string::npos) << error.message;
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // the stall ends
  expectHaltedShortOf(motion);
}

// The robot's side of bad input: what is no message, a message announcing more than the limit,
// or one of another version is answered with a protocol fault and the link is closed; a motion
// under way halts.
TEST_F(SocketRobot, TheRobotAnswersBadInputWithAProtocolFaultClosesTheLinkAndHalts) {
  startWith({});
  const std::vector<std::vector<std::uint8_t>> bad = {
      {'G', 'E', 'T', ' ', '/', ' ', 'H', 'T', 'T', 'P', '/', '1', '.', '1', '\r', '\n'},
      {'P', 'D', 'K', 'R', 1, 0, 5, 0, 9, 0, 0, 0, 0xff, 0xff, 0xff, 0x7f},
      {'P', 'D', 'K', 'R', 9, 0, 3, 0, 9, 0, 0, 0, 0, 0, 0, 0}};
  for (const auto& bytes : bad) {
    // A motion runs on another connection while the bad input arrives on its own link.
    auto raw = robot_link::TcpLink::connect("127.0.0.1", sim_->port(), 1.0, {}, "test client");
    ASSERT_TRUE(raw) << raw.error().describe();
    ASSERT_TRUE((*raw)->sendRaw(bytes, 1.0));
    auto reply = (*raw)->receiveMessage(5.0);
    ASSERT_TRUE(reply) << reply.error().describe();
    const auto* fault = std::get_if<robot_link::Fault>(&reply->second);
    ASSERT_TRUE(fault) << "a fault answers bad input";
    EXPECT_EQ(fault->code, robot_link::kFaultProtocol);
    EXPECT_FALSE(fault->text.empty());
    auto closed = (*raw)->receive(5.0);
    ASSERT_FALSE(closed);
    EXPECT_EQ(closed.error().code, ErrorCode::NotConnected) << closed.error().describe();
  }
  // The same on the link of a motion under way: the robot halts.
  const auto motion = longMotion();
  auto raw = robot_link::TcpLink::connect("127.0.0.1", sim_->port(), 1.0, {}, "test client");
  ASSERT_TRUE(raw);
  robot_link::Move move{7, 0, robot_link::kLastChunk, {}};
  for (const auto& p : motion.points) move.waypoints.push_back({p.timeFromStart, p.positions});
  ASSERT_TRUE((*raw)->send(move, 3, 1.0));
  auto ack = (*raw)->receiveMessage(5.0);
  ASSERT_TRUE(ack) << ack.error().describe();
  ASSERT_TRUE(std::holds_alternative<robot_link::Ack>(ack->second));
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  ASSERT_TRUE((*raw)->sendRaw(bad[0], 1.0));
  expectHaltedShortOf(motion);
}

TEST(SocketRobotLink, ARobotOfAnotherProtocolVersionIsUnsupportedNamingBoth) {
  test_suite::Harness harness(demoCell());
  ASSERT_TRUE(harness.ok()) << harness.problem();
  std::string problem;
  auto sim = RobotSim::start(kDemoCell, {"--protocol-version", "2"}, problem);
  ASSERT_TRUE(sim) << problem;
  auto robot = harness.create<RobotControl>("SocketRobotControl", {{"port", sim->port()}});
  ASSERT_TRUE(robot);
  auto connected = (*robot)->connect({});
  ASSERT_FALSE(connected);
  EXPECT_EQ(connected.error().code, ErrorCode::Unsupported) << connected.error().describe();
  EXPECT_NE(connected.error().message.find("version 2"), std::string::npos)
      << connected.error().message;
  EXPECT_NE(connected.error().message.find("version 1"), std::string::npos);
}

TEST(SocketRobotLink, WithConnectionListenTheRobotProgramConnectsOutToPickingDK) {
  test_suite::Harness harness(demoCell());
  ASSERT_TRUE(harness.ok()) << harness.problem();
  const int port = test_devices::unusedLoopbackPort();
  auto robot = harness.create<RobotControl>(
      "SocketRobotControl",
      {{"connection", "listen"}, {"port", port}, {"connect_timeout", 300.0}});
  ASSERT_TRUE(robot) << robot.error().describe();
  // Nobody connects: a time-out naming what to check.
  auto alone = (*robot)->connect({});
  ASSERT_FALSE(alone);
  EXPECT_EQ(alone.error().code, ErrorCode::Timeout) << alone.error().describe();
  EXPECT_NE(alone.error().message.find("no robot program connected"), std::string::npos)
      << alone.error().message;

  std::string problem;
  auto sim = RobotSim::start(kDemoCell, {"--connect-to", "127.0.0.1:" + std::to_string(port)},
                             problem);
  ASSERT_TRUE(sim) << problem;
  auto patient = harness.create<RobotControl>(
      "SocketRobotControl",
      {{"connection", "listen"}, {"port", port}, {"connect_timeout", 20000.0}});
  ASSERT_TRUE(patient);
  auto connected = (*patient)->connect({});
  ASSERT_TRUE(connected) << connected.error().describe();
  auto q = (*patient)->jointState();
  ASSERT_TRUE(q) << q.error().describe();
  auto q1 = q->positions;
  q1[1] += 0.05;
  auto moved = (*patient)->execute(
      test_suite::smoothMotion(harness.context().robot->jointNames(), q->positions, q1, 0.3), {});
  ASSERT_TRUE(moved) << moved.error().describe();
  EXPECT_NEAR(moved->finalState.positions[1], q1[1], 1e-6);
}

TEST(SocketRobotLink, MessagesPaddedTo16ByteRecordsFlowBothWays) {
  test_suite::Harness harness(demoCell());
  ASSERT_TRUE(harness.ok()) << harness.problem();
  std::string problem;
  auto sim = RobotSim::start(kDemoCell, {"--pad-to-16"}, problem);
  ASSERT_TRUE(sim) << problem;
  auto robot = harness.create<RobotControl>("SocketRobotControl",
                                            {{"port", sim->port()}, {"pad_to_16", true}});
  ASSERT_TRUE(robot);
  ASSERT_TRUE((*robot)->connect({}));
  auto q = (*robot)->jointState();
  ASSERT_TRUE(q) << q.error().describe();
  auto q1 = q->positions;
  q1[0] -= 0.05;
  auto moved = (*robot)->execute(
      test_suite::smoothMotion(harness.context().robot->jointNames(), q->positions, q1, 0.3), {});
  ASSERT_TRUE(moved) << moved.error().describe();
  EXPECT_NEAR(moved->finalState.positions[0], q1[0], 1e-6);
  EXPECT_TRUE((*robot)->setOutput("bin_vibrator", false));
}

namespace {

/// Runs `pdk robot-sim ARGS` (bounded to 20 s), its exit code and output.
std::pair<int, std::string> robotSimCommand(const std::string& args) {
  const std::string command = "timeout 20 " + std::string(PDK_CLI) + " robot-sim --plugin-dir " +
                              PDK_BUILD_PLUGIN_DIR + " " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  std::string out;
  char buffer[512];
  while (pipe && std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
  const int status = pipe ? ::pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace

TEST(RobotSimCommand, MistakesOnTheCommandLineAreNamedAndNothingListens) {
  const std::string cell = " --cell " + kDemoCell;
  struct Case {
    std::string args, says;
  };
  for (const auto& c : std::vector<Case>{
           {"--cell /nonexistent/cell", "cannot read the cell"},
           {cell + " --host 999.1.2.3", "is no IPv4 address"},
           {cell + " --input door", "is not NAME=0 or NAME=1"},
           {cell + " --connect-to localhost", "is not HOST:PORT"}}) {
    const auto [code, out] = robotSimCommand(c.args);
    EXPECT_EQ(code, 1) << c.args << ": " << out;
    EXPECT_NE(out.find(c.says), std::string::npos) << c.args << ": " << out;
    EXPECT_EQ(out.find("listening on"), std::string::npos) << c.args << ": " << out;
  }
  // A port that is taken.
  std::string problem;
  auto sim = RobotSim::start(kDemoCell, {}, problem);
  ASSERT_TRUE(sim) << problem;
  const auto [code, out] = robotSimCommand(cell + " --port " + std::to_string(sim->port()));
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("cannot listen on 127.0.0.1:" + std::to_string(sim->port())),
            std::string::npos)
      << out;
}

namespace {

pdk::test_suite::Subject socketRobotInDemoCell() {
  auto s = demoCell();
  s.prepare = [](pdk::test_suite::Harness&, nlohmann::json& params) {
    // One simulator per test process (ctest runs each test in its own), standing at home.
    static std::unique_ptr<RobotSim> sim;
    if (!sim) {
      std::string problem;
      sim = RobotSim::start(kDemoCell, {}, problem);
      ASSERT_TRUE(sim) << problem;
    }
    params["port"] = sim->port();
  };
  return s;
}

}  // namespace

namespace pdk::test_suite {

INSTANTIATE_TEST_SUITE_P(RobotSim, RobotControlConformance,
                         ::testing::Values(socketRobotInDemoCell()), SubjectName{});

}  // namespace pdk::test_suite
