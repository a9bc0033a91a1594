// checkCell on the bundled demo cell and on copies of it with one mistake each: every mistake a
// run would stop on is named, with the field and the fix, and the demo itself passes.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/cell/cell_json.hpp"
#include "engine/checks/bin_reach.hpp"
#include "engine/checks/cell_check.hpp"

namespace fs = std::filesystem;
using namespace pdk;

namespace {

const fs::path kDemo = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";

/// A copy of the demo cell folder that a test may break.
class CellCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("pdk-cell-check-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
           "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::copy(kDemo, dir, fs::copy_options::recursive);
    std::ifstream in(dir / "cell.json");
    auto parsed = cell::cellFromJson(nlohmann::json::parse(in));
    ASSERT_TRUE(parsed) << parsed.error().describe();
    cell = *parsed;
  }
  void TearDown() override { fs::remove_all(dir); }

  std::vector<params::Issue> check(bool reach = false) {
    checks::CellCheckOptions options;
    options.checkReach = reach;
    return checks::checkCell(cell, dir, options);
  }

  fs::path dir;
  cell::Cell cell;
};

std::string all(const std::vector<params::Issue>& issues) {
  std::string text;
  for (const auto& i : issues) text += i.describe() + "\n";
  return text;
}

/// The one issue at `path`, or a failure listing what was found.
::testing::AssertionResult hasIssue(const std::vector<params::Issue>& issues,
                                    const std::string& path, const std::string& words) {
  for (const auto& i : issues)
    if (i.path == path && i.message.find(words) != std::string::npos)
      return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "no issue at " << path << " saying '" << words
                                       << "'; found:\n" << all(issues);
}

}  // namespace

TEST_F(CellCheck, TheDemoCellPassesEveryCheck) {
  const auto issues = check(true);
  EXPECT_TRUE(issues.empty()) << all(issues);
}

TEST_F(CellCheck, AMissingRobotMeshIsNamedWithTheArchiveFix) {
  fs::remove(dir / "models/robot/meshes/link_3.stl");
  const auto issues = check();
  EXPECT_TRUE(hasIssue(issues, "cell.robot.urdf", "link_3")) << all(issues);
  EXPECT_TRUE(hasIssue(issues, "cell.robot.urdf", "inside the archive"));
}

TEST_F(CellCheck, ARobotMeshFoundOnlyOutsideTheArchiveIsNamed) {
  // The URDF points at a mesh by an absolute path: a run here finds it, another machine not.
  const fs::path outside = fs::temp_directory_path() / ("pdk-outside-" + dir.filename().string());
  fs::create_directories(outside);
  fs::copy_file(dir / "models/robot/meshes/link_2.stl", outside / "link_2.stl",
                fs::copy_options::overwrite_existing);
  const fs::path urdf = dir / "models/robot/kr20_r1810.urdf";
  std::ifstream in(urdf);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  in.close();
  const std::string from = "meshes/link_2.stl";
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + 1))
    text.replace(at, from.size(), (outside / "link_2.stl").string());
  std::ofstream(urdf) << text;
  const auto issues = check();
  fs::remove_all(outside);
  EXPECT_TRUE(hasIssue(issues, "cell.robot.urdf", "outside the archive")) << all(issues);
}

TEST_F(CellCheck, AMissingPartMeshIsNamed) {
  fs::remove(dir / cell.part.mesh);
  EXPECT_TRUE(hasIssue(check(), "cell.part.mesh", "not in the archive"));
}

TEST_F(CellCheck, AMillimetreMeshDeclaredInMetresIsCaughtWithTheScaleThatFixesIt) {
  cell.part.meshScale = 1;  // the demo's hat part is drawn in mm
  EXPECT_TRUE(hasIssue(check(), "cell.part.mesh_scale", "probably in millimetres; set mesh_scale to 0.001"));
}

TEST_F(CellCheck, AMetreMeshDeclaredInMillimetresIsCaughtWithTheScaleThatFixesIt) {
  cell.part.meshScale = 1e-6;  // as if the mm mesh were in metres and declared mm
  EXPECT_TRUE(hasIssue(check(), "cell.part.mesh_scale", "probably in metres; set mesh_scale to 0.001"));
}

TEST_F(CellCheck, APartBiggerThanTheBinIsCaught) {
  cell.bin.innerSize = {0.1, 0.08, 0.1};
  EXPECT_TRUE(hasIssue(check(), "cell.part.mesh", "does not fit lying flat in the bin"));
}

TEST_F(CellCheck, APartTooSmallForTheCameraIsCaught) {
  cell.camera.intrinsics.fx = cell.camera.intrinsics.fy = 20;
  EXPECT_TRUE(hasIssue(check(), "cell.camera.intrinsics", "pixels of the image"));
}

TEST_F(CellCheck, AGraspPointOffThePartIsCaught) {
  cell.part.graspPoints[0].pose.translation().z() += 0.02;
  EXPECT_TRUE(hasIssue(check(), "cell.part.grasp_points[0].pose", "from the part's surface"));
}

TEST_F(CellCheck, AGraspPointApproachingFromInsideThePartIsCaught) {
  auto& pose = cell.part.graspPoints[0].pose;
  pose.linear() = pose.linear() * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  EXPECT_TRUE(hasIssue(check(), "cell.part.grasp_points[0].pose", "points out of the part"));
}

TEST_F(CellCheck, ACupTooLargeForTheGraspFaceIsCaught) {
  cell.tool.contactRadius = 0.06;
  EXPECT_TRUE(hasIssue(check(), "cell.part.grasp_points[0]", "does not seal"));
}

TEST_F(CellCheck, AHomePoseOutsideTheJointLimitsIsCaught) {
  cell.homeJoints[1] = 3.0;  // axis 2 stops at 155 deg
  EXPECT_TRUE(hasIssue(check(true), "cell.home_joints[1]", "outside its limits"));
}

TEST_F(CellCheck, ADropPoseInCollisionIsCaught) {
  cell.dropJoints = {0.0, 1.2, 0.3, 0.0, 1.2, 0.0};  // reaching down through the bin
  EXPECT_TRUE(hasIssue(check(true), "cell.drop_joints", "collides"));
}

TEST_F(CellCheck, ABinOutOfReachIsCaught) {
  cell.bin.pose.translation().x() = 2.6;
  cell.camera.worldFromCamera.translation().x() += 1.55;
  EXPECT_TRUE(hasIssue(check(true), "cell.bin.pose", "cannot be reached"));
}

TEST_F(CellCheck, TheReachMapCoversTheBinAndSaysWhyAPointFails) {
  auto near = checks::sampleBinReach(cell, dir, 4);
  ASSERT_TRUE(near) << near.error().describe();
  ASSERT_EQ(near->size(), 16u);
  for (const auto& s : *near) {
    EXPECT_TRUE(s.reachable) << s.why;
    // On the bin floor's grid, inside the walls, a part's thickness up.
    const Eigen::Vector3d local = cell.bin.pose.inverse() * s.position;
    EXPECT_LT(std::abs(local.x()), cell.bin.innerSize.x() / 2);
    EXPECT_LT(std::abs(local.y()), cell.bin.innerSize.y() / 2);
    EXPECT_NEAR(local.z(), 0.025, 1e-3);
  }
  cell.bin.pose.translation().x() = 2.6;
  auto far = checks::sampleBinReach(cell, dir, 4);
  ASSERT_TRUE(far);
  for (const auto& s : *far) {
    EXPECT_FALSE(s.reachable);
    EXPECT_EQ(s.why, "no joint solution");
  }
}
