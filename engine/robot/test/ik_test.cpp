#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "engine/robot/robot_model.hpp"
#include "engine/robot/urdf_loader.hpp"

namespace fs = std::filesystem;
using namespace pdk;
using namespace pdk::robot;

namespace {

const fs::path kUrdfs = fs::path(PDK_SOURCE_DIR) / "engine/robot/test/data/test_robot/urdf";

std::shared_ptr<RobotModel> load(const std::string& file, const Pose& flangeFromTcp) {
  ModelOptions options;
  options.baseLink = "base_link";
  options.tipLink = "flange";
  options.worldFromBase = poseFromXyzRpy({0.3, -0.2, 0.1}, {0, 0, 0.4});
  options.flangeFromTcp = flangeFromTcp;
  auto model = loadUrdf(kUrdfs / file, options);
  EXPECT_TRUE(model) << model.error().describe();
  return model ? *model : nullptr;
}

/// A configuration well inside the limits (continuous joints within +-pi).
std::vector<double> randomConfiguration(const RobotModel& model, std::mt19937& rng) {
  std::vector<double> q;
  for (const auto& l : model.limits()) {
    const double lo = l.hasPositionLimits ? l.lower : -std::numbers::pi;
    const double hi = l.hasPositionLimits ? l.upper : std::numbers::pi;
    const double margin = 0.1 * (hi - lo);
    q.push_back(std::uniform_real_distribution<double>(lo + margin, hi - margin)(rng));
  }
  return q;
}

void expectRoundTrip(const RobotModel& model, int samples, double seedNoise) {
  std::mt19937 rng(42);
  std::normal_distribution<double> noise(0.0, seedNoise);
  int solved = 0;
  for (int i = 0; i < samples; ++i) {
    const auto q = randomConfiguration(model, rng);
    const Pose target = *model.tcpPose(q);
    std::vector<double> seed = q;
    for (auto& v : seed) v += noise(rng);
    auto solution = model.inverseKinematics(target, seed);
    ASSERT_TRUE(solution) << "sample " << i << ": " << solution.error().describe();
    EXPECT_TRUE(model.withinLimits(*solution)) << "sample " << i;
    const Pose reached = *model.tcpPose(*solution);
    EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-6) << "sample " << i;
    EXPECT_LT(rotationAngleBetween(reached, target), 1e-6) << "sample " << i;
    ++solved;
  }
  EXPECT_EQ(solved, samples);
}

}  // namespace

TEST(InverseKinematics, SixAxisRoundTripsFromANearbySeed) {
  auto model = load("six_axis.urdf", poseFromXyzRpy({0, 0, 0.15}, {0, 0, 0}));
  ASSERT_TRUE(model);
  expectRoundTrip(*model, 60, 0.2);
}

TEST(InverseKinematics, SixAxisRoundTripsFromAFarSeed) {
  auto model = load("six_axis.urdf", poseFromXyzRpy({0, 0, 0.15}, {0, 0, 0}));
  ASSERT_TRUE(model);
  expectRoundTrip(*model, 40, 1.5);
}

TEST(InverseKinematics, SevenAxisRoundTrips) {
  auto model = load("seven_axis.urdf", poseFromXyzRpy({0, 0, 0.1}, {0, 0, 0}));
  ASSERT_TRUE(model);
  EXPECT_EQ(model->dof(), 7u);
  expectRoundTrip(*model, 40, 0.3);
  expectRoundTrip(*model, 20, 1.5);
}

TEST(InverseKinematics, ReturnsTheSolutionOfTheSeedsBranch) {
  auto model = load("six_axis.urdf", Pose::Identity());
  ASSERT_TRUE(model);
  // Elbow up and elbow down reach the same flange pose; each seed keeps its own branch.
  const std::vector<double> a{0.3, 0.4, -0.9, 0.2, 0.7, 0.1};
  const Pose target = *model->tcpPose(a);
  auto fromA = model->inverseKinematics(target, a);
  ASSERT_TRUE(fromA);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR((*fromA)[i], a[i], 1e-6);

  IkOptions exhaustive;
  exhaustive.exhaustive = true;
  std::vector<double> nearA = a;
  nearA[2] += 0.05;
  auto closest = model->inverseKinematics(target, nearA, exhaustive);
  ASSERT_TRUE(closest);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR((*closest)[i], a[i], 1e-6);
}

TEST(InverseKinematics, ContinuousJointStaysNearTheSeed) {
  auto model = load("six_axis.urdf", Pose::Identity());
  ASSERT_TRUE(model);
  const std::vector<double> q{0.1, 0.3, -0.5, 0.4, 0.6, 0.2 + 4 * std::numbers::pi};
  const Pose target = *model->tcpPose(q);
  auto solution = model->inverseKinematics(target, q);
  ASSERT_TRUE(solution);
  EXPECT_NEAR((*solution)[5], q[5], 1e-6);  // not wrapped back to 0.2
}

TEST(InverseKinematics, UnreachablePoseIsTypedError) {
  auto model = load("six_axis.urdf", Pose::Identity());
  ASSERT_TRUE(model);
  // 5 m away from a robot of 1.5 m reach.
  const Pose far = poseFromXyzRpy({5, 0, 1}, {0, 0, 0});
  auto solution = model->inverseKinematics(far, std::vector<double>(6, 0.1));
  ASSERT_FALSE(solution);
  EXPECT_EQ(solution.error().code, ErrorCode::Unreachable);
  EXPECT_NE(solution.error().message.find("six_axis"), std::string::npos);
  auto wrongSeed = model->inverseKinematics(far, {0, 0});
  ASSERT_FALSE(wrongSeed);
  EXPECT_EQ(wrongSeed.error().code, ErrorCode::InvalidInput);
}

TEST(InverseKinematics, HonoursJointLimits) {
  // The same arm with joint_1 limited to [0, 0.5]: a pose that needs joint_1 = -1 has no solution
  // within the limits, although the unlimited arm reaches it.
  auto description = readUrdf(kUrdfs / "six_axis.urdf");
  ASSERT_TRUE(description) << description.error().describe();
  auto free =
      RobotModel::create(*description, {"base_link", "flange", Pose::Identity(), Pose::Identity()});
  ASSERT_TRUE(free);
  for (auto& j : description->joints)
    if (j.name == "joint_1") {
      j.limits.lower = 0.0;
      j.limits.upper = 0.5;
    }
  auto limited =
      RobotModel::create(*description, {"base_link", "flange", Pose::Identity(), Pose::Identity()});
  ASSERT_TRUE(limited);

  const std::vector<double> outside{-1.0, 0.4, -0.6, 0.3, 0.5, 0.2};
  const Pose target = *(*free)->tcpPose(outside);
  EXPECT_TRUE((*free)->inverseKinematics(target, std::vector<double>(6, 0.2)));
  auto none = (*limited)->inverseKinematics(target, std::vector<double>(6, 0.2));
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().code, ErrorCode::Unreachable);

  // Within the limits the limited arm finds solutions, and they respect the limits.
  std::mt19937 rng(7);
  for (int i = 0; i < 20; ++i) {
    auto q = randomConfiguration(**limited, rng);
    auto solution =
        (*limited)->inverseKinematics(*(*limited)->tcpPose(q), std::vector<double>(6, 0.25));
    ASSERT_TRUE(solution) << solution.error().describe();
    EXPECT_GE((*solution)[0], 0.0);
    EXPECT_LE((*solution)[0], 0.5);
    EXPECT_TRUE((*limited)->withinLimits(*solution));
  }
}
