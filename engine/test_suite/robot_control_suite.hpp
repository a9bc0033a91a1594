#pragma once
// Conformance of RobotControl implementations on the cell's robot: connection, execution to the
// last waypoint, refusal of bad trajectories without moving, speed override, halt and stop.
// Implementations that pace motions in real time must run at real time here (halt is tested
// while a motion is under way).

#include <chrono>
#include <cmath>
#include <future>
#include <numbers>
#include <thread>

#include "engine/robot/robot_model.hpp"
#include "engine/services/robot_control.hpp"
#include "engine/test_suite/harness.hpp"

namespace pdk::test_suite {

/// A smooth rest-to-rest motion from q0 to q1 lasting `seconds` (cosine profile, 10 ms samples).
inline JointTrajectory smoothMotion(const std::vector<std::string>& names,
                                    const std::vector<double>& q0, const std::vector<double>& q1,
                                    double seconds) {
  JointTrajectory t;
  t.jointNames = names;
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

class RobotControlConformance : public ServiceSuite {
 protected:
  void SetUp() override {
    ServiceSuite::SetUp();
    if (HasFatalFailure()) return;
    ASSERT_NE(harness().context().robot, nullptr) << "the suite's cell must have a robot";
    auto service = harness().createSubject<RobotControl>();
    ASSERT_TRUE(service) << service.error().describe();
    robot_ = *service;
  }
  const robot::RobotModel& model() { return *harness().context().robot; }
  std::vector<double> current() {
    auto state = robot_->jointState();
    EXPECT_TRUE(state) << state.error().describe();
    return state ? state->positions : std::vector<double>{};
  }
  /// From where the robot is to there with the first joint turned by `delta`.
  JointTrajectory moveFirstJoint(double delta, double seconds) {
    const auto q0 = current();
    auto q1 = q0;
    q1[0] += delta;
    return smoothMotion(model().jointNames(), q0, q1, seconds);
  }
  static void expectNear(const std::vector<double>& a, const std::vector<double>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-6) << "joint " << i;
  }

  std::shared_ptr<RobotControl> robot_;
};

TEST_P(RobotControlConformance, SchemaDefaultsValidateAndUnknownKeysAreRefused) {
  expectSchemaIsSound<RobotControl>();
}

TEST_P(RobotControlConformance, JointStateBeforeConnectIsNotConnected) {
  auto state = robot_->jointState();
  ASSERT_FALSE(state);
  EXPECT_EQ(state.error().code, ErrorCode::NotConnected) << state.error().describe();
}

TEST_P(RobotControlConformance, ReportsEveryJointWithinLimits) {
  ASSERT_TRUE(robot_->connect({}));
  const auto q = current();
  ASSERT_EQ(q.size(), model().dof());
  EXPECT_TRUE(model().withinLimits(q, 1e-6));
}

TEST_P(RobotControlConformance, ExecutesToTheLastWaypoint) {
  ASSERT_TRUE(robot_->connect({}));
  const auto motion = moveFirstJoint(0.2, 0.5);
  auto result = robot_->execute(motion, {});
  ASSERT_TRUE(result) << result.error().describe();
  expectNear(result->finalState.positions, motion.points.back().positions);
  expectNear(current(), motion.points.back().positions);
  EXPECT_GE(result->durationSeconds, motion.duration() - 1e-6)
      << "at 100 % the motion cannot be faster than its time stamps";
}

TEST_P(RobotControlConformance, RefusesBadTrajectoriesWithoutMoving) {
  ASSERT_TRUE(robot_->connect({}));
  const auto before = current();
  auto refused = [&](const JointTrajectory& t, const char* what) {
    auto result = robot_->execute(t, {});
    ASSERT_FALSE(result) << what << " must be refused";
    EXPECT_EQ(result.error().code, ErrorCode::InvalidInput) << what << ": "
                                                            << result.error().describe();
    expectNear(current(), before);
  };
  refused(JointTrajectory{}, "an empty trajectory");
  auto far = before;
  far[0] += 0.3;
  refused(smoothMotion(model().jointNames(), far, before, 1.0), "a trajectory not starting here");
  auto beyond = before;
  beyond[0] = model().limits()[0].upper + 0.5;
  refused(smoothMotion(model().jointNames(), before, beyond, 20.0), "a motion past a joint limit");
  refused(moveFirstJoint(1.5, 0.05), "a motion far faster than the joint's velocity limit");
}

TEST_P(RobotControlConformance, SpeedOverrideScalesTheMotion) {
  ASSERT_TRUE(robot_->connect({}));
  EXPECT_FALSE(robot_->setSpeedOverride(0)) << "0 % is outside 1..100";
  EXPECT_FALSE(robot_->setSpeedOverride(101)) << "101 % is outside 1..100";
  EXPECT_FALSE(robot_->setSpeedOverride(std::nan(""))) << "NaN is not a speed";
  ASSERT_TRUE(robot_->setSpeedOverride(100));
  auto full = robot_->execute(moveFirstJoint(0.1, 0.3), {});
  ASSERT_TRUE(full) << full.error().describe();
  ASSERT_TRUE(robot_->setSpeedOverride(50));
  auto half = robot_->execute(moveFirstJoint(-0.1, 0.3), {});
  ASSERT_TRUE(half) << half.error().describe();
  EXPECT_GT(half->durationSeconds, 1.5 * full->durationSeconds)
      << "at 50 % the same motion takes about twice as long";
}

TEST_P(RobotControlConformance, HaltStopsAMotionUnderWay) {
  ASSERT_TRUE(robot_->connect({}));
  const auto motion = moveFirstJoint(0.4, 2.0);
  auto running = std::async(std::launch::async, [&] { return robot_->execute(motion, {}); });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  robot_->halt();
  ASSERT_EQ(running.wait_for(std::chrono::seconds(5)), std::future_status::ready)
      << "halt() must end execute()";
  auto result = running.get();
  ASSERT_FALSE(result) << "a halted motion does not report success";
  EXPECT_EQ(result.error().code, ErrorCode::Aborted) << result.error().describe();
  const auto after = current();
  EXPECT_GT(std::abs(motion.points.back().positions[0] - after[0]), 1e-3)
      << "the robot stopped short of the goal";
  // After a halt the controller accepts the next motion from where it stopped.
  auto resumed = robot_->execute(moveFirstJoint(-0.05, 0.3), {});
  EXPECT_TRUE(resumed) << resumed.error().describe();
}

TEST_P(RobotControlConformance, StopRequestedIsAborted) {
  ASSERT_TRUE(robot_->connect({}));
  auto result = robot_->execute(moveFirstJoint(0.2, 0.5), Harness::stoppedToken());
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::Aborted) << result.error().describe();
}

TEST_P(RobotControlConformance, DisconnectIsIdempotent) {
  ASSERT_TRUE(robot_->connect({}));
  robot_->disconnect();
  robot_->disconnect();
  auto state = robot_->jointState();
  ASSERT_FALSE(state);
  EXPECT_EQ(state.error().code, ErrorCode::NotConnected);
}

}  // namespace pdk::test_suite
