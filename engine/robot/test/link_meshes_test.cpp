// Link meshes loaded through engine/geometry, package search paths from the cell and the
// environment, the 7-axis arm with package:// meshes, and mounting of the base.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <random>

#include <unistd.h>

#include <gtest/gtest.h>

#include "engine/cell/cell.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/robot/urdf_loader.hpp"

namespace fs = std::filesystem;
using namespace pdk;
using namespace pdk::robot;

namespace {

const fs::path kData = fs::path(PDK_SOURCE_DIR) / "engine/robot/test/data";
const fs::path kUrdfs = kData / "test_robot/urdf";
constexpr double kPi = std::numbers::pi;

ModelOptions flangeChain(const Pose& worldFromBase = Pose::Identity()) {
  ModelOptions o;
  o.baseLink = "base_link";
  o.tipLink = "flange";
  o.worldFromBase = worldFromBase;
  return o;
}

const Link& linkNamed(const RobotModel& model, const std::string& name) {
  return model.links().at(static_cast<std::size_t>(model.linkIndex(name)));
}

/// Axis-aligned bounds of a soup: (min, max).
std::pair<Eigen::Vector3d, Eigen::Vector3d> bounds(const geometry::TriangleSoup& soup) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (const auto& v : soup.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

/// A scratch folder of this process, removed at the end of the test.
struct ScratchDir {
  fs::path path =
      fs::temp_directory_path() / ("pdk_link_meshes_" + std::to_string(::getpid()) + "_" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  ScratchDir() { fs::create_directories(path); }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

/// Restores an environment variable when it goes out of scope.
struct EnvGuard {
  std::string name;
  std::optional<std::string> old;
  explicit EnvGuard(std::string n) : name(std::move(n)) {
    if (const char* v = std::getenv(name.c_str())) old = v;
  }
  ~EnvGuard() {
    if (old)
      ::setenv(name.c_str(), old->c_str(), 1);
    else
      ::unsetenv(name.c_str());
  }
};

}  // namespace

TEST(LinkMeshes, StlAndColladaMeshesAreLoadedPerLink) {
  auto model = loadUrdf(kUrdfs / "six_axis.urdf", flangeChain());
  ASSERT_TRUE(model) << model.error().describe();
  const auto& base = linkNamed(**model, "base_link");
  ASSERT_TRUE(base.visuals.at(0).mesh);
  ASSERT_TRUE(base.collisions.at(0).mesh);
  EXPECT_EQ(base.collisions[0].mesh->triangles.size(), 12u);
  // Visual and collision name the same file at the same scale: one soup.
  EXPECT_EQ(base.visuals[0].mesh.get(), base.collisions[0].mesh.get());

  // The COLLADA box of link_2 spans 0.14 x 0.14 x 0.6 m along its own z (Z_UP, metres), as its
  // STL collision box does: the file's axes are kept, as in ROS.
  const auto& link2 = linkNamed(**model, "link_2");
  ASSERT_TRUE(link2.visuals.at(0).mesh);
  auto [lo, hi] = bounds(*link2.visuals[0].mesh);
  EXPECT_TRUE((hi - lo).isApprox(Eigen::Vector3d(0.14, 0.14, 0.6), 1e-6)) << (hi - lo).transpose();
  EXPECT_NEAR(lo.z(), 0.0, 1e-6);
  ASSERT_TRUE(link2.collisions.at(0).mesh);
  auto [stlLo, stlHi] = bounds(*link2.collisions[0].mesh);
  // The STL collision box (0.12 m wide) spans the same 0.6 m along z.
  EXPECT_NEAR(stlLo.z(), lo.z(), 1e-6);
  EXPECT_NEAR(stlHi.z(), hi.z(), 1e-6);

  // link_3's collision mesh is scaled (1, 2, 2): the soup is in metres with the scale applied.
  const auto& link3 = linkNamed(**model, "link_3");
  ASSERT_TRUE(link3.collisions.at(0).mesh);
  auto unscaled = geometry::loadTriangleMesh(link3.collisions[0].meshFile, 1.0, "test");
  ASSERT_TRUE(unscaled);
  auto [ulo, uhi] = bounds(*unscaled);
  auto [slo, shi] = bounds(*link3.collisions[0].mesh);
  EXPECT_TRUE((shi - slo).isApprox((uhi - ulo).cwiseProduct(Eigen::Vector3d(1, 2, 2)), 1e-9));

  // Primitives have no soup.
  EXPECT_FALSE(linkNamed(**model, "link_4").collisions.at(0).mesh);
}

TEST(LinkMeshes, NotLoadedWhenSwitchedOff) {
  UrdfOptions options;
  options.loadMeshes = false;
  auto model = loadUrdf(kUrdfs / "six_axis.urdf", flangeChain(), options);
  ASSERT_TRUE(model) << model.error().describe();
  const auto& base = linkNamed(**model, "base_link");
  EXPECT_FALSE(base.collisions.at(0).mesh);
  EXPECT_FALSE(base.collisions.at(0).meshFile.empty());
}

TEST(LinkMeshes, UnreadableMeshIsFormatErrorNamingTheLink) {
  ScratchDir dir;
  fs::create_directories(dir.path / "pkg/meshes");
  std::ofstream(dir.path / "pkg/meshes/broken.stl") << "solid nothing\nthis is not an stl\n";
  const std::string xml = R"(<robot name="r"><link name="a"><collision><geometry>
      <mesh filename="package://pkg/meshes/broken.stl"/></geometry></collision></link></robot>)";
  UrdfOptions options;
  options.packages.searchDirs.push_back(dir.path);
  auto description = parseUrdf(xml, dir.path, options);
  ASSERT_FALSE(description);
  EXPECT_EQ(description.error().code, ErrorCode::FormatError) << description.error().describe();
  EXPECT_NE(description.error().message.find("link 'a'"), std::string::npos);
  EXPECT_NE(description.error().message.find("broken.stl"), std::string::npos);

  options.requireMeshes = false;
  auto lenient = parseUrdf(xml, dir.path, options);
  ASSERT_TRUE(lenient) << lenient.error().describe();
  EXPECT_FALSE(lenient->links.at(0).collisions.at(0).mesh);
}

TEST(SevenAxis, PackageMeshesInStlColladaAndObjLoad) {
  auto model = loadUrdf(kUrdfs / "seven_axis.urdf", flangeChain());
  ASSERT_TRUE(model) << model.error().describe();
  EXPECT_EQ((*model)->dof(), 7u);
  const auto& base = linkNamed(**model, "base_link").visuals.at(0);
  EXPECT_EQ(base.meshUri, "package://test_robot/meshes/base.stl");
  ASSERT_TRUE(base.mesh);
  const auto& link2 = linkNamed(**model, "link_2").visuals.at(0);
  EXPECT_EQ(link2.meshFile.extension(), ".dae");
  ASSERT_TRUE(link2.mesh);
  const auto& link7 = linkNamed(**model, "link_7").visuals.at(0);
  EXPECT_EQ(link7.meshFile.extension(), ".obj");
  ASSERT_TRUE(link7.mesh);
  EXPECT_EQ(link7.mesh->triangles.size(), 12u);
  auto [lo, hi] = bounds(*link7.mesh);  // 0.1 x 0.1 x 0.05 m box scaled 2 along z
  EXPECT_TRUE((hi - lo).isApprox(Eigen::Vector3d(0.1, 0.1, 0.1), 1e-6)) << (hi - lo).transpose();
  EXPECT_NEAR(link7.origin.translation().z(), 0.02, 1e-12);
}

TEST(SevenAxis, HandComputedForwardKinematics) {
  auto model = loadUrdf(kUrdfs / "seven_axis.urdf", flangeChain());
  ASSERT_TRUE(model) << model.error().describe();
  // Straight up at zero: 0.15 + 3 x 0.21 + 2 x 0.2 + 0.126 = 1.306 m.
  auto flange = (*model)->flangePose(std::vector<double>(7, 0.0));
  ASSERT_TRUE(flange);
  EXPECT_NEAR((flange->translation() - Eigen::Vector3d(0, 0, 1.306)).norm(), 0, 1e-12);
  // joint_2 = 90 deg tips everything above the shoulder (z = 0.36) onto +x: 0.946 m out.
  std::vector<double> q(7, 0.0);
  q[1] = kPi / 2;
  flange = (*model)->flangePose(q);
  EXPECT_NEAR((flange->translation() - Eigen::Vector3d(0.946, 0, 0.36)).norm(), 0, 1e-12);
  EXPECT_TRUE(
      (flange->linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  // joint_4 = -90 deg bends the forearm (from z = 0.78) towards -x: 0.526 m.
  q.assign(7, 0.0);
  q[3] = -kPi / 2;
  flange = (*model)->flangePose(q);
  EXPECT_NEAR((flange->translation() - Eigen::Vector3d(-0.526, 0, 0.78)).norm(), 0, 1e-12);
  // joint_1 and joint_7 turn about the vertical axis: the flange stays put and turns.
  q.assign(7, 0.0);
  q[0] = 0.3;
  q[6] = 0.4;
  flange = (*model)->flangePose(q);
  EXPECT_NEAR((flange->translation() - Eigen::Vector3d(0, 0, 1.306)).norm(), 0, 1e-12);
  EXPECT_NEAR(std::atan2(flange->linear()(1, 0), flange->linear()(0, 0)), 0.7, 1e-12);
}

TEST(SevenAxis, IkRoundTripsRandomReachablePosesWithinLimits) {
  ModelOptions options = flangeChain(poseFromXyzRpy({0.2, 0.1, 0.0}, {0, 0, 0.3}));
  options.flangeFromTcp = poseFromXyzRpy({0, 0, 0.12}, {0, 0, 0});
  auto model = loadUrdf(kUrdfs / "seven_axis.urdf", options);
  ASSERT_TRUE(model) << model.error().describe();
  std::mt19937 rng(7);
  for (int i = 0; i < 25; ++i) {
    std::vector<double> q;
    for (const auto& l : (*model)->limits())
      q.push_back(std::uniform_real_distribution<double>(0.9 * l.lower, 0.9 * l.upper)(rng));
    const Pose target = *(*model)->tcpPose(q);
    // From a seed far from the generating configuration: the redundant arm has many solutions.
    const std::vector<double> seed(7, 0.2);
    auto solution = (*model)->inverseKinematics(target, seed);
    ASSERT_TRUE(solution) << "sample " << i << ": " << solution.error().describe();
    EXPECT_TRUE((*model)->withinLimits(*solution)) << "sample " << i;
    const Pose reached = *(*model)->tcpPose(*solution);
    EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-6) << "sample " << i;
    EXPECT_LT(rotationAngleBetween(reached, target), 1e-6) << "sample " << i;
  }
}

TEST(CellPackages, CellPackagePathsAndEnvironmentAreSearched) {
  ScratchDir dir;
  // A cell data folder with the URDF only; the package lives elsewhere.
  fs::create_directories(dir.path / "data/models/robot");
  fs::create_directories(dir.path / "vendor");
  fs::copy(kData / "test_robot", dir.path / "vendor/test_robot", fs::copy_options::recursive);
  fs::copy_file(kUrdfs / "six_axis.urdf", dir.path / "data/models/robot/arm.urdf");
  // six_axis.urdf refers to one mesh as ../meshes/link_2.stl: give it that neighbour too.
  fs::copy(kData / "test_robot/meshes", dir.path / "data/models/meshes",
           fs::copy_options::recursive);

  cell::Cell cell;
  cell.robot.urdf = "models/robot/arm.urdf";
  cell.robot.baseLink = "base_link";
  cell.robot.tipLink = "flange";
  EnvGuard pdkPath("PDK_PACKAGE_PATH"), rosPath("ROS_PACKAGE_PATH");
  ::unsetenv("PDK_PACKAGE_PATH");
  ::unsetenv("ROS_PACKAGE_PATH");

  auto missing = loadRobotModel(cell, dir.path / "data");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
  EXPECT_NE(missing.error().message.find("package 'test_robot'"), std::string::npos)
      << missing.error().message;
  EXPECT_NE(missing.error().message.find("PDK_PACKAGE_PATH"), std::string::npos);
  EXPECT_NE(missing.error().message.find("in a pipeline archive, put the folder"), std::string::npos);

  cell.robot.packagePaths = {"../vendor"};  // relative to the data folder
  auto viaCell = loadRobotModel(cell, dir.path / "data");
  ASSERT_TRUE(viaCell) << viaCell.error().describe();
  const auto& base = linkNamed(**viaCell, "base_link").collisions.at(0);
  EXPECT_TRUE(fs::equivalent(base.meshFile, dir.path / "vendor/test_robot/meshes/base.stl"));
  ASSERT_TRUE(base.mesh);

  cell.robot.packagePaths.clear();
  ::setenv("PDK_PACKAGE_PATH", ("/nonexistent:" + (dir.path / "vendor").string()).c_str(), 1);
  auto viaEnvironment = loadRobotModel(cell, dir.path / "data");
  ASSERT_TRUE(viaEnvironment) << viaEnvironment.error().describe();
}

TEST(CellPackages, BadPackageNameIsTypedError) {
  const std::string xml = R"(<robot name="r"><link name="a"><visual><geometry>
      <mesh filename="package://test_robto/meshes/base.stl"/></geometry></visual></link></robot>)";
  UrdfOptions options;
  options.packages.searchDirs.push_back(kData);
  auto description = parseUrdf(xml, "/tmp", options);
  ASSERT_FALSE(description);
  EXPECT_EQ(description.error().code, ErrorCode::NotFound);
  EXPECT_NE(description.error().message.find("package 'test_robto'"), std::string::npos);
  EXPECT_NE(description.error().message.find("visual of link 'a'"), std::string::npos);
  auto noFolder = resolveMeshUri("package://just_a_name", "/tmp", {});
  ASSERT_FALSE(noFolder);
  EXPECT_EQ(noFolder.error().code, ErrorCode::FormatError);
}

TEST(Mounting, CeilingAndWallBasePosesMoveTheTcp) {
  const Eigen::Vector3d at(0.5, 0, 2.0);
  auto floor = loadUrdf(kUrdfs / "six_axis.urdf",
                        flangeChain(cell::mountedBasePose(cell::Mounting::Floor, at, 0)));
  auto ceiling = loadUrdf(kUrdfs / "six_axis.urdf",
                          flangeChain(cell::mountedBasePose(cell::Mounting::Ceiling, at, 0)));
  auto wall = loadUrdf(kUrdfs / "six_axis.urdf",
                       flangeChain(cell::mountedBasePose(cell::Mounting::Wall, at, kPi / 2)));
  ASSERT_TRUE(floor && ceiling && wall);
  const std::vector<double> zero(6, 0.0);
  // At zero the flange is 0.9 m along base x and 1.3 m along base z.
  EXPECT_NEAR(((*floor)->flangePose(zero)->translation() - Eigen::Vector3d(1.4, 0, 3.3)).norm(), 0,
              1e-12);
  // Hanging: base z points down, base x stays, base y flips.
  EXPECT_NEAR(((*ceiling)->flangePose(zero)->translation() - Eigen::Vector3d(1.4, 0, 0.7)).norm(),
              0, 1e-12);
  // On a wall facing +y: base z along world +y, base x along world -z.
  EXPECT_NEAR(((*wall)->flangePose(zero)->translation() - Eigen::Vector3d(0.5, 1.3, 1.1)).norm(), 0,
              1e-12);
  // IK works for the hanging robot too.
  const std::vector<double> q{0.2, 0.5, -0.6, 0.3, 0.8, 0.1};
  const Pose target = *(*ceiling)->tcpPose(q);
  auto solution = (*ceiling)->inverseKinematics(target, std::vector<double>(6, 0.1));
  ASSERT_TRUE(solution) << solution.error().describe();
  EXPECT_LT(((*ceiling)->tcpPose(*solution)->translation() - target.translation()).norm(), 1e-6);
}
