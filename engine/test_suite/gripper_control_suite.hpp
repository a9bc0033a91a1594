#pragma once
// Conformance of GripperControl implementations: connection, grip and release with and without a
// part at the tool, halt and stop. The subject's stageGrip hook puts the tool at a part or not.

#include "engine/services/gripper_control.hpp"
#include "engine/test_suite/harness.hpp"

namespace pdk::test_suite {

class GripperControlConformance : public ServiceSuite {
 protected:
  void SetUp() override {
    ServiceSuite::SetUp();
    if (HasFatalFailure()) return;
    ASSERT_TRUE(GetParam().stageGrip) << "the subject needs a stageGrip hook";
    auto service = harness().createSubject<GripperControl>();
    ASSERT_TRUE(service) << service.error().describe();
    gripper_ = *service;
  }
  void stage(bool partAtTool) { GetParam().stageGrip(harness(), partAtTool); }
  bool holding() {
    auto state = gripper_->state();
    EXPECT_TRUE(state) << state.error().describe();
    return state && state->holding;
  }

  std::shared_ptr<GripperControl> gripper_;
};

TEST_P(GripperControlConformance, SchemaDefaultsValidateAndUnknownKeysAreRefused) {
  expectSchemaIsSound<GripperControl>();
}

TEST_P(GripperControlConformance, CommandsBeforeConnectAreNotConnected) {
  auto state = gripper_->state();
  ASSERT_FALSE(state);
  EXPECT_EQ(state.error().code, ErrorCode::NotConnected) << state.error().describe();
  auto grip = gripper_->command({ToolAction::Grip}, {});
  ASSERT_FALSE(grip);
  EXPECT_EQ(grip.error().code, ErrorCode::NotConnected) << grip.error().describe();
}

TEST_P(GripperControlConformance, GripsAPartAtTheToolAndReleasesIt) {
  ASSERT_TRUE(gripper_->connect({}));
  EXPECT_FALSE(holding()) << "a freshly connected tool holds nothing";
  stage(true);
  auto grip = gripper_->command({ToolAction::Grip}, {});
  ASSERT_TRUE(grip) << grip.error().describe();
  EXPECT_TRUE(grip->state.holding);
  EXPECT_GE(grip->durationSeconds, 0.0);
  EXPECT_TRUE(holding());
  auto release = gripper_->command({ToolAction::Release}, {});
  ASSERT_TRUE(release) << release.error().describe();
  EXPECT_FALSE(release->state.holding);
  EXPECT_FALSE(holding());
}

TEST_P(GripperControlConformance, GripWithNoPartIsLostPart) {
  ASSERT_TRUE(gripper_->connect({}));
  stage(false);
  auto grip = gripper_->command({ToolAction::Grip}, {});
  ASSERT_FALSE(grip) << "a grip that ends without a part must fail";
  EXPECT_EQ(grip.error().code, ErrorCode::LostPart) << grip.error().describe();
  EXPECT_FALSE(grip.error().message.empty());
  EXPECT_FALSE(holding());
}

TEST_P(GripperControlConformance, ReleaseWithNothingHeldSucceeds) {
  ASSERT_TRUE(gripper_->connect({}));
  stage(false);
  auto release = gripper_->command({ToolAction::Release}, {});
  ASSERT_TRUE(release) << "releasing an empty tool is harmless: " << release.error().describe();
  EXPECT_FALSE(release->state.holding);
}

TEST_P(GripperControlConformance, HaltLeavesAUsableTool) {
  ASSERT_TRUE(gripper_->connect({}));
  stage(true);
  ASSERT_TRUE(gripper_->command({ToolAction::Grip}, {}));
  gripper_->halt();
  gripper_->halt();
  EXPECT_TRUE(gripper_->state()) << "state() answers after an emergency stop";
  auto release = gripper_->command({ToolAction::Release}, {});
  EXPECT_TRUE(release) << "the tool can be released after a halt: "
                       << (release ? "" : release.error().describe());
}

TEST_P(GripperControlConformance, StopRequestedIsAborted) {
  ASSERT_TRUE(gripper_->connect({}));
  stage(true);
  auto grip = gripper_->command({ToolAction::Grip}, Harness::stoppedToken());
  ASSERT_FALSE(grip);
  EXPECT_EQ(grip.error().code, ErrorCode::Aborted) << grip.error().describe();
  EXPECT_FALSE(holding());
}

TEST_P(GripperControlConformance, DisconnectIsIdempotent) {
  ASSERT_TRUE(gripper_->connect({}));
  gripper_->disconnect();
  gripper_->disconnect();
  auto state = gripper_->state();
  ASSERT_FALSE(state);
  EXPECT_EQ(state.error().code, ErrorCode::NotConnected);
}

}  // namespace pdk::test_suite
