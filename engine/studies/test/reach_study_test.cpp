// The reachability study without plugins: sampling, variants, the run with a scripted planner,
// the table, the CSV and the box statistics.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <unistd.h>

#include <gtest/gtest.h>

#include "engine/studies/box_plot.hpp"
#include "engine/studies/reach_study.hpp"
#include "engine/cell/cell_json.hpp"
#include "engine/collision/collision_world.hpp"
#include "engine/robot/urdf_loader.hpp"

namespace fs = std::filesystem;
using namespace pdk;
using namespace pdk::studies::reach;

namespace {

constexpr double kPi = std::numbers::pi;
const fs::path kDemo = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";

cell::Cell demoCell() {
  std::ifstream in(kDemo / "cell.json");
  auto c = cell::cellFromJson(nlohmann::json::parse(in));
  EXPECT_TRUE(c) << c.error().message;
  return *c;
}

/// A planner with known answers: a linear motion to a pose with bin-frame x > 0 is unreachable,
/// one to y > 0.1 collides, every other motion succeeds with a two-point trajectory.
class ScriptedPlanner : public PathPlanning {
 public:
  explicit ScriptedPlanner(const cell::Cell& cell) : bin_(cell.bin) {}
  Status configure(const nlohmann::json&, const ServiceContext&) override { return {}; }
  Result<JointTrajectory> plan(const MotionRequest& request, std::stop_token) override {
    JointTrajectory t;
    if (const auto* pose = std::get_if<Pose>(&request.goal)) {
      const Eigen::Vector3d local = bin_.pose.inverse() * pose->translation();
      // Pre-pick poses lie above the rim and are always reached.
      if (request.type == MotionType::Linear && local.z() < bin_.innerSize.z()) {
        if (local.x() > 0) return fail(ErrorCode::Unreachable, "no IK");
        if (local.y() > 0.1) return fail(ErrorCode::Collision, "wall");
      }
      t.points.push_back({request.start, {}, 0});
      t.points.push_back({std::vector<double>(request.start.size(), 0.1), {}, 1});
    } else {
      t.points.push_back({request.start, {}, 0});
      t.points.push_back({std::get<std::vector<double>>(request.goal), {}, 1});
    }
    return t;
  }

 private:
  cell::Bin bin_;
};

}  // namespace

TEST(ReachSampling, PosesLieInTheBinWithinTheTiltAndRepeatBySeed) {
  const auto c = demoCell();
  StudyOptions o;
  o.samples = 2000;
  o.maxTilt = 0.5;
  o.fillHeight = 0.6;
  o.wallMargin = 0.03;
  const auto poses = sampleGraspPoses(c.bin, o);
  ASSERT_EQ(poses.size(), 2000u);
  const Pose binFromWorld = c.bin.pose.inverse();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double maxTilt = 0, meanCos = 0;
  for (const auto& [pose, tilt] : poses) {
    const Eigen::Vector3d p = binFromWorld * pose.translation();
    EXPECT_LE(std::abs(p.x()), c.bin.innerSize.x() / 2 - 0.03 + 1e-12);
    EXPECT_LE(std::abs(p.y()), c.bin.innerSize.y() / 2 - 0.03 + 1e-12);
    EXPECT_GE(p.z(), 0.03 - 1e-12);
    EXPECT_LE(p.z(), 0.6 * c.bin.innerSize.z() + 1e-12);
    const Eigen::Vector3d approach = binFromWorld.linear() * pose.linear().col(2);
    EXPECT_NEAR(std::acos(std::clamp(-approach.z(), -1.0, 1.0)), tilt, 1e-9);
    EXPECT_NEAR(pose.linear().determinant(), 1.0, 1e-9);
    maxTilt = std::max(maxTilt, tilt);
    meanCos += std::cos(tilt);
    mean += p;
  }
  mean /= 2000.0;
  meanCos /= 2000.0;
  EXPECT_LE(maxTilt, 0.5 + 1e-12);
  EXPECT_GT(maxTilt, 0.45);
  // Uniform: centred footprint, and cos(tilt) uniform on [cos 0.5, 1] has mean (1 + cos 0.5) / 2.
  EXPECT_NEAR(mean.x(), 0.0, 0.01);
  EXPECT_NEAR(mean.y(), 0.0, 0.01);
  EXPECT_NEAR(meanCos, (1 + std::cos(0.5)) / 2, 0.003);
  const auto again = sampleGraspPoses(c.bin, o);
  EXPECT_TRUE(again[1234].first.isApprox(poses[1234].first, 0));
  o.seed = 2;
  EXPECT_FALSE(sampleGraspPoses(c.bin, o)[0].first.isApprox(poses[0].first, 1e-6));
}

TEST(ReachScenarios, DefaultVariantsAndTheirCells) {
  const auto c = demoCell();
  const auto scenarios = defaultScenarios(c, 45 * kPi / 180);
  ASSERT_EQ(scenarios.size(), 4u);
  EXPECT_EQ(scenarios[0].name, "floor, straight tool");
  EXPECT_EQ(scenarios[3].name, "ceiling, tool angled 45 deg");
  EXPECT_EQ(*scenarios[0].homeJoints, c.homeJoints);
  EXPECT_FALSE(scenarios[1].homeJoints);  // found by IK for the other variants
  // The ceiling base hangs 1.2 m above the bin's rim, upside down.
  const double rim = c.bin.pose.translation().z() + c.bin.innerSize.z();
  EXPECT_NEAR(scenarios[2].basePose.translation().z(), rim + 1.2, 1e-12);
  EXPECT_NEAR(scenarios[2].basePose.linear().col(2).z(), -1.0, 1e-12);

  const auto angled = scenarioCell(c, scenarios[1]);
  const Eigen::Vector3d axis = angled.tool.flangeFromTcp.linear().col(2);
  EXPECT_NEAR(std::acos(axis.z()), 45 * kPi / 180, 1e-12);
  EXPECT_NEAR(angled.tool.flangeFromTcp.translation().norm(),
              c.tool.flangeFromTcp.translation().norm(), 1e-12);
  EXPECT_TRUE(angled.tool.mesh.empty());
  EXPECT_EQ(scenarioCell(c, scenarios[2]).robot.mounting, cell::Mounting::Ceiling);

  auto parsed = scenariosFromJson(nlohmann::json::parse(R"({"scenarios": [
      {"name": "wall", "mounting": "wall", "base_pose": {"position": [0, -1, 1]},
       "tool_angle_deg": 30, "home_joints": [0, 0, 0, 0, 1, 0]}]})"));
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ((*parsed)[0].mounting, cell::Mounting::Wall);
  EXPECT_NEAR((*parsed)[0].toolAngle, kPi / 6, 1e-12);
  EXPECT_EQ((*parsed)[0].homeJoints->size(), 6u);
  EXPECT_FALSE((*parsed)[0].dropJoints);
  auto bad = scenariosFromJson(nlohmann::json::parse(R"({"scenarios": [{"name": "x"}]})"));
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "scenarios[0].base_pose: is required but missing");
  EXPECT_FALSE(scenariosFromJson(nlohmann::json::parse(R"({"scenarios": []})")));
}

TEST(ReachStudy, OutcomesFollowThePlannerAndTheTableCountsThem) {
  const auto c = demoCell();
  StudyOptions o;
  o.samples = 200;
  o.threads = 3;
  std::vector<Scenario> scenarios = defaultScenarios(c, 0.5);
  scenarios.resize(2);
  std::size_t calls = 0, lastDone = 0;
  auto result = runStudy(
      c, kDemo, scenarios, o,
      [&](const ServiceContext& context) -> Result<std::shared_ptr<PathPlanning>> {
        EXPECT_TRUE(context.robot);
        ++calls;
        return std::make_shared<ScriptedPlanner>(*context.cell);
      },
      [&](std::size_t done, std::size_t total) {
        EXPECT_EQ(total, 400u);
        EXPECT_GE(done, lastDone);
        lastDone = done;
      });
  ASSERT_TRUE(result) << result.error().describe();
  EXPECT_EQ(calls, 6u);  // one planner per thread and scenario
  EXPECT_EQ(lastDone, 400u);
  ASSERT_EQ(result->scenarios.size(), 2u);
  for (const auto& s : result->scenarios) {
    ASSERT_FALSE(s.setupError) << s.setupError->message;
    ASSERT_EQ(s.samples.size(), 200u);
    std::size_t unreachable = 0, collision = 0;
    for (const auto& r : s.samples) {
      const Eigen::Vector3d local = c.bin.pose.inverse() * r.pick.translation();
      const Outcome expected = local.x() > 0     ? Outcome::Unreachable
                               : local.y() > 0.1 ? Outcome::Collision
                                                 : Outcome::Success;
      EXPECT_EQ(r.outcome, expected);
      unreachable += expected == Outcome::Unreachable;
      collision += expected == Outcome::Collision;
      if (r.outcome == Outcome::Unreachable) EXPECT_EQ(r.stage, "pre-pick->pick");
    }
    EXPECT_EQ(s.count(Outcome::Unreachable), unreachable);
    EXPECT_EQ(s.count(Outcome::Collision), collision);
    EXPECT_EQ(s.successTimes().size(), 200 - unreachable - collision);
  }
  const auto table = formatTable(*result);
  const auto& first = result->scenarios[0];
  char expected[32];
  std::snprintf(expected, sizeof expected, "%.1f %%",
                100.0 * static_cast<double>(first.count(Outcome::Success)) / 200.0);
  EXPECT_NE(table.find("floor, straight tool"), std::string::npos) << table;
  EXPECT_NE(table.find(expected), std::string::npos) << table;
  const auto csv = toCsv(*result);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 401);
  EXPECT_NE(csv.find("\"floor, straight tool\",0,"), std::string::npos);
}

TEST(ReachStudy, UnreachableHomeIsASetupErrorNotACrash) {
  auto c = demoCell();
  Scenario far;
  far.name = "far away";
  far.basePose = poseFromXyzRpy({6, 0, 0}, {0, 0, 0});
  StudyOptions o;
  o.samples = 5;
  auto result =
      runStudy(c, kDemo, {far}, o,
               [&](const ServiceContext& context) -> Result<std::shared_ptr<PathPlanning>> {
                 return std::make_shared<ScriptedPlanner>(*context.cell);
               });
  ASSERT_TRUE(result);
  ASSERT_TRUE(result->scenarios[0].setupError);
  EXPECT_EQ(result->scenarios[0].setupError->code, ErrorCode::Unreachable);
  EXPECT_NE(result->scenarios[0].setupError->message.find("home"), std::string::npos);
  EXPECT_EQ(result->scenarios[0].count(Outcome::Success), 0u);
  EXPECT_NE(formatTable(*result).find("not planned"), std::string::npos);
}

TEST(ReachStudy, ComputedHomeAndDropAreCollisionFree) {
  // The hanging robot's home and drop come from IK; a self-colliding wrist there would fail
  // every sample of the variant at its last motion.
  const auto c = demoCell();
  StudyOptions o;
  o.samples = 1;
  auto result =
      runStudy(c, kDemo, defaultScenarios(c, 0.785), o,
               [&](const ServiceContext& context) -> Result<std::shared_ptr<PathPlanning>> {
                 return std::make_shared<ScriptedPlanner>(*context.cell);
               });
  ASSERT_TRUE(result) << result.error().describe();
  ASSERT_EQ(result->scenarios.size(), 4u);
  for (const auto& s : result->scenarios) {
    ASSERT_FALSE(s.setupError) << s.scenario.name << ": " << s.setupError->message;
    const auto variant = scenarioCell(c, s.scenario);
    auto model = robot::loadRobotModel(variant, kDemo);
    ASSERT_TRUE(model) << model.error().message;
    collision::WorldOptions options;
    options.toolAsCylinder = true;
    auto world = collision::CollisionWorld::build(variant, kDemo, *model, options);
    ASSERT_TRUE(world) << world.error().message;
    for (const auto* q : {&*s.scenario.homeJoints, &*s.scenario.dropJoints}) {
      const auto validity = world->isStateValid(*q, std::nullopt);
      EXPECT_TRUE(validity) << s.scenario.name << ": "
                            << (validity.reason ? validity.reason->describe() : "limits");
    }
  }
}

TEST(BoxPlot, StatisticsAndPng) {
  const auto s = boxStats({1, 2, 3, 4, 5, 6, 7, 8, 9, 100});
  EXPECT_DOUBLE_EQ(s.median, 5.5);
  EXPECT_DOUBLE_EQ(s.q1, 3.25);
  EXPECT_DOUBLE_EQ(s.q3, 7.75);
  EXPECT_DOUBLE_EQ(s.low, 1);
  EXPECT_DOUBLE_EQ(s.high, 9);
  ASSERT_EQ(s.outliers.size(), 1u);
  EXPECT_DOUBLE_EQ(s.outliers[0], 100);
  const fs::path file =
      fs::temp_directory_path() / ("pdk_reach_plot_" + std::to_string(getpid()) + ".png");
  ASSERT_TRUE(writeBoxPlot(file, {{"floor, straight", {1, 2, 3, 4}}, {"ceiling, angled", {}}},
                           "title", "ms"));
  std::ifstream in(file, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  fs::remove(file);
  EXPECT_FALSE(writeBoxPlot(file, {}, "t", "y"));
}
