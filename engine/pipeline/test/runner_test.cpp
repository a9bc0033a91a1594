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

TEST_F(RunnerTest, AnEmptyGraspAnswerNamesTheGraspSearchsReasonInTheOutcome) {
  TestWorld::get().reset(1);
  TestWorld::get().ungraspable = {0};
  PipelineRunner runner(registry);
  ASSERT_TRUE(runner.load(makeCell(), makeSpec(), "."));
  const auto report = runner.runCycle();
  EXPECT_EQ(report.outcome, CycleOutcome::NoGrasp);
  EXPECT_NE(report.message.find("cup not sealed"), std::string::npos) << report.message;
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

// --- Bin empty or parts not recognised: the floor check, not the localizer, decides. ---

TEST_F(RunnerTest, AnEmptyFrameWithAClearFloorEndsTheRunAsBinEmpty) {
  TestWorld::get().reset(0);
  PipelineRunner runner(registry);
  ASSERT_TRUE(runner.load(makeCell(), makeSpec(), "."));
  const auto report = runner.run(0);
  ASSERT_EQ(report.cycles.size(), 1u);
  EXPECT_EQ(report.cycles[0].outcome, CycleOutcome::BinEmpty);
  EXPECT_TRUE(report.binEmpty);
  EXPECT_NE(report.cycles[0].message.find("bin floor is clear"), std::string::npos)
      << report.cycles[0].message;
}

TEST_F(RunnerTest, PartsTheLocalizerMissesNeverEndTheRunAsBinEmpty) {
  TestWorld::get().reset(3);
  TestWorld::get().unrecognised = {2};  // parts 0 and 1 are found, part 2 never is
  PipelineRunner runner(registry);
  Recorder recorder;
  runner.addObserver(recorder.observer());
  auto spec = makeSpec();
  spec.unrecognised.action = UnrecognisedAction::CaptureAgain;
  spec.unrecognised.maxAttempts = 2;
  ASSERT_TRUE(runner.load(makeCell(), spec, "."));
  const auto report = runner.run(0);
  EXPECT_EQ(report.picks, 2);
  EXPECT_FALSE(report.binEmpty) << report.endReason;
  // Two captures again, then the third such cycle stops for the operator.
  EXPECT_EQ(report.unrecognisedCycles, 2);
  ASSERT_EQ(report.cycles.size(), 5u);
  EXPECT_EQ(report.cycles[2].outcome, CycleOutcome::PartsUnrecognised);
  EXPECT_NE(report.cycles[2].message.find("parts present but not recognised"), std::string::npos)
      << report.cycles[2].message;
  EXPECT_NE(report.cycles[2].message.find("capturing again (1 of 2)"), std::string::npos);
  EXPECT_EQ(report.cycles[4].outcome, CycleOutcome::Faulted);
  EXPECT_EQ(runner.state(), CycleState::Faulted);
  EXPECT_NE(report.endReason.find("3 cycles in a row saw parts that the localizer did not find"),
            std::string::npos)
      << report.endReason;
  EXPECT_EQ(report.endReason.find("bin is empty"), std::string::npos) << report.endReason;
  EXPECT_EQ(recorder.count(EventType::Fault), 1);
}

TEST_F(RunnerTest, UnrecognisedPartsShakeTheBinWhenTheCellHasAVibrator) {
  TestWorld::get().reset(2);
  TestWorld::get().unrecognised = {0, 1};
  TestWorld::get().shakeFrees = true;  // the shake turns the parts so the localizer finds them
  PipelineRunner runner(registry);
  auto spec = makeSpec();
  spec.agitation = BinAgitation{};
  spec.unrecognised.action = UnrecognisedAction::Shake;
  ASSERT_TRUE(runner.load(makeCell(), spec, "."));
  const auto report = runner.run(0);
  EXPECT_TRUE(report.binEmpty) << report.endReason;
  EXPECT_EQ(report.picks, 2);
  EXPECT_EQ(report.agitations, 1);
  EXPECT_EQ(report.cycles[0].outcome, CycleOutcome::PartsUnrecognised);
  EXPECT_TRUE(report.cycles[0].agitated);
}

TEST_F(RunnerTest, StopPolicyFaultsAtTheFirstUnrecognisedFrame) {
  TestWorld::get().reset(1);
  TestWorld::get().unrecognised = {0};
  PipelineRunner runner(registry);
  auto spec = makeSpec();
  spec.unrecognised.action = UnrecognisedAction::Stop;
  ASSERT_TRUE(runner.load(makeCell(), spec, "."));
  const auto report = runner.run(0);
  ASSERT_EQ(report.cycles.size(), 1u);
  EXPECT_EQ(report.cycles[0].outcome, CycleOutcome::Faulted);
  EXPECT_FALSE(report.binEmpty);
  EXPECT_NE(report.endReason.find("'stop'"), std::string::npos) << report.endReason;
  // After the operator's reset the cell may try again.
  ASSERT_TRUE(runner.reset());
  EXPECT_EQ(runner.runCycle().outcome, CycleOutcome::Faulted);
}

TEST_F(RunnerTest, AnUnrecognisedCycleNamesWhatTheLocalizerRejected) {
  TestWorld::get().reset(1);
  TestWorld::get().unrecognised = {0};
  PipelineRunner runner(registry);
  auto spec = makeSpec();
  spec.unrecognised.action = UnrecognisedAction::CaptureAgain;
  ASSERT_TRUE(runner.load(makeCell(), spec, "."));
  const auto cycle = runner.runCycle();
  EXPECT_EQ(cycle.outcome, CycleOutcome::PartsUnrecognised);
  EXPECT_NE(cycle.message.find("TestLocalization: 1 part(s) left out: support below min_support"),
            std::string::npos)
      << cycle.message;
}

TEST_F(RunnerTest, AFrameThatShowsNothingOfTheBinIsNotAnEmptyBin) {
  TestWorld::get().reset(0);
  TestWorld::get().cameraBlind = true;
  PipelineRunner runner(registry);
  ASSERT_TRUE(runner.load(makeCell(), makeSpec(), "."));
  const auto cycle = runner.runCycle();
  EXPECT_EQ(cycle.outcome, CycleOutcome::PartsUnrecognised);
  EXPECT_NE(cycle.message.find("no point inside the bin"), std::string::npos) << cycle.message;
}

TEST_F(RunnerTest, ShakePolicyWithoutAVibratorIsAValidationIssue) {
  auto spec = makeSpec();
  spec.unrecognised.action = UnrecognisedAction::Shake;
  spec.unrecognised.maxAttempts = 0;
  const auto issues = describeAll(validatePipeline(spec, *registry, makeCell()));
  EXPECT_THAT(issues, ::testing::Contains(::testing::HasSubstr(
                          "recovery.unrecognised_parts.action: is 'shake' but no bin vibrator")));
  EXPECT_THAT(issues, ::testing::Contains("recovery.unrecognised_parts.max_attempts: must be at least 1"));
}

TEST_F(RunnerTest, UnrecognisedPartsPolicyRoundTripsThroughJson) {
  auto json = toJson(makeSpec());
  json["recovery"] = {{"unrecognised_parts", {{"action", "stop"}, {"max_attempts", 5}}}};
  auto spec = pipelineFromJson(json);
  ASSERT_TRUE(spec) << spec.error().message;
  EXPECT_EQ(spec->unrecognised.action, UnrecognisedAction::Stop);
  EXPECT_EQ(spec->unrecognised.maxAttempts, 5);
  json["recovery"] = {{"agitate_bin", nlohmann::json::object()}};
  EXPECT_EQ(pipelineFromJson(json)->unrecognised.action, UnrecognisedAction::Shake);
  json["recovery"] = nlohmann::json::object();
  EXPECT_EQ(pipelineFromJson(json)->unrecognised.action, UnrecognisedAction::CaptureAgain);
  json["recovery"] = {{"unrecognised_parts", {{"action", "pray"}}}};
  const auto bad = pipelineFromJson(json);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("recovery.unrecognised_parts.action"), std::string::npos)
      << bad.error().message;
}

// --- Picks judged against the simulation's ground truth. ---

cell::Cell cellWithPartModel() {
  auto c = makeCell();
  c.part.mesh = PDK_SOURCE_DIR "/resources/cells/demo/models/part/hat_part.stl";
  return c;
}

TEST_F(RunnerTest, PicksOnTrueLocalizationsAreJudgedRight) {
  PipelineRunner runner(registry);
  ASSERT_TRUE(runner.load(cellWithPartModel(), makeSpec(), "."));
  const auto report = runner.run(0);
  EXPECT_EQ(report.picks, 3);
  EXPECT_EQ(report.wrongPicks, 0);
  ASSERT_TRUE(report.cycles[0].judged);
  EXPECT_NE(report.cycles[0].truth.find("gripped part 0, 0.0 mm"), std::string::npos)
      << report.cycles[0].truth;
}

TEST_F(RunnerTest, AGripOnAPartFarFromItsLocalizedPoseIsAWrongPick) {
  TestWorld::get().misplaced = {1};
  PipelineRunner runner(registry);
  ASSERT_TRUE(runner.load(cellWithPartModel(), makeSpec(), "."));
  const auto report = runner.run(0);
  EXPECT_EQ(report.picks, 3);
  EXPECT_EQ(report.wrongPicks, 1);
  const auto wrong = std::find_if(report.cycles.begin(), report.cycles.end(),
                                  [](const CycleReport& c) { return c.wrongPick; });
  ASSERT_NE(wrong, report.cycles.end());
  EXPECT_EQ(wrong->pickedObject, 1);
  EXPECT_NE(wrong->truth.find("100.0 mm (MSSD)"), std::string::npos) << wrong->truth;
  EXPECT_EQ(toJson(report)["wrong_picks"], 1);
}

// --- Capture ahead: the next frame is taken while the robot finishes out of view. ---

TEST_F(RunnerTest, CaptureAheadHidesPerceptionBehindTheDropAndHomeMotions) {
  PipelineRunner runner(registry);
  auto spec = makeSpec();  // the standard steps: the view is clear once over the drop
  spec.cycle.captureAhead = true;
  ASSERT_TRUE(runner.load(makeCell(), spec, "."));
  Recorder recorder;
  runner.addObserver(recorder.observer());
  const auto report = runner.run(0);
  EXPECT_EQ(report.picks, 3);
  EXPECT_TRUE(report.binEmpty) << report.endReason;
  ASSERT_EQ(report.cycles.size(), 4u);
  EXPECT_FALSE(report.cycles[0].capturedAhead);
  EXPECT_DOUBLE_EQ(report.cycles[0].hiddenPerceptionSeconds, 0.0);
  for (std::size_t i = 1; i < report.cycles.size(); ++i) {
    const auto& c = report.cycles[i];
    EXPECT_TRUE(c.capturedAhead) << "cycle " << c.cycle;
    // Exposure 0.5 s plus compute, all behind the release (0.25 s) and the home motion (1 s).
    EXPECT_NEAR(c.hiddenPerceptionSeconds, 0.5 + c.compute.capture + c.compute.localization, 1e-12);
    EXPECT_NEAR(c.cycleSeconds(), c.motionSeconds + c.toolSeconds + c.compute.grasping + c.compute.planning,
                1e-9);
  }
  // The frame of cycle 2 was taken after cycle 1's grip: part 0 is no longer in it.
  std::vector<std::size_t> partsPerFrame;
  for (const auto& e : recorder.events)
    if (e.type == EventType::FrameCaptured) partsPerFrame.push_back(e.frame->groundTruth->objects.size());
  EXPECT_EQ(partsPerFrame, (std::vector<std::size_t>{3, 2, 1, 0}));
  EXPECT_EQ(recorder.count(EventType::PosesFound), 4);
}

TEST_F(RunnerTest, OnlyAPickedCycleHandsOnACaptureAhead) {
  TestWorld::get().reset(2);
  TestWorld::get().ungrippable = {0};
  PipelineRunner runner(registry);
  auto spec = makeSpec();
  spec.cycle.captureAhead = true;
  ASSERT_TRUE(runner.load(makeCell(), spec, "."));
  const auto report = runner.run(0);
  EXPECT_EQ(report.picks, 1);
  ASSERT_GE(report.cycles.size(), 2u);
  EXPECT_EQ(report.cycles[0].outcome, CycleOutcome::PickFailed);
  EXPECT_FALSE(report.cycles[1].capturedAhead);  // nothing was picked, nothing captured ahead
}

TEST_F(RunnerTest, CaptureAheadNeedsAStepThatClearsTheView) {
  auto spec = makeSpec();
  spec.cycle.captureAhead = true;
  for (auto& step : spec.steps) step.viewClear = false;
  spec.steps[1].viewClear = true;  // above-pick: still over the bin
  const auto issues = describeAll(validatePipeline(spec, *registry, makeCell()));
  EXPECT_THAT(issues, ::testing::Contains(::testing::HasSubstr("steps[1].view_clear: is set on 'above-pick', before the grip")));
  spec.steps[1].viewClear = false;
  EXPECT_THAT(describeAll(validatePipeline(spec, *registry, makeCell())),
              ::testing::Contains(::testing::HasSubstr("cycle.capture_ahead: no step says when the camera's view is clear")));
  auto json = toJson(makeSpec());
  EXPECT_EQ(json["steps"][6]["view_clear"], true);
  json["cycle"]["capture_ahead"] = true;
  EXPECT_TRUE(pipelineFromJson(json)->cycle.captureAhead);
}

TEST_F(RunnerTest, AFailedPartIsAvoidedByWhereItLiesNotByItsId) {
  TestWorld::get().renumber = true;   // ids differ from frame to frame
  TestWorld::get().ungrippable = {0};
  PipelineRunner runner(registry);
  auto spec = makeSpec();
  spec.cycle.maxConsecutiveFailures = 3;
  ASSERT_TRUE(runner.load(makeCell(), spec, "."));
  const auto report = runner.run(0);
  // Part 0 fails once and is not tried again under its new ids; 1 and 2 are picked.
  EXPECT_EQ(report.picks, 2);
  EXPECT_EQ(report.failedCycles, 2);  // the failed grip, and the last cycle with only part 0 left
  EXPECT_EQ(report.cycles.size(), 4u);
  EXPECT_EQ(runner.state(), CycleState::Idle);
  EXPECT_EQ(report.endReason, "no pickable part left: 1 part(s) remain, all failed earlier in this run");
}
