#include "engine/collision/collision_world.hpp"

#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include <unistd.h>

#include <gtest/gtest.h>

#include "engine/cell/cell_json.hpp"
#include "engine/robot/urdf_loader.hpp"

namespace fs = std::filesystem;
using namespace pdk;
using collision::CollisionWorld;
using collision::PairKind;

namespace {

constexpr double kPi = std::numbers::pi;
const fs::path kDemo = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";

/// The demo cell, its robot and a collision world built with `options`.
struct Demo {
  cell::Cell cell;
  std::shared_ptr<const robot::RobotModel> model;
  CollisionWorld world;

  explicit Demo(collision::WorldOptions options = {}) {
    std::ifstream in(kDemo / "cell.json");
    auto parsed = cell::cellFromJson(nlohmann::json::parse(in));
    EXPECT_TRUE(parsed) << parsed.error().describe();
    cell = *parsed;
    auto loaded = robot::loadRobotModel(cell, kDemo);
    EXPECT_TRUE(loaded) << loaded.error().describe();
    model = *loaded;
    auto built = CollisionWorld::build(cell, kDemo, model, options);
    EXPECT_TRUE(built) << built.error().describe();
    world = std::move(*built);
  }
  /// Joints that put the TCP straight down at `position`.
  std::vector<double> down(const Eigen::Vector3d& position) const {
    auto q = model->inverseKinematics(poseFromXyzRpy(position, {kPi, 0, 0}), cell.homeJoints);
    EXPECT_TRUE(q) << q.error().describe();
    return q ? *q : cell.homeJoints;
  }
};

/// A flat patch of points, `half` m either side of `centre` in x and y, 2 mm apart.
PointCloud patch(const Eigen::Vector3d& centre, double half) {
  PointCloud cloud;
  for (double x = -half; x <= half; x += 0.002)
    for (double y = -half; y <= half; y += 0.002)
      cloud.points.emplace_back((centre + Eigen::Vector3d(x, y, 0)).cast<float>());
  cloud.width = cloud.points.size();
  cloud.height = 1;
  return cloud;
}

}  // namespace

TEST(CollisionWorld, KnownFreeAndCollidingStates) {
  Demo demo;
  EXPECT_GT(demo.world.bodyCount(), 7u);  // base, six links, tool, part
  EXPECT_EQ(demo.world.obstacleCount(), 6u);
  const auto home = demo.world.isStateValid(demo.cell.homeJoints, std::nullopt);
  EXPECT_TRUE(home.valid) << (home.reason ? home.reason->describe() : "out of limits");
  EXPECT_TRUE(demo.world.isStateValid(demo.down({1.05, 0.0, 0.60}), std::nullopt));

  // The cup 2 cm into the bin floor.
  const auto buried = demo.world.isStateValid(demo.down({1.05, 0.0, 0.38}), std::nullopt);
  ASSERT_FALSE(buried.valid);
  ASSERT_TRUE(buried.reason);
  EXPECT_EQ(buried.reason->describe(), "tool with bin floor");
  EXPECT_EQ(buried.reason->kind, PairKind::Environment);

  // Out of the joint limits is invalid too.
  auto beyond = demo.cell.homeJoints;
  beyond[4] = 10.0;
  EXPECT_FALSE(demo.world.isStateValid(beyond, std::nullopt).valid);
}

TEST(CollisionWorld, ClearanceIsADistanceToTheObstacles) {
  Demo demo;
  const double high = demo.world.clearance(demo.down({1.05, 0.0, 0.60}), std::nullopt);
  const double low = demo.world.clearance(demo.down({1.05, 0.0, 0.45}), std::nullopt);
  EXPECT_GT(high, low);
  EXPECT_NEAR(low, 0.05, 0.01);  // the cup 5 cm above the bin floor
  EXPECT_EQ(demo.world.clearance(demo.down({1.05, 0.0, 0.38}), std::nullopt), 0.0);
}

TEST(CollisionWorld, PaddingGrowsTheObstacles) {
  collision::WorldOptions padded;
  padded.padding = 0.03;
  Demo plain, thick(padded);
  const auto q = plain.down({1.05, 0.0, 0.42});  // the cup 2 cm above the bin floor
  EXPECT_TRUE(plain.world.isStateValid(q, std::nullopt));
  const auto hit = thick.world.isStateValid(q, std::nullopt);
  ASSERT_FALSE(hit.valid);
  EXPECT_EQ(hit.reason->obstacle, "bin floor");
}

/// Writes an ASCII STL of an axis-aligned cube of edge `edge` m centred on the origin.
fs::path writeCube(const fs::path& file, double edge) {
  const double h = edge / 2;
  const Eigen::Vector3d c[8] = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h},
                                {-h, -h, h},  {h, -h, h},  {h, h, h},  {-h, h, h}};
  const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                            {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::ofstream out(file);
  out << "solid cube\n";
  for (const auto& f : faces) {
    const Eigen::Vector3d n = (c[f[1]] - c[f[0]]).cross(c[f[2]] - c[f[0]]).normalized();
    out << "facet normal " << n.x() << " " << n.y() << " " << n.z() << "\nouter loop\n";
    for (int v : f) out << "vertex " << c[v].x() << " " << c[v].y() << " " << c[v].z() << "\n";
    out << "endloop\nendfacet\n";
  }
  out << "endsolid cube\n";
  return file;
}

TEST(CollisionWorld, PaddingGrowsEnvironmentMeshes) {
  // A 10 cm block in the bin, its top at z = 0.55 m, the cup 2 cm above it: free unpadded,
  // within a 3 cm padding; the clearance shrinks by the padding.
  const fs::path dir = fs::temp_directory_path() / ("pdk_padding_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Demo plain;
  cell::MeshPlacement block;
  block.name = "test block";
  block.mesh = writeCube(dir / "block.stl", 0.10).string();
  block.pose = poseFromXyzRpy({1.05, 0.0, 0.50}, {0, 0, 0});
  plain.cell.environment.push_back(block);
  auto free = CollisionWorld::build(plain.cell, kDemo, plain.model);
  collision::WorldOptions padded;
  padded.padding = 0.03;
  auto thick = CollisionWorld::build(plain.cell, kDemo, plain.model, padded);
  fs::remove_all(dir);
  ASSERT_TRUE(free) << free.error().describe();
  ASSERT_TRUE(thick) << thick.error().describe();
  const auto q = plain.down({1.05, 0.0, 0.57});
  EXPECT_TRUE(free->isStateValid(q, std::nullopt));
  const auto hit = thick->isStateValid(q, std::nullopt);
  ASSERT_FALSE(hit.valid);
  ASSERT_TRUE(hit.reason);
  EXPECT_EQ(hit.reason->obstacle, "test block");
  EXPECT_NEAR(free->clearance(q, std::nullopt), 0.02, 0.005);
  EXPECT_EQ(thick->clearance(q, std::nullopt), 0.0);
  // Farther than the padding the padded world is free again.
  EXPECT_TRUE(thick->isStateValid(plain.down({1.05, 0.0, 0.60}), std::nullopt));
}

TEST(CollisionWorld, SelfCollisionMatrixAndASelfCollidingState) {
  Demo demo;
  // Links joined by a joint are never checked against each other.
  bool link2link3 = false;
  for (const auto& a : demo.world.allowedPairs())
    if (demo.world.bodyName(a.a) == "link_2" && demo.world.bodyName(a.b) == "link_3")
      link2link3 = a.reason == collision::AllowedReason::Adjacent;
  EXPECT_TRUE(link2link3);
  EXPECT_GT(demo.world.checkedSelfPairCount(), 0u);
  // A folded arm: the 350 mm tool swung back into the upper arm or the base.
  std::optional<collision::CollisionPair> self;
  std::mt19937 rng(7);
  for (int k = 0; k < 5000 && !self; ++k) {
    std::vector<double> q;
    for (const auto& l : demo.model->limits())
      q.push_back(std::uniform_real_distribution<double>(l.lower, l.upper)(rng));
    for (const auto& c : demo.world.allCollisions(q, std::nullopt))
      if (c.kind == PairKind::Self) self = c;
  }
  ASSERT_TRUE(self) << "no self-collision found in 5000 random states";
  for (const auto& a : demo.world.allowedPairs())
    EXPECT_FALSE(std::min(a.a, a.b) == std::min(self->bodyIndex, self->obstacleIndex) &&
                 std::max(a.a, a.b) == std::max(self->bodyIndex, self->obstacleIndex))
        << self->describe() << " is reported though allowed";
}

TEST(CollisionWorld, CarriedPartIsChecked) {
  Demo demo;
  // The cup 4 cm above the bin floor is free; a part (25 mm high) hanging 3 cm below the TCP
  // reaches through the floor.
  const auto q = demo.down({1.05, 0.0, 0.44});
  EXPECT_TRUE(demo.world.isStateValid(q, std::nullopt));
  Pose tcpFromPart = Pose::Identity();
  tcpFromPart.translation() = Eigen::Vector3d(0, 0, 0.03);  // TCP +Z points down, into the part
  const auto carried = demo.world.isStateValid(q, tcpFromPart);
  ASSERT_FALSE(carried.valid);
  EXPECT_EQ(carried.reason->body, "attached part");
  EXPECT_EQ(carried.reason->bodyIndex, demo.world.attachedPartBody());
  // Held right under the cup, high in the bin, the part is free.
  tcpFromPart.translation() = Eigen::Vector3d(0, 0, 0.01);
  EXPECT_TRUE(demo.world.isStateValid(demo.down({1.05, 0.0, 0.60}), tcpFromPart));
}

TEST(CollisionWorld, SceneOctreeBlocksAToolPlunge) {
  Demo demo;
  // A neighbouring part's top 10 cm above the bin floor, 6 cm wide.
  const PointCloud cloud = patch({1.05, 0.0, 0.50}, 0.03);
  const auto plunged = demo.down({1.05, 0.0, 0.47});
  const auto above = demo.down({1.05, 0.0, 0.56});
  EXPECT_TRUE(demo.world.isStateValid(plunged, std::nullopt));  // no cloud yet
  demo.world.setSceneCloud(&cloud);
  EXPECT_GT(demo.world.sceneVoxelCount(), 100u);
  const auto hit = demo.world.isStateValid(plunged, std::nullopt);
  ASSERT_FALSE(hit.valid);
  EXPECT_EQ(hit.reason->kind, PairKind::SceneCloud);
  EXPECT_EQ(hit.reason->describe(), "tool with scene cloud");
  EXPECT_TRUE(demo.world.isStateValid(above, std::nullopt));
  // The part being picked: its points are left out around the grasp.
  demo.world.setSceneCloud(&cloud, {1.05, 0.0, 0.50}, 0.06);
  EXPECT_EQ(demo.world.sceneVoxelCount(), 0u);
  EXPECT_TRUE(demo.world.isStateValid(plunged, std::nullopt));
  demo.world.setSceneCloud(&cloud, {1.30, 0.0, 0.50}, 0.06);  // a target elsewhere
  EXPECT_FALSE(demo.world.isStateValid(plunged, std::nullopt).valid);
  // Or left out inside a part's box, turned 45 deg: a box holding the whole patch leaves out
  // every voxel; one that holds half of it, about half.
  const Pose turned = poseFromXyzRpy({1.05, 0.0, 0.50}, {0, 0, std::numbers::pi / 4});
  demo.world.setSceneCloud(&cloud, turned, Eigen::Vector3d(0.09, 0.09, 0.01));
  EXPECT_EQ(demo.world.sceneVoxelCount(), 0u);
  demo.world.setSceneCloud(&cloud);
  const std::size_t all = demo.world.sceneVoxelCount();
  Pose half = Pose::Identity();
  half.translation() = Eigen::Vector3d(1.05 + 0.02, 0.0, 0.50);
  demo.world.setSceneCloud(&cloud, half, Eigen::Vector3d(0.04, 0.08, 0.01));
  EXPECT_NEAR(static_cast<double>(demo.world.sceneVoxelCount()), all / 2.0, all * 0.15);
  demo.world.setSceneCloud(nullptr);
  EXPECT_TRUE(demo.world.isStateValid(plunged, std::nullopt));
}

TEST(CollisionWorld, MissingRobotIsATypedError) {
  Demo demo;
  auto none = CollisionWorld::build(demo.cell, kDemo, nullptr);
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().code, ErrorCode::InvalidInput);
  auto cell = demo.cell;
  cell.tool.mesh = "models/tool/missing.stl";
  auto missing = CollisionWorld::build(cell, kDemo, demo.model);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
}
