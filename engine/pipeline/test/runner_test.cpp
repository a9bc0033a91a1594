#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <future>
#include <thread>

#include "engine/pipeline/runner.hpp"
#include "engine/pipeline/test/test_services.hpp"
#include "engine/pipeline/validation.hpp"

using namespace pdk;
using namespace pdk::pipeline;
using pdk::pipeline::test::TestWorld;

PDK_REGISTER_PLUGIN(pipeline_test_services, "1.0.0", r) {
  using namespace pdk::pipeline::test;
  r.add<Capture3D, TestCapture>("TestCapture");
  r.add<Localization, TestLocalization>("TestLocalization");
  r.add<Grasping, TestGrasping>("TestGrasping");
  r.add<PathPlanning, TestPlanner>("TestPlanner");
  r.add<RobotControl, TestRobot>("TestRobot");
  r.add<GripperControl, TestGripper>("TestGripper");
}

namespace {

std::shared_ptr<plugin::Registry> makeRegistry() {
  auto registry = std::make_shared<plugin::Registry>();
  EXPECT_TRUE(registry->addStatic(&pdk_plugin_entry_pipeline_test_services));
  return registry;
}

cell::Cell makeCell() {
  cell::Cell c;
  c.name = "test";
  c.camera.intrinsics = {640, 480, 500, 500, 320, 240};
  c.part.graspPoints.push_back({});
  c.homeJoints = {0, 0, 0};
  c.dropJoints = {1, 0, 0};
  return c;
}

PipelineSpec makeSpec() {
  PipelineSpec spec;
  spec.name = "test";
  spec.services[ServiceType::Capture3D] = {"TestCapture", {{"exposure", 0.5}}};
  spec.services[ServiceType::Localization] = {"TestLocalization", nlohmann::json::object()};
  spec.services[ServiceType::Grasping] = {"TestGrasping", nlohmann::json::object()};
  spec.services[ServiceType::PathPlanning] = {"TestPlanner", nlohmann::json::object()};
  spec.services[ServiceType::RobotControl] = {"TestRobot", nlohmann::json::object()};
  spec.services[ServiceType::GripperControl] = {"TestGripper", nlohmann::json::object()};
  spec.steps = standardSteps();
  return spec;
}

std::vector<std::string> describeAll(const std::vector<params::Issue>& issues) {
  std::vector<std::string> out;
  for (const auto& i : issues) out.push_back(i.describe());
  return out;
}

struct Recorder {
  std::vector<Event> events;
  EventObserver observer() {
    return [this](const Event& e) { events.push_back(e); };
  }
  int count(EventType type) const {
    int n = 0;
    for (const auto& e : events) n += e.type == type;
    return n;
  }
};

class RunnerTest : public ::testing::Test {
 protected:
  void SetUp() override { TestWorld::get().reset(3); }
  std::shared_ptr<plugin::Registry> registry = makeRegistry();
};

TEST_F(RunnerTest, ValidPipelineHasNoIssues) {
  EXPECT_TRUE(validatePipeline(makeSpec(), *registry, makeCell()).empty());
}

TEST_F(RunnerTest, MissingServiceIsNamed) {
  auto spec = makeSpec();
  spec.services.erase(ServiceType::Localization);
  EXPECT_EQ(describeAll(validatePipeline(spec, *registry, makeCell())),
            std::vector<std::string>{"services.localization: is required but no implementation is chosen"});
}

TEST_F(RunnerTest, UnknownPluginListsTheAlternatives) {
  auto spec = makeSpec();
  spec.services[ServiceType::Grasping].plugin = "Nope";
  EXPECT_EQ(describeAll(validatePipeline(spec, *registry, makeCell())),
            std::vector<std::string>{
                "services.grasping.plugin: 'Nope' is not a loaded implementation (available: TestGrasping)"});
}

TEST_F(RunnerTest, BadParameterHasItsDottedPath) {
  auto spec = makeSpec();
  spec.services[ServiceType::Capture3D].params = {{"exposure", 9.0}};
  EXPECT_EQ(describeAll(validatePipeline(spec, *registry, makeCell())),
            std::vector<std::string>{"services.capture3d.params.exposure: 9 is above the maximum 5 s"});
}

TEST_F(RunnerTest, InconsistentStepsAndCellAreReported) {
  auto spec = makeSpec();
  spec.steps.erase(spec.steps.begin() + 3);  // no pick step, so no grip
  auto cell = makeCell();
  cell.dropJoints.clear();
  cell.part.graspPoints.clear();
  const auto issues = describeAll(validatePipeline(spec, *registry, cell));
  EXPECT_THAT(issues, ::testing::Contains("steps: a cycle needs exactly one grip (on the pick step)"));
  EXPECT_THAT(issues, ::testing::Contains("cell.drop_joints: is empty but step 'drop' needs it"));
  EXPECT_THAT(issues, ::testing::Contains(
                          "cell.part.grasp_points: the part has no grasp points; add at least one"));
}

TEST_F(RunnerTest, BadBinShakeSettingsAreReported) {
  auto spec = makeSpec();
  spec.agitation = BinAgitation{"", 0.0, 0};
  const auto issues = describeAll(validatePipeline(spec, *registry, makeCell()));
  EXPECT_THAT(issues, ::testing::Contains(
                          "recovery.agitate_bin.output: names no robot controller output"));
  EXPECT_THAT(issues, ::testing::Contains(
                          "recovery.agitate_bin.pulse_seconds: must be above 0 and at most 60 s"));
  EXPECT_THAT(issues,
              ::testing::Contains("recovery.agitate_bin.max_attempts: must be at least 1"));
}

TEST_F(RunnerTest, LoadRefusesAnInvalidPipelineWithEveryIssue) {
  PipelineRunner runner(registry);
  auto spec = makeSpec();
  spec.services.erase(ServiceType::RobotControl);
  spec.services[ServiceType::Capture3D].params = {{"exposure", -1.0}};
  const auto status = runner.load(makeCell(), spec, ".");
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::InvalidParameter);
  EXPECT_NE(status.error().message.find("services.capture3d.params.exposure"), std::string::npos);
  EXPECT_NE(status.error().message.find("services.robot_control"), std::string::npos);
}

TEST_F(RunnerTest, RunEmptiesTheBinAndEmitsEveryStage) {
  PipelineRunner runner(registry);
  Recorder recorder;
  runner.addObserver(recorder.observer());
  ASSERT_TRUE(runner.load(makeCell(), makeSpec(), "."));
  const auto report = runner.run(0);
  EXPECT_EQ(report.picks, 3);
  EXPECT_TRUE(report.binEmpty);
  ASSERT_EQ(report.cycles.size(), 4u);
  EXPECT_EQ(report.cycles[0].pickedObject, 0);
  EXPECT_EQ(report.cycles[3].outcome, CycleOutcome::BinEmpty);
  // Each pick: 8 motions of 1 s, tools 2 x 0.25 s, exposure 0.5 s, plus compute.
  EXPECT_NEAR(report.cycles[0].motionSeconds, 8.0, 1e-9);
  EXPECT_NEAR(report.cycles[0].toolSeconds, 0.5, 1e-9);
  EXPECT_GE(report.cycles[0].cycleSeconds(), 9.0);
  EXPECT_EQ(recorder.count(EventType::CycleStarted), 4);
  EXPECT_EQ(recorder.count(EventType::FrameCaptured), 4);
  EXPECT_EQ(recorder.count(EventType::PosesFound), 4);
  EXPECT_EQ(recorder.count(EventType::GraspChosen), 3);
  EXPECT_EQ(recorder.count(EventType::TrajectoryPlanned), 24);
  EXPECT_EQ(recorder.count(EventType::StepExecuted), 24);
  EXPECT_EQ(recorder.count(EventType::CycleFinished), 4);
  EXPECT_EQ(recorder.count(EventType::Fault), 0);
  EXPECT_EQ(runner.state(), CycleState::Idle);
}

TEST_F(RunnerTest, SpeedOverrideStretchesMotion) {
  PipelineRunner runner(registry);
  auto spec = makeSpec();
  spec.cycle.speedOverride = 50;
  ASSERT_TRUE(runner.load(makeCell(), spec, "."));
  const auto report = runner.runCycle();
  EXPECT_NEAR(report.motionSeconds, 16.0, 1e-9);
}

TEST_F(RunnerTest, UnplannableGraspFallsBackToTheNextOne) {
  TestWorld::get().unplannable = {0};
  PipelineRunner runner(registry);
  ASSERT_TRUE(runner.load(makeCell(), makeSpec(), "."));
  const auto report = runner.runCycle();
  EXPECT_EQ(report.outcome, CycleOutcome::Picked);
  EXPECT_EQ(report.pickedObject, 1);
  EXPECT_EQ(report.graspsConsidered, 2);
}

TEST_F(RunnerTest, NoPlannableGraspEndsTheCycleAndAvoidsThePart) {
  TestWorld::get().reset(1);
  TestWorld::get().unplannable = {0};
  PipelineRunner runner(registry);
  ASSERT_TRUE(runner.load(makeCell(), makeSpec(), "."));
  auto report = runner.runCycle();
  EXPECT_EQ(report.outcome, CycleOutcome::NoGrasp);
  EXPECT_NE(report.message.find("unreachable"), std::string::npos) << report.message;
  report = runner.runCycle();  // the part is on the avoid list now: nothing left to try
  EXPECT_EQ(report.outcome, CycleOutcome::NoGrasp);
  EXPECT_EQ(report.graspsConsidered, 0);
}

TEST_F(RunnerTest, FailedGripSkipsThePartAndGoesOn) {
  TestWorld::get().ungrippable = {0};
  PipelineRunner runner(registry);
  Recorder recorder;
  runner.addObserver(recorder.observer());
  ASSERT_TRUE(runner.load(makeCell(), makeSpec(), "."));
  const auto report = runner.run(0);
  ASSERT_GE(report.cycles.size(), 1u);
  EXPECT_EQ(report.cycles[0].outcome, CycleOutcome::PickFailed);
  EXPECT_EQ(report.picks, 2);
  EXPECT_EQ(recorder.count(EventType::Fault), 1);
  // Part 0 stays in the bin and on the avoid list, so the run ends at once without a grasp.
  ASSERT_EQ(report.cycles.size(), 4u);
  EXPECT_EQ(report.failedCycles, 2);
  EXPECT_EQ(report.cycles.back().outcome, CycleOutcome::NoGrasp);
  EXPECT_EQ(report.endReason, "no pickable part left: 1 part(s) remain, all failed earlier in this run");
  EXPECT_EQ(runner.state(), CycleState::Idle);
}

TEST_F(RunnerTest, NoGraspLeftShakesTheBinAndTheRunGoesOn) {
  TestWorld::get().reset(2);
  TestWorld::get().unplannable = {0};
  TestWorld::get().shakeFrees = true;
  PipelineRunner runner(registry);
  auto spec = makeSpec();
  spec.agitation = BinAgitation{};
  ASSERT_TRUE(runner.load(makeCell(), spec, "."));
  const auto report = runner.run(0);
  EXPECT_TRUE(report.binEmpty) << report.endReason;
  EXPECT_EQ(report.picks, 2);
  EXPECT_EQ(report.agitations, 1);
  const std::vector<std::pair<std::string, bool>> pulse{{"bin_vibrator", true},
                                                        {"bin_vibrator", false}};
  EXPECT_EQ(TestWorld::get().outputs, pulse);
  const auto shaken = std::find_if(report.cycles.begin(), report.cycles.end(),
                                   [](const CycleReport& c) { return c.agitated; });
  ASSERT_NE(shaken, report.cycles.end());
  EXPECT_EQ(shaken->outcome, CycleOutcome::NoGrasp);
  EXPECT_DOUBLE_EQ(shaken->agitationSeconds, 1.5);
  EXPECT_NE(shaken->message.find("shook the bin (1 of 3)"), std::string::npos) << shaken->message;
}

TEST_F(RunnerTest, BinShakesStopAtTheirLimitAndTheRunEnds) {
  TestWorld::get().reset(1);
  TestWorld::get().unplannable = {0};  // shaking does not help
  PipelineRunner runner(registry);
  auto spec = makeSpec();
  spec.agitation = BinAgitation{};
  spec.agitation->maxAttempts = 2;
  ASSERT_TRUE(runner.load(makeCell(), spec, "."));
  const auto report = runner.run(0);
  EXPECT_FALSE(report.binEmpty);
  EXPECT_EQ(report.agitations, 2);
  EXPECT_EQ(TestWorld::get().outputs.size(), 4u);
  EXPECT_EQ(runner.state(), CycleState::Idle);  // shakes are no failures: no fault
  EXPECT_EQ(report.endReason,
            "no pickable part left: 1 part(s) remain, all failed earlier in this run");
  EXPECT_NE(report.cycles.back().message.find("shaken 2 times without a pick"), std::string::npos)
      << report.cycles.back().message;
}

TEST_F(RunnerTest, AMissingVibratorOutputIsAWarningNotAShake) {
  TestWorld::get().reset(1);
  TestWorld::get().unplannable = {0};
  PipelineRunner runner(registry);
  Recorder recorder;
  runner.addObserver(recorder.observer());
  auto spec = makeSpec();
  spec.agitation = BinAgitation{};
  spec.agitation->output = "no_such_output";
  ASSERT_TRUE(runner.load(makeCell(), spec, "."));
  const auto report = runner.run(0);
  EXPECT_EQ(report.agitations, 0);
  EXPECT_TRUE(TestWorld::get().outputs.empty());
  const bool warned = std::any_of(recorder.events.begin(), recorder.events.end(), [](const Event& e) {
    return e.message.find("cannot shake the bin") != std::string::npos &&
           e.message.find("no_such_output") != std::string::npos;
  });
  EXPECT_TRUE(warned);
}

TEST_F(RunnerTest, ConsecutiveFailuresFaultTheRun) {
  TestWorld::get().ungrippable = {0, 1, 2};
  PipelineRunner runner(registry);
  auto spec = makeSpec();
  spec.cycle.maxConsecutiveFailures = 2;
  ASSERT_TRUE(runner.load(makeCell(), spec, "."));
  const auto report = runner.run(0);
  EXPECT_EQ(report.cycles.size(), 2u);
  EXPECT_EQ(runner.state(), CycleState::Faulted);
  EXPECT_NE(report.endReason.find("2 cycles in a row failed"), std::string::npos) << report.endReason;
}

TEST_F(RunnerTest, RobotFaultFaultsTheCellUntilReset) {
  TestWorld::get().robotFault = true;
  PipelineRunner runner(registry);
  Recorder recorder;
  runner.addObserver(recorder.observer());
  ASSERT_TRUE(runner.load(makeCell(), makeSpec(), "."));
  const auto report = runner.run(0);
  ASSERT_EQ(report.cycles.size(), 1u);
  EXPECT_EQ(report.cycles[0].outcome, CycleOutcome::Faulted);
  EXPECT_EQ(runner.state(), CycleState::Faulted);
  ASSERT_EQ(recorder.count(EventType::Fault), 1);
  EXPECT_EQ(runner.runCycle().message, "the cell is faulted; reset it first");
  EXPECT_TRUE(runner.reset());
  EXPECT_EQ(runner.state(), CycleState::Idle);
}

TEST_F(RunnerTest, EmergencyStopHaltsAMotionInProgress) {
  TestWorld::get().motionWallTime = std::chrono::milliseconds(5000);
  PipelineRunner runner(registry);
  ASSERT_TRUE(runner.load(makeCell(), makeSpec(), "."));
  auto running = std::async(std::launch::async, [&] { return runner.run(0); });
  while (TestWorld::get().executions == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  runner.emergencyStop();
  const auto report = running.get();
  EXPECT_EQ(report.cycles.back().outcome, CycleOutcome::Aborted);
  EXPECT_EQ(runner.state(), CycleState::Faulted);
  EXPECT_TRUE(runner.reset());
  TestWorld::get().motionWallTime = std::chrono::milliseconds(0);
  EXPECT_EQ(runner.runCycle().outcome, CycleOutcome::Picked);
}

TEST_F(RunnerTest, ResetAfterAnEmergencyStopWhileCarryingReleasesThePart) {
  TestWorld::get().carryWallTime = std::chrono::milliseconds(5000);
  PipelineRunner runner(registry);
  Recorder recorder;
  runner.addObserver(recorder.observer());
  ASSERT_TRUE(runner.load(makeCell(), makeSpec(), "."));
  auto running = std::async(std::launch::async, [&] { return runner.runCycle(); });
  while (TestWorld::get().carryMotions == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  runner.emergencyStop();
  EXPECT_EQ(running.get().outcome, CycleOutcome::Aborted);
  ASSERT_TRUE(TestWorld::get().held.has_value());  // halt keeps the part on the tool

  ASSERT_TRUE(runner.reset());
  EXPECT_EQ(runner.state(), CycleState::Idle);
  EXPECT_FALSE(TestWorld::get().held.has_value());
  const auto told = std::find_if(recorder.events.begin(), recorder.events.end(), [](const Event& e) {
    return e.type == EventType::Log && e.message.find("held part 0") != std::string::npos;
  });
  EXPECT_NE(told, recorder.events.end()) << "the operator is not told about the held part";

  TestWorld::get().carryWallTime = std::chrono::milliseconds(0);
  const auto next = runner.runCycle();
  EXPECT_EQ(next.outcome, CycleOutcome::Picked) << next.message;
}

TEST_F(RunnerTest, PauseHoldsAtTheNextStepAndResumeGoesOn) {
  TestWorld::get().motionWallTime = std::chrono::milliseconds(20);
  PipelineRunner runner(registry);
  ASSERT_TRUE(runner.load(makeCell(), makeSpec(), "."));
  auto running = std::async(std::launch::async, [&] { return runner.runCycle(); });
  while (TestWorld::get().executions == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  runner.pause();
  EXPECT_EQ(runner.state(), CycleState::Paused);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const int heldAt = TestWorld::get().executions;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(TestWorld::get().executions, heldAt);  // nothing moves while paused
  EXPECT_LE(heldAt, 2);
  runner.resume();
  EXPECT_EQ(running.get().outcome, CycleOutcome::Picked);
  EXPECT_EQ(TestWorld::get().executions, 8);
}

TEST_F(RunnerTest, CycleStopEndsTheRunAfterTheCurrentCycle) {
  TestWorld::get().motionWallTime = std::chrono::milliseconds(5);
  PipelineRunner runner(registry);
  ASSERT_TRUE(runner.load(makeCell(), makeSpec(), "."));
  auto running = std::async(std::launch::async, [&] { return runner.run(0); });
  while (TestWorld::get().executions == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  runner.requestStop();
  const auto report = running.get();
  EXPECT_EQ(report.cycles.size(), 1u);
  EXPECT_EQ(report.cycles[0].outcome, CycleOutcome::Picked);
  EXPECT_EQ(report.endReason, "stopped by the operator");
  EXPECT_EQ(runner.state(), CycleState::Idle);
}

}  // namespace
