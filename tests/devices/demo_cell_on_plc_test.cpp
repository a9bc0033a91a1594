// The demo cell's pipeline with PlcRobotControl and ModbusGripper on the PLC emulator instead of
// the virtual robot and gripper: the runner captures the virtual pile, localizes, plans, moves
// the emulated axes through every step and grips and releases with the emulated vacuum.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/cell/cell_json.hpp"
#include "engine/pipeline/pipeline_spec.hpp"
#include "engine/pipeline/runner.hpp"
#include "engine/plugin/registry.hpp"
#include "plugins/modbus_common/fixed_point.hpp"
#include "tests/devices/plc_emulator_process.hpp"

using namespace pdk;
namespace fs = std::filesystem;

namespace {

constexpr int kOnCoil = 100, kBusy = 0, kActualJoints = 10;  // the emulator's default map

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(DemoCellOnPlc, ACyclePicksAPartWithThePlcRobotAndTheModbusGripper) {
  const fs::path cellDir = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";
  auto cell = cell::cellFromJson(readJson(cellDir / "cell.json"));
  ASSERT_TRUE(cell) << cell.error().describe();
  auto spec = pipeline::pipelineFromJson(readJson(cellDir / "pipeline.json"));
  ASSERT_TRUE(spec) << spec.error().describe();

  std::string problem;
  auto emulator = test_devices::PlcEmulator::start({cell->homeJoints, 10.0}, problem);
  ASSERT_TRUE(emulator) << problem;
  // The test rig: wherever the robot grips, a part lies under the cup.
  ASSERT_TRUE(emulator->setRig(test_devices::kRigPartAtTool, 1));
  spec->services[ServiceType::RobotControl] = {"PlcRobotControl", {{"port", emulator->port()}}};
  spec->services[ServiceType::GripperControl] = {"ModbusGripper", {{"port", emulator->port()}}};

  auto registry = std::make_shared<plugin::Registry>();
  for (const auto& error : registry->loadDirectory(PDK_BUILD_PLUGIN_DIR))
    ADD_FAILURE() << error.describe();
  pipeline::PipelineRunner runner(registry);
  auto loaded = runner.load(*cell, *spec, cellDir);
  ASSERT_TRUE(loaded) << loaded.error().describe();
  auto connected = runner.connect();
  ASSERT_TRUE(connected) << connected.error().describe();

  const auto report = runner.runCycle();
  EXPECT_EQ(report.outcome, pipeline::CycleOutcome::Picked)
      << toString(report.outcome) << ": " << report.message;
  EXPECT_GT(report.motionSeconds, 0);
  EXPECT_GT(report.toolSeconds, 0);
  runner.disconnect();

  // The cycle ends at home, the vacuum off and the part dropped.
  EXPECT_FALSE(emulator->input(kBusy));
  EXPECT_FALSE(emulator->coil(kOnCoil));
  auto partAtTool = emulator->bench().readHoldingRegisters(test_devices::kRigPartAtTool, 1, "bench");
  ASSERT_TRUE(partAtTool);
  EXPECT_EQ(partAtTool->front(), 0) << "the released part left the cup";
  auto words = emulator->bench().readInputRegisters(
      kActualJoints, 2 * static_cast<int>(cell->homeJoints.size()), "bench");
  ASSERT_TRUE(words);
  const auto q = plugins::modbus::decodeFixed(*words, 1e6, plugins::modbus::WordOrder::HighFirst);
  for (std::size_t i = 0; i < q.size(); ++i)
    EXPECT_NEAR(q[i], cell->homeJoints[i], 1e-3) << "joint " << i << " is back home";
}
