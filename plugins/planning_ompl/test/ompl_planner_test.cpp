#include "plugins/planning_ompl/ompl_planner.hpp"

#include <filesystem>
#include <cstdio>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/cell/cell_json.hpp"
#include "engine/geometry/mesh_loader.hpp"
#include "engine/robot/urdf_loader.hpp"

namespace fs = std::filesystem;
using namespace pdk;

namespace {

constexpr double kPi = std::numbers::pi;
const fs::path kDemo = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";

/// An OMPLPlanner configured on the demo cell.
struct Fixture {
  cell::Cell cell;
  std::shared_ptr<const robot::RobotModel> model;
  plugins::OmplPlanner planner;

  explicit Fixture(nlohmann::json params = nlohmann::json::object()) {
    std::ifstream in(kDemo / "cell.json");
    cell = *cell::cellFromJson(nlohmann::json::parse(in));
    auto loaded = robot::loadRobotModel(cell, kDemo);
    EXPECT_TRUE(loaded) << loaded.error().describe();
    model = *loaded;
    ServiceContext context;
    context.cell = &cell;
    context.dataDir = kDemo;
    context.robot = model;
    const auto schema = plugins::OmplPlanner::schema();
    const auto issues = params::validate(schema, params);
    EXPECT_TRUE(issues.empty()) << params::describe(issues);
    auto ok = planner.configure(params::withDefaults(schema, params), context);
    EXPECT_TRUE(ok) << ok.error().describe();
  }
  static Pose down(const Eigen::Vector3d& position) {
    return poseFromXyzRpy(position, {kPi, 0, 0});
  }
  std::vector<double> ik(const Pose& pose) const {
    auto q = model->inverseKinematics(pose, cell.homeJoints);
    EXPECT_TRUE(q) << q.error().describe();
    return q ? *q : cell.homeJoints;
  }
  MotionRequest request(std::vector<double> start, std::variant<std::vector<double>, Pose> goal,
                        MotionType type = MotionType::Free) const {
    MotionRequest r;
    r.start = std::move(start);
    r.goal = std::move(goal);
    r.type = type;
    r.budget = std::chrono::milliseconds(5000);
    return r;
  }
  /// Inside the bin by the +y wall, and outside beyond the -y wall.
  MotionRequest detour() const {
    return request(ik(down({1.05, 0.10, 0.50})), ik(down({1.05, -0.45, 0.50})));
  }
};

/// Every state every 0.005 rad is free in the planner's own world.
void expectFree(const plugins::OmplPlanner& planner, const JointTrajectory& t) {
  const auto& world = *planner.world();
  for (std::size_t k = 1; k < t.points.size(); ++k) {
    const auto& a = t.points[k - 1].positions;
    const auto& b = t.points[k].positions;
    for (int j = 1; j <= 4; ++j) {
      std::vector<double> q(a.size());
      for (std::size_t i = 0; i < q.size(); ++i) q[i] = a[i] + (b[i] - a[i]) * j / 4;
      const auto hit = world.firstCollision(q, std::nullopt);
      ASSERT_FALSE(hit) << "point " << k << ": " << hit->describe();
    }
  }
}

PointCloud patch(const Eigen::Vector3d& centre, double half) {
  PointCloud cloud;
  for (double x = -half; x <= half; x += 0.002)
    for (double y = -half; y <= half; y += 0.002)
      cloud.points.emplace_back((centre + Eigen::Vector3d(x, y, 0)).cast<float>());
  cloud.width = cloud.points.size();
  cloud.height = 1;
  return cloud;
}

/// Points on the surface of `mesh` at `worldFromPart`, about `step` m apart along each triangle.
PointCloud surfacePoints(const geometry::TriangleSoup& mesh, const Pose& worldFromPart,
                         double step) {
  PointCloud cloud;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    const int n = std::max(1, static_cast<int>(std::ceil(std::max((b - a).norm(), (c - a).norm()) / step)));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Eigen::Vector3d p = a + (b - a) * i / n + (c - a) * j / n;
        cloud.points.emplace_back((worldFromPart * p).cast<float>());
      }
  }
  cloud.width = cloud.points.size();
  cloud.height = 1;
  return cloud;
}

}  // namespace

TEST(OmplPlanner, StraightLineFirstWhenItIsFree) {
  Fixture f;
  auto t = f.planner.plan(f.request(f.cell.homeJoints, f.cell.dropJoints), {});
  ASSERT_TRUE(t) << t.error().describe();
  EXPECT_TRUE(f.planner.lastStats().direct);
  EXPECT_EQ(f.planner.lastStats().waypoints, 2u);
  expectFree(f.planner, *t);
}

TEST(OmplPlanner, GoesAroundABinWallByLiftingOverIt) {
  Fixture f;
  const auto r = f.detour();
  auto t = f.planner.plan(r, {});
  ASSERT_TRUE(t) << t.error().describe();
  EXPECT_TRUE(f.planner.lastStats().direct);  // no search needed: up, across, down
  EXPECT_GE(f.planner.lastStats().waypoints, 3u);
  EXPECT_EQ(t->points.back().positions, std::get<std::vector<double>>(r.goal));
  expectFree(f.planner, *t);
}

TEST(OmplPlanner, GoesAroundABinWallBySearching) {
  Fixture f(nlohmann::json{{"via_lift", 0.0}});
  const auto r = f.detour();
  auto t = f.planner.plan(r, {});
  ASSERT_TRUE(t) << t.error().describe();
  EXPECT_FALSE(f.planner.lastStats().direct);
  EXPECT_GE(f.planner.lastStats().waypoints, 3u);
  EXPECT_EQ(t->points.back().positions, std::get<std::vector<double>>(r.goal));
  expectFree(f.planner, *t);
}

TEST(OmplPlanner, SameSeedSamePath) {
  const nlohmann::json search{{"via_lift", 0.0}};
  Fixture a(search), b(search);
  const auto r = a.detour();
  auto ta = a.planner.plan(r, {});
  auto tb = b.planner.plan(r, {});
  ASSERT_TRUE(ta && tb);
  ASSERT_EQ(ta->points.size(), tb->points.size());
  for (std::size_t k = 0; k < ta->points.size(); ++k)
    EXPECT_EQ(ta->points[k].positions, tb->points[k].positions);
}

TEST(OmplPlanner, EveryPlannerFindsTheDetour) {
  for (const auto& name : plugins::searchPlannerNames()) {
    Fixture f(nlohmann::json{{"planner", name}, {"via_lift", 0.0}});
    const auto began = std::chrono::steady_clock::now();
    auto t = f.planner.plan(f.detour(), {});
    std::printf("%s: %.0f ms\n", name.c_str(),
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began)
                    .count());
    ASSERT_TRUE(t) << name << ": " << t.error().describe();
    expectFree(f.planner, *t);
  }
}

TEST(OmplPlanner, TimeOutIsATypedError) {
  Fixture f(nlohmann::json{{"direct_first", false}});
  auto r = f.detour();
  r.budget = std::chrono::milliseconds(1);
  auto t = f.planner.plan(r, {});
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().code, ErrorCode::PlanningFailed);
  EXPECT_NE(t.error().message.find("planning time-out after 1 ms"), std::string::npos)
      << t.error().message;
}

TEST(OmplPlanner, StartAndGoalCollisionsNameThePair) {
  Fixture f;
  const auto buried = f.ik(Fixture::down({1.05, 0.0, 0.38}));
  auto from = f.planner.plan(f.request(buried, f.cell.homeJoints), {});
  ASSERT_FALSE(from);
  EXPECT_EQ(from.error().code, ErrorCode::Collision);
  EXPECT_NE(from.error().message.find("start state collides: tool with bin floor"),
            std::string::npos)
      << from.error().message;
  auto to = f.planner.plan(f.request(f.cell.homeJoints, buried), {});
  ASSERT_FALSE(to);
  EXPECT_EQ(to.error().code, ErrorCode::Collision);
}

TEST(OmplPlanner, SceneCloudBlocksAPlungeButNotThePick) {
  Fixture f;
  // A neighbour's top 10 cm above the bin floor under the tool.
  const PointCloud cloud = patch({1.05, 0.0, 0.50}, 0.03);
  const auto above = f.ik(Fixture::down({1.05, 0.0, 0.65}));
  auto r = f.request(above, Fixture::down({1.05, 0.0, 0.46}), MotionType::Linear);
  ASSERT_TRUE(f.planner.plan(r, {})) << "free without the cloud";
  r.sceneCloud = &cloud;
  auto plunge = f.planner.plan(r, {});
  ASSERT_FALSE(plunge);
  EXPECT_NE(plunge.error().message.find("scene cloud"), std::string::npos)
      << plunge.error().message;
  // Picking that part: its own points near the goal are not obstacles.
  r.goal = Fixture::down({1.05, 0.0, 0.50});
  r.targetObjectId = 3;
  auto pick = f.planner.plan(r, {});
  EXPECT_TRUE(pick) << pick.error().describe();
}

TEST(OmplPlanner, OnlyThePickedPartsOwnPointsAreLeftOutOfTheScene) {
  // The demo's hat part (144 mm across), tilted 20 deg, its whole surface in the scene cloud.
  Fixture f;
  const auto hat = geometry::loadTriangleMesh(kDemo / f.cell.part.mesh, f.cell.part.meshScale,
                                              "cell.part.mesh");
  ASSERT_TRUE(hat) << hat.error().describe();
  const Pose part = f.cell.bin.pose * poseFromXyzRpy({0, 0, 0.06}, {20 * kPi / 180, 0, 0.3});
  const PointCloud cloud = surfacePoints(*hat, part, 0.002);
  const Pose goal = part * f.cell.part.graspPoints[0].pose;
  // The approach starts 150 mm back, so that a neighbour can lie on the way in.
  const Eigen::Vector3d back = -goal.linear().col(2);
  Pose start = goal;
  start.translation() += back * 0.15;
  auto r = f.request(f.ik(start), goal, MotionType::Linear);
  r.sceneCloud = &cloud;
  auto unexcluded = f.planner.plan(r, {});
  ASSERT_FALSE(unexcluded) << "the cup lands on the part's own points";
  EXPECT_NE(unexcluded.error().message.find("scene cloud"), std::string::npos)
      << unexcluded.error().message;
  // Given the part's pose, the points in its box are its own.
  r.targetObjectId = 7;
  r.targetPartPose = part;
  auto pick = f.planner.plan(r, {});
  EXPECT_TRUE(pick) << pick.error().describe();
  // A neighbour lying across the way in, 40 mm before the goal: outside the part's box, an
  // obstacle (a distance around the goal TCP, target_clearance 60 mm, would leave it out).
  PointCloud withNeighbour = cloud;
  const PointCloud neighbour = patch(goal.translation() + back * 0.04, 0.03);
  withNeighbour.points.insert(withNeighbour.points.end(), neighbour.points.begin(),
                              neighbour.points.end());
  withNeighbour.width = withNeighbour.points.size();
  r.sceneCloud = &withNeighbour;
  auto blocked = f.planner.plan(r, {});
  ASSERT_FALSE(blocked);
  EXPECT_NE(blocked.error().message.find("scene cloud"), std::string::npos)
      << blocked.error().message;
}

TEST(OmplPlanner, UnknownPlannerIsRefused) {
  auto issues = params::validate(plugins::OmplPlanner::schema(), {{"planner", "dijkstra"}});
  EXPECT_FALSE(issues.empty());
}
