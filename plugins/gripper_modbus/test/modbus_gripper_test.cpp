// ModbusGripper against the PLC emulator (tests/devices/plc_emulator.py) on loopback: the
// GripperControl conformance suite in the demo cell, and the grip check, the loss of a carried
// part, a lost supply, a lost link and halt, each with its typed error and the tool left holding.

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <thread>

#include "engine/test_suite/gripper_control_suite.hpp"
#include "plugins/gripper_modbus/modbus_gripper.hpp"
#include "tests/devices/loopback_port.hpp"
#include "tests/devices/plc_emulator_process.hpp"

using namespace pdk;
using pdk::test_devices::PlcEmulator;
namespace fs = std::filesystem;

namespace {

constexpr int kOnCoil = 100, kBlowOffCoil = 101, kPartPresent = 100;  // the emulator's map

/// The log lines a service wrote, waited for with a bound.
class LogLines {
 public:
  std::function<void(LogLevel, const std::string&)> sink() {
    return [this](LogLevel, const std::string& line) {
      std::lock_guard lock(mutex_);
      lines_.push_back(line);
      changed_.notify_all();
    };
  }
  bool waitFor(const std::string& text, std::chrono::seconds limit) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, limit, [&] {
      for (const auto& l : lines_)
        if (l.find(text) != std::string::npos) return true;
      return false;
    });
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::string> lines_;
};

class ModbusGripperOnEmulator : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string problem;
    emulator_ = PlcEmulator::start({}, problem);
    ASSERT_TRUE(emulator_) << problem;
    connectWith({});
  }
  void connectWith(nlohmann::json params) {
    params["port"] = emulator_->port();
    context_.log = log_.sink();
    const auto schema = plugins::ModbusGripper::schema();
    ASSERT_EQ(params::describe(params::validate(schema, params)), "");
    gripper_ = std::make_unique<plugins::ModbusGripper>();
    ASSERT_TRUE(gripper_->configure(params::withDefaults(schema, params), context_));
    auto connected = gripper_->connect({});
    ASSERT_TRUE(connected) << connected.error().describe();
  }
  void gripAPart() {
    ASSERT_TRUE(emulator_->setRig(test_devices::kRigPartAtTool, 1));
    auto grip = gripper_->command({ToolAction::Grip}, {});
    ASSERT_TRUE(grip) << grip.error().describe();
    ASSERT_TRUE(grip->state.holding);
  }

  std::unique_ptr<PlcEmulator> emulator_;
  cell::Cell cell_;  // a vacuum tool
  ServiceContext context_{&cell_};
  LogLines log_;
  std::unique_ptr<plugins::ModbusGripper> gripper_;
};

}  // namespace

TEST(ModbusGripperLink, NoCouplerAtTheAddressIsNotFoundNamingIt) {
  cell::Cell cell;
  ServiceContext context{&cell};
  plugins::ModbusGripper gripper;
  const int port = test_devices::unusedLoopbackPort();
  ASSERT_TRUE(gripper.configure(
      params::withDefaults(plugins::ModbusGripper::schema(), {{"port", port}}), context));
  auto connected = gripper.connect({});
  ASSERT_FALSE(connected);
  EXPECT_EQ(connected.error().code, ErrorCode::NotFound) << connected.error().describe();
  EXPECT_NE(connected.error().message.find("ModbusGripper at 127.0.0.1:" + std::to_string(port)),
            std::string::npos)
      << connected.error().message;
}

TEST(ModbusGripperConfig, ARequiredInputLeftUnwiredIsRefused) {
  cell::Cell cell;
  ServiceContext context{&cell};
  plugins::ModbusGripper gripper;
  auto configured = gripper.configure(
      params::withDefaults(plugins::ModbusGripper::schema(), {{"map", {{"part_present", -1}}}}),
      context);
  ASSERT_FALSE(configured);
  EXPECT_EQ(configured.error().code, ErrorCode::InvalidParameter);
  EXPECT_NE(configured.error().message.find("map.part_present"), std::string::npos);
}

TEST(ModbusGripperMap, ACouplerWithItsOwnIoMapIsDrivenThroughTheParameters) {
  PlcEmulator::Options options;
  options.toolOffset = 300;
  std::string problem;
  auto emulator = PlcEmulator::start(options, problem);
  ASSERT_TRUE(emulator) << problem;
  cell::Cell cell;
  ServiceContext context{&cell};
  plugins::ModbusGripper gripper;
  const nlohmann::json map = {{"on", 400}, {"blow_off", 401}, {"part_present", 400},
                              {"supply_ok", 401}, {"vacuum_level", 400}};
  ASSERT_TRUE(gripper.configure(
      params::withDefaults(plugins::ModbusGripper::schema(),
                           {{"port", emulator->port()}, {"map", map}}),
      context));
  ASSERT_TRUE(gripper.connect({}));
  ASSERT_TRUE(emulator->setRig(test_devices::kRigPartAtTool, 1));
  auto grip = gripper.command({ToolAction::Grip}, {});
  ASSERT_TRUE(grip) << grip.error().describe();
  EXPECT_TRUE(grip->state.holding);
  EXPECT_LT(grip->state.vacuumKpa, -40.0) << "the vacuum level register at 400 was read";
  EXPECT_TRUE(emulator->coil(400));
  auto release = gripper.command({ToolAction::Release}, {});
  ASSERT_TRUE(release) << release.error().describe();
  EXPECT_FALSE(release->state.holding);
  EXPECT_FALSE(emulator->coil(400));
}

TEST_F(ModbusGripperOnEmulator, AGripWithoutAPartFailsTheGripCheckAndSwitchesOff) {
  ASSERT_TRUE(emulator_->setRig(test_devices::kRigPartAtTool, 0));
  connectWith({{"grip_timeout", 0.3}});
  auto grip = gripper_->command({ToolAction::Grip}, {});
  ASSERT_FALSE(grip);
  EXPECT_EQ(grip.error().code, ErrorCode::LostPart) << grip.error().describe();
  EXPECT_NE(grip.error().message.find("vacuum did not build up within 0.30 s"), std::string::npos)
      << grip.error().message;
  EXPECT_FALSE(emulator_->coil(kOnCoil)) << "the vacuum is switched off after a failed grip";
}

TEST_F(ModbusGripperOnEmulator, ReleaseSwitchesOffAndPulsesTheBlowOff) {
  gripAPart();
  auto release = gripper_->command({ToolAction::Release}, {});
  ASSERT_TRUE(release) << release.error().describe();
  EXPECT_FALSE(release->state.holding);
  EXPECT_FALSE(emulator_->coil(kOnCoil));
  EXPECT_FALSE(emulator_->coil(kBlowOffCoil)) << "the blow-off pulse ended";
  EXPECT_GE(release->durationSeconds, 0.2) << "the pulse lasted blow_off_time";
}

TEST_F(ModbusGripperOnEmulator, APartLostWhileCarryingIsReportedAtOnce) {
  gripAPart();
  ASSERT_TRUE(emulator_->setRig(test_devices::kRigLosePart, 1));
  // Nobody polls state(): the gripper's own carry check reports the loss.
  EXPECT_TRUE(log_.waitFor("lost its part while carrying", std::chrono::seconds(5)));
  auto state = gripper_->state();
  ASSERT_TRUE(state) << state.error().describe();
  EXPECT_FALSE(state->holding);
}

TEST_F(ModbusGripperOnEmulator, ALostAirSupplyIsAHardwareFault) {
  ASSERT_TRUE(emulator_->setRig(test_devices::kRigSupplyFault, 1));
  ASSERT_TRUE(emulator_->setRig(test_devices::kRigPartAtTool, 1));
  auto grip = gripper_->command({ToolAction::Grip}, {});
  ASSERT_FALSE(grip);
  EXPECT_EQ(grip.error().code, ErrorCode::HardwareFault) << grip.error().describe();
  EXPECT_NE(grip.error().message.find("compressed-air supply is lost"), std::string::npos)
      << grip.error().message;
}

TEST_F(ModbusGripperOnEmulator, ALostLinkIsNotConnectedAndTheToolKeepsHolding) {
  gripAPart();
  ASSERT_TRUE(emulator_->setRig(test_devices::kRigCutLinkMs, 1500));
  Result<ToolState> state;
  for (int i = 0; i < 100; ++i) {
    state = gripper_->state();
    if (!state) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_FALSE(state) << "the cut link was not noticed";
  EXPECT_EQ(state.error().code, ErrorCode::NotConnected) << state.error().describe();
  EXPECT_NE(state.error().message.find("ModbusGripper at 127.0.0.1"), std::string::npos);
  EXPECT_NE(state.error().message.find("a held part stays held"), std::string::npos);
  // Once the link is back the vacuum is still on and the part still held.
  EXPECT_TRUE(emulator_->coil(kOnCoil));
  EXPECT_TRUE(emulator_->input(kPartPresent));
  state = gripper_->state();
  ASSERT_TRUE(state) << "the gripper reconnects: " << state.error().describe();
  EXPECT_TRUE(state->holding);
}

TEST_F(ModbusGripperOnEmulator, HaltKeepsAHeldPartHeld) {
  gripAPart();
  gripper_->halt();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_TRUE(emulator_->coil(kOnCoil));
  EXPECT_TRUE(emulator_->input(kPartPresent));
  auto state = gripper_->state();
  ASSERT_TRUE(state);
  EXPECT_TRUE(state->holding);
}

TEST_F(ModbusGripperOnEmulator, AReconnectWhileHoldingKnowsThePartIsHeld) {
  gripAPart();
  gripper_->disconnect();
  EXPECT_TRUE(emulator_->coil(kOnCoil)) << "disconnecting leaves the vacuum on";
  ASSERT_TRUE(gripper_->connect({}));
  auto state = gripper_->state();
  ASSERT_TRUE(state);
  EXPECT_TRUE(state->holding);
}

TEST_F(ModbusGripperOnEmulator, AMagnetGripsAndReportsNoVacuum) {
  connectWith({{"tool", "magnet"}});
  gripAPart();
  auto state = gripper_->state();
  ASSERT_TRUE(state);
  EXPECT_TRUE(state->holding);
  EXPECT_EQ(state->vacuumKpa, 0.0);
}

TEST_F(ModbusGripperOnEmulator, AnIoMapThatDoesNotFitTheCouplerIsRefusedAtConnect) {
  gripper_ = std::make_unique<plugins::ModbusGripper>();
  ASSERT_TRUE(gripper_->configure(
      params::withDefaults(plugins::ModbusGripper::schema(),
                           {{"port", emulator_->port()}, {"map", {{"part_present", 4000}}}}),
      context_));
  auto connected = gripper_->connect({});
  ASSERT_FALSE(connected);
  EXPECT_EQ(connected.error().code, ErrorCode::InvalidParameter) << connected.error().describe();
  EXPECT_NE(connected.error().message.find("map.part_present"), std::string::npos);
}

namespace {

std::unique_ptr<PlcEmulator>& suiteEmulator() {
  static std::unique_ptr<PlcEmulator> emulator;  // one per test process
  return emulator;
}

/// The conformance suite's test rig: the emulator's part-at-tool register.
test_suite::Subject gripperOnEmulatedCoupler() {
  test_suite::Subject s;
  s.label = "ModbusGripper";
  s.plugin = "ModbusGripper";
  s.cellDir = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";
  s.pluginDirs = {PDK_BUILD_PLUGIN_DIR};
  s.prepare = [](test_suite::Harness&, nlohmann::json& params) {
    if (!suiteEmulator()) {
      std::string problem;
      suiteEmulator() = PlcEmulator::start({}, problem);
      ASSERT_TRUE(suiteEmulator()) << problem;
    }
    params["port"] = suiteEmulator()->port();
  };
  s.stageGrip = [](test_suite::Harness&, bool partAtTool) {
    ASSERT_TRUE(suiteEmulator());
    ASSERT_TRUE(suiteEmulator()->setRig(test_devices::kRigPartAtTool, partAtTool ? 1 : 0));
  };
  return s;
}

}  // namespace

namespace pdk::test_suite {

INSTANTIATE_TEST_SUITE_P(Emulated, GripperControlConformance,
                         ::testing::Values(gripperOnEmulatedCoupler()), SubjectName{});

}  // namespace pdk::test_suite
