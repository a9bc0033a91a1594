#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <assimp/Importer.hpp>

#include "engine/cell/cell.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/robot/urdf_loader.hpp"

namespace fs = std::filesystem;
using namespace pdk;
using namespace pdk::robot;

namespace {

const fs::path kData = fs::path(PDK_SOURCE_DIR) / "engine/robot/test/data";
const fs::path kSixAxis = kData / "test_robot/urdf/six_axis.urdf";
constexpr double kPi = std::numbers::pi;

ModelOptions flangeChain() {
  ModelOptions o;
  o.baseLink = "base_link";
  o.tipLink = "flange";
  return o;
}

std::shared_ptr<RobotModel> sixAxis(const ModelOptions& options = flangeChain()) {
  auto model = loadUrdf(kSixAxis, options);
  EXPECT_TRUE(model) << model.error().describe();
  return model ? *model : nullptr;
}

const Link& linkNamed(const RobotModel& model, const std::string& name) {
  return model.links().at(static_cast<std::size_t>(model.linkIndex(name)));
}

std::size_t assimpTriangles(const fs::path& file) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_Triangulate);
  if (!scene) return 0;
  std::size_t faces = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) faces += scene->mMeshes[i]->mNumFaces;
  return faces;
}

}  // namespace

TEST(UrdfLoader, LoadsTreeJointsAndLimits) {
  auto model = sixAxis();
  ASSERT_TRUE(model);
  EXPECT_EQ(model->name(), "six_axis");
  EXPECT_EQ(model->links().size(), 9u);
  EXPECT_EQ(model->dof(), 6u);
  EXPECT_EQ(model->jointNames(), (std::vector<std::string>{"joint_1", "joint_2", "joint_3",
                                                           "joint_4", "joint_5", "joint_6"}));
  const auto& l = model->limits();
  EXPECT_DOUBLE_EQ(l[0].lower, -2.967);
  EXPECT_DOUBLE_EQ(l[2].upper, 1.4);
  EXPECT_DOUBLE_EQ(l[3].velocity, 4.0);
  EXPECT_DOUBLE_EQ(l[0].effort, 500);
  EXPECT_DOUBLE_EQ(l[0].acceleration, 2.0 * 2.0);  // default: 2 x velocity
  EXPECT_FALSE(l[5].hasPositionLimits);            // continuous
  EXPECT_TRUE(l[4].hasPositionLimits);
  const auto& j2 = model->joints().at(static_cast<std::size_t>(model->jointIndex("joint_2")));
  EXPECT_EQ(j2.type, JointType::Revolute);
  EXPECT_EQ(j2.parent, "link_1");
  EXPECT_TRUE(j2.axis.isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_FALSE(model->linkMoves(model->linkIndex("base_link")));
  EXPECT_TRUE(model->linkMoves(model->linkIndex("link_1")));
  EXPECT_TRUE(model->linkMoves(model->linkIndex("tool0")));
}

TEST(UrdfLoader, AccelerationLimitsFromOptions) {
  UrdfOptions options;
  options.accelerationLimits["joint_2"] = 7.5;
  options.defaultAccelerationFactor = 3.0;
  auto model = loadUrdf(kSixAxis, flangeChain(), options);
  ASSERT_TRUE(model) << model.error().describe();
  EXPECT_DOUBLE_EQ((*model)->limits()[1].acceleration, 7.5);
  EXPECT_DOUBLE_EQ((*model)->limits()[3].acceleration, 12.0);
}

TEST(UrdfLoader, ResolvesPackageRelativeAndColladaMeshes) {
  auto model = sixAxis();
  ASSERT_TRUE(model);
  const auto& base = linkNamed(*model, "base_link");
  ASSERT_EQ(base.visuals.size(), 1u);
  ASSERT_TRUE(base.visuals[0].rgba);
  EXPECT_NEAR((*base.visuals[0].rgba)[2], 0.8, 1e-6);  // urdfdom keeps colours as float
  EXPECT_EQ(base.collisions[0].type, GeometryType::Mesh);
  EXPECT_EQ(base.collisions[0].meshUri, "package://test_robot/meshes/base.stl");
  EXPECT_TRUE(fs::equivalent(base.collisions[0].meshFile, kData / "test_robot/meshes/base.stl"));

  const auto& link2 = linkNamed(*model, "link_2");
  ASSERT_EQ(link2.visuals.size(), 1u);
  EXPECT_EQ(link2.visuals[0].meshFile.extension(), ".dae");
  EXPECT_TRUE(fs::equivalent(link2.collisions[0].meshFile, kData / "test_robot/meshes/link_2.stl"));

  const auto& link3 = linkNamed(*model, "link_3");
  EXPECT_TRUE(link3.collisions[0].scale.isApprox(Eigen::Vector3d(1, 2, 2)));
  const auto& link1 = linkNamed(*model, "link_1");
  EXPECT_NEAR(link1.collisions[0].origin.translation().z(), 0.01, 1e-12);

  // Every mesh the model refers to is a valid file that assimp reads: 12 triangles per box.
  for (const auto& link : model->links())
    for (const auto* list : {&link.visuals, &link.collisions})
      for (const auto& g : *list)
        if (g.type == GeometryType::Mesh) EXPECT_EQ(assimpTriangles(g.meshFile), 12u) << g.meshFile;
}

TEST(UrdfLoader, ReadsPrimitives) {
  auto model = sixAxis();
  ASSERT_TRUE(model);
  const auto& box = linkNamed(*model, "link_4").collisions.at(0);
  EXPECT_EQ(box.type, GeometryType::Box);
  EXPECT_TRUE(box.size.isApprox(Eigen::Vector3d(0.2, 0.1, 0.1)));
  const auto& cylinder = linkNamed(*model, "link_5").collisions.at(0);
  EXPECT_EQ(cylinder.type, GeometryType::Cylinder);
  EXPECT_DOUBLE_EQ(cylinder.radius, 0.05);
  EXPECT_DOUBLE_EQ(cylinder.length, 0.1);
  // rpy (pi/2, 0, 0) turns the cylinder's z axis onto -y.
  EXPECT_TRUE((cylinder.origin.linear() * Eigen::Vector3d::UnitZ())
                  .isApprox(-Eigen::Vector3d::UnitY(), 1e-12));
  const auto& sphere = linkNamed(*model, "link_6").collisions.at(0);
  EXPECT_EQ(sphere.type, GeometryType::Sphere);
  EXPECT_DOUBLE_EQ(sphere.radius, 0.04);
}

TEST(UrdfLoader, ResolvesFileUrisAndExplicitPackages) {
  const fs::path meshes = kData / "test_robot/meshes";
  const std::string uri = "file://" + (meshes / "link_3.stl").string();
  auto file = resolveMeshUri(uri, "/nonexistent", {});
  ASSERT_TRUE(file) << file.error().describe();
  EXPECT_TRUE(fs::equivalent(*file, meshes / "link_3.stl"));

  // A package found through an explicit NAME -> folder entry, from a folder outside it.
  PackagePaths packages;
  packages.packages["renamed"] = kData / "test_robot";
  auto viaMap = resolveMeshUri("package://renamed/meshes/base.stl", "/tmp", packages);
  ASSERT_TRUE(viaMap) << viaMap.error().describe();
  EXPECT_TRUE(fs::equivalent(*viaMap, meshes / "base.stl"));
  // ... and through a folder that contains packages.
  PackagePaths search;
  search.searchDirs.push_back(kData);
  auto viaSearch = resolveMeshUri("package://test_robot/meshes/link_1.stl", "/tmp", search);
  ASSERT_TRUE(viaSearch) << viaSearch.error().describe();
}

TEST(UrdfLoader, MissingMeshAndPackageAreTypedErrors) {
  auto missing = resolveMeshUri("package://no_such_package/meshes/a.stl", "/tmp", {});
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
  EXPECT_NE(missing.error().message.find("no_such_package"), std::string::npos);

  const std::string xml = R"(<robot name="r"><link name="a"><visual><geometry>
      <mesh filename="meshes/nothing_here.stl"/></geometry></visual></link></robot>)";
  auto description = parseUrdf(xml, kData);
  ASSERT_FALSE(description);
  EXPECT_EQ(description.error().code, ErrorCode::NotFound);
  EXPECT_NE(description.error().message.find("nothing_here.stl"), std::string::npos);
  EXPECT_NE(description.error().message.find("link 'a'"), std::string::npos);

  UrdfOptions lenient;
  lenient.requireMeshes = false;
  auto kept = parseUrdf(xml, kData, lenient);
  ASSERT_TRUE(kept);
  EXPECT_TRUE(kept->links.at(0).visuals.at(0).meshFile.empty());

  auto http = resolveMeshUri("http://example.com/a.stl", "/tmp", {});
  ASSERT_FALSE(http);
  EXPECT_EQ(http.error().code, ErrorCode::Unsupported);
}

TEST(UrdfLoader, MalformedUrdfIsFormatError) {
  auto broken = parseUrdf(
      "<robot name='x'><link name='a'/><joint name='j' type='revolute'>"
      "<parent link='a'/><child link='missing'/></joint></robot>",
      kData);
  ASSERT_FALSE(broken);
  EXPECT_EQ(broken.error().code, ErrorCode::FormatError);
  auto notXml = parseUrdf("this is not xml", kData);
  ASSERT_FALSE(notXml);
  EXPECT_EQ(notXml.error().code, ErrorCode::FormatError);
  auto absent = readUrdf(kData / "absent.urdf");
  ASSERT_FALSE(absent);
  EXPECT_EQ(absent.error().code, ErrorCode::NotFound);
}

TEST(UrdfLoader, ChainErrorsNameTheLinks) {
  ModelOptions badTip = flangeChain();
  badTip.tipLink = "no_link";
  auto model = loadUrdf(kSixAxis, badTip);
  ASSERT_FALSE(model);
  EXPECT_NE(model.error().message.find("no_link"), std::string::npos);

  ModelOptions reversed;
  reversed.baseLink = "link_3";
  reversed.tipLink = "link_1";
  auto upside = loadUrdf(kSixAxis, reversed);
  ASSERT_FALSE(upside);
  EXPECT_NE(upside.error().message.find("not below"), std::string::npos);

  // Without a tip the only leaf (tool0) is the tip.
  auto defaults = loadUrdf(kSixAxis, {});
  ASSERT_TRUE(defaults) << defaults.error().describe();
  EXPECT_EQ((*defaults)->tipLink(), "tool0");
  EXPECT_EQ((*defaults)->baseLink(), "base_link");
}

TEST(ForwardKinematics, HandComputedPoses) {
  auto model = sixAxis();
  ASSERT_TRUE(model);
  // Zero: offsets add up along x and z; the flange's +z points along +x.
  auto flange = model->flangePose({0, 0, 0, 0, 0, 0});
  ASSERT_TRUE(flange);
  EXPECT_TRUE(flange->translation().isApprox(Eigen::Vector3d(0.9, 0, 1.3), 1e-12));
  EXPECT_TRUE(
      (flange->linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-12));

  // joint_1 = 90 deg turns the whole arm about z.
  flange = model->flangePose({kPi / 2, 0, 0, 0, 0, 0});
  EXPECT_TRUE(flange->translation().isApprox(Eigen::Vector3d(0, 0.9, 1.3), 1e-12));
  EXPECT_TRUE(
      (flange->linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));

  // joint_2 = 90 deg swings (0.8, 0, 0.7) from the shoulder at (0.1, 0, 0.6) to (0.7, 0, -0.8).
  flange = model->flangePose({0, kPi / 2, 0, 0, 0, 0});
  EXPECT_NEAR((flange->translation() - Eigen::Vector3d(0.8, 0, -0.2)).norm(), 0, 1e-12);

  // joint_3 = -90 deg points the forearm up: the flange lands on (0, 0, 2.0) looking up.
  flange = model->flangePose({0, 0, -kPi / 2, 0, 0, 0});
  EXPECT_NEAR((flange->translation() - Eigen::Vector3d(0, 0, 2.0)).norm(), 0, 1e-12);
  EXPECT_TRUE(
      (flange->linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));

  // joint_5 = 90 deg points the flange straight down from the wrist at (0.8, 0, 1.3).
  flange = model->flangePose({0, 0, 0, 0, kPi / 2, 0});
  EXPECT_NEAR((flange->translation() - Eigen::Vector3d(0.8, 0, 1.2)).norm(), 0, 1e-12);
  EXPECT_TRUE(
      (flange->linear() * Eigen::Vector3d::UnitZ()).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(ForwardKinematics, BasePoseAndToolGiveWorldTcp) {
  ModelOptions options = flangeChain();
  options.worldFromBase = poseFromXyzRpy({1, 2, 0.5}, {0, 0, kPi / 2});
  options.flangeFromTcp = poseFromXyzRpy({0, 0, 0.1}, {0, 0, 0});
  auto model = sixAxis(options);
  ASSERT_TRUE(model);
  auto tcp = model->tcpPose({0, 0, 0, 0, 0, 0});
  ASSERT_TRUE(tcp);
  // Flange (0.9, 0, 1.3) plus 0.1 m along +x, turned 90 deg about z and moved to (1, 2, 0.5).
  EXPECT_NEAR((tcp->translation() - Eigen::Vector3d(1.0, 3.0, 1.8)).norm(), 0, 1e-12);
  auto poses = model->linkPoses({0, 0, 0, 0, 0, 0});
  ASSERT_TRUE(poses);
  EXPECT_TRUE(poses->at(model->linkIndex("base_link")).isApprox(options.worldFromBase, 1e-12));
  EXPECT_NEAR(
      (poses->at(model->linkIndex("link_2")).translation() - Eigen::Vector3d(1, 2.1, 1.1)).norm(),
      0, 1e-12);
  // tool0 is 5 cm beyond the flange along its z, off the chain but moved with it.
  EXPECT_NEAR(
      (poses->at(model->linkIndex("tool0")).translation() - Eigen::Vector3d(1, 2.95, 1.8)).norm(),
      0, 1e-12);

  auto with = model->withTool(Pose::Identity());
  EXPECT_NEAR(
      (with->tcpPose({0, 0, 0, 0, 0, 0})->translation() - Eigen::Vector3d(1, 2.9, 1.8)).norm(), 0,
      1e-12);
  EXPECT_FALSE(model->tcpPose({0, 0, 0}));
}

TEST(ForwardKinematics, LimitsCheckNamesTheJoint) {
  auto model = sixAxis();
  ASSERT_TRUE(model);
  EXPECT_TRUE(model->withinLimits({0, 0, 0, 0, 0, 100}));  // continuous joint_6
  EXPECT_FALSE(model->withinLimits({0, 0, 1.5, 0, 0, 0}));
  auto status = model->checkJoints({0, 0, 1.5, 0, 0, 0});
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(status.error().message.find("joint_3"), std::string::npos);
  EXPECT_FALSE(model->checkJoints({0, 0, std::nan(""), 0, 0, 0}));
  EXPECT_FALSE(model->checkJoints({0, 0}));
}

TEST(DemoRobot, LoadsFromTheDemoCell) {
  cell::Cell cell;
  cell.robot.urdf = "models/robot/kr20_r1810.urdf";
  cell.robot.baseLink = "base_link";
  cell.robot.tipLink = "flange";
  cell.tool.flangeFromTcp = poseFromXyzRpy({0, 0, 0.2}, {0, 0, 0});
  const fs::path dataDir = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";
  auto model = loadRobotModel(cell, dataDir);
  ASSERT_TRUE(model) << model.error().describe();
  EXPECT_EQ((*model)->dof(), 6u);
  // At zero the wrist is 160 + 860 mm ahead of A1 and 520 + 780 + 150 mm up; flange 153 mm on.
  auto tcp = (*model)->tcpPose({0, 0, 0, 0, 0, 0});
  ASSERT_TRUE(tcp);
  EXPECT_NEAR((tcp->translation() - Eigen::Vector3d(1.02 + 0.153 + 0.2, 0, 1.45)).norm(), 0, 1e-9);
  for (const auto& link : (*model)->links())
    for (const auto& g : link.collisions) EXPECT_TRUE(fs::exists(g.meshFile)) << link.name;

  cell.robot.urdf = "models/robot/absent.urdf";
  auto absent = loadRobotModel(cell, dataDir);
  ASSERT_FALSE(absent);
  EXPECT_EQ(absent.error().code, ErrorCode::NotFound);
  EXPECT_NE(absent.error().message.find("absent.urdf"), std::string::npos);
}
