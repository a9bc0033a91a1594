// The virtual services of the tree (and the real localizer and grasp planner that run in the
// demo cell) against their services' conformance suites, in the demo cell.

#include <unistd.h>

#include <filesystem>

#include "engine/io/frame_recorder.hpp"
#include "engine/test_suite/capture_suite.hpp"
#include "engine/test_suite/gripper_control_suite.hpp"
#include "engine/test_suite/grasping_suite.hpp"
#include "engine/test_suite/localization_suite.hpp"
#include "engine/test_suite/robot_control_suite.hpp"

namespace fs = std::filesystem;
using namespace pdk;
using pdk::test_suite::Harness;
using pdk::test_suite::Subject;
using pdk::test_suite::SubjectName;

namespace {

Subject inDemoCell(std::string plugin, nlohmann::json params = nlohmann::json::object()) {
  Subject s;
  s.label = plugin;
  s.plugin = std::move(plugin);
  s.params = std::move(params);
  s.cellDir = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";
  s.pluginDirs = {PDK_BUILD_PLUGIN_DIR};
  return s;
}

/// ReplayCapture plays three frames that VirtualCapture recorded into a fresh folder.
Subject replayOfRecordedFrames() {
  Subject s = inDemoCell("ReplayCapture");
  s.prepare = [](Harness& harness, nlohmann::json& params) {
    const fs::path folder = fs::temp_directory_path() /
                            ("pdk_conformance_replay_" + std::to_string(::getpid()));
    fs::remove_all(folder);
    auto recorder = io::FrameRecorder::open(folder);
    ASSERT_TRUE(recorder) << recorder.error().describe();
    for (int i = 0; i < 3; ++i) {
      auto frame = harness.virtualFrame({{"part_count", 5}, {"seed", i}});
      ASSERT_TRUE(frame) << frame.error().describe();
      ASSERT_TRUE(recorder->record(*frame));
    }
    params["folder"] = folder.string();
    params["loop"] = true;
  };
  return s;
}

/// VirtualGripper: one part on the bin floor with the TCP on its first grasp point, or an empty
/// bin with the TCP over its centre.
Subject gripperInSimulatedBin() {
  Subject s = inDemoCell("VirtualGripper");
  s.stageGrip = [](Harness& harness, bool partAtTool) {
    const auto& cell = harness.cell();
    const Pose partPose = cell.bin.pose;
    if (partAtTool) {
      ASSERT_FALSE(cell.part.graspPoints.empty());
      harness.simulation().setParts({{1, partPose, sim::PartState::InBin}});
      harness.simulation().setRobot({}, partPose * cell.part.graspPoints.front().pose);
    } else {
      harness.simulation().setParts({});
      Pose above = cell.bin.pose;
      above.translation().z() += 0.1;
      above.linear() = Eigen::AngleAxisd(EIGEN_PI, Eigen::Vector3d::UnitX()).toRotationMatrix() *
                       cell.bin.pose.linear();
      harness.simulation().setRobot({}, above);
    }
  };
  return s;
}

}  // namespace

namespace pdk::test_suite {

INSTANTIATE_TEST_SUITE_P(Virtual, Capture3DConformance,
                         ::testing::Values(inDemoCell("VirtualCapture"), replayOfRecordedFrames()),
                         SubjectName{});
INSTANTIATE_TEST_SUITE_P(Virtual, Capture2DConformance,
                         ::testing::Values(inDemoCell("VirtualCapture"), replayOfRecordedFrames()),
                         SubjectName{});
INSTANTIATE_TEST_SUITE_P(Virtual, LocalizationConformance,
                         ::testing::Values(inDemoCell("VirtualLocalization"),
                                           inDemoCell("PPFLocalization")),
                         SubjectName{});
INSTANTIATE_TEST_SUITE_P(Virtual, GraspingConformance,
                         ::testing::Values(inDemoCell("VirtualGrasping"),
                                           inDemoCell("PassiveGripperGrasping")),
                         SubjectName{});
INSTANTIATE_TEST_SUITE_P(Virtual, RobotControlConformance,
                         ::testing::Values(inDemoCell("VirtualRobotControl",
                                                      {{"real_time_factor", 1.0}})),
                         SubjectName{});
INSTANTIATE_TEST_SUITE_P(Virtual, GripperControlConformance,
                         ::testing::Values(gripperInSimulatedBin()), SubjectName{});

}  // namespace pdk::test_suite
