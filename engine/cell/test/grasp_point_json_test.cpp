// Grasp points, robot mounting and package paths in cell.json: parsing, validation with dotted
// paths, round trips.
#include <cmath>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/cell/cell_json.hpp"

using namespace pdk;

namespace {

constexpr double kPi = std::numbers::pi;

nlohmann::json demoCellJson() {
  std::ifstream in(std::string(PDK_SOURCE_DIR) + "/resources/cells/demo/cell.json");
  return nlohmann::json::parse(in);
}

std::string errorOf(const nlohmann::json& j) {
  auto cell = cell::cellFromJson(j);
  return cell ? std::string("(no error)") : cell.error().message;
}

}  // namespace

TEST(GraspPointJson, PositionAndApproachBuildThePose) {
  auto j = demoCellJson();
  j["part"]["grasp_points"] = {{{"name", "side"},
                                {"position", {0.01, 0.02, 0.03}},
                                {"approach", {0, 0, -2}},
                                {"tilt_tolerance", 0.3},
                                {"rotation_tolerance", kPi},
                                {"priority", 4}},
                               {{"position", {0, 0, 0}}, {"approach", {1, 0, 0}}}};
  auto cell = cell::cellFromJson(j);
  ASSERT_TRUE(cell) << cell.error().message;
  ASSERT_EQ(cell->part.graspPoints.size(), 2u);
  const auto& g = cell->part.graspPoints[0];
  EXPECT_EQ(g.name, "side");
  EXPECT_TRUE(g.position().isApprox(Eigen::Vector3d(0.01, 0.02, 0.03)));
  EXPECT_TRUE(g.approach().isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
  EXPECT_NEAR(g.pose.linear().determinant(), 1.0, 1e-12);
  EXPECT_TRUE(g.pose.linear().col(0).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_DOUBLE_EQ(g.tiltTolerance, 0.3);
  EXPECT_EQ(g.priority, 4);
  // An approach along the part's x axis takes y as the reference for the TCP x axis.
  const auto& side = cell->part.graspPoints[1];
  EXPECT_TRUE(side.approach().isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_NEAR(side.pose.linear().determinant(), 1.0, 1e-12);

  auto again = cell::cellFromJson(cell::toJson(*cell));
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(again->part.graspPoints[0].name, "side");
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_TRUE(again->part.graspPoints[i].pose.isApprox(cell->part.graspPoints[i].pose, 1e-12));
}

TEST(GraspPointJson, InvalidGraspPointsNameTheField) {
  auto j = demoCellJson();
  j["part"]["grasp_points"] = {{{"pose", nlohmann::json::object()}, {"tilt_tolerance", 2.0}}};
  EXPECT_EQ(errorOf(j),
            "part.grasp_points[0].tilt_tolerance: must be within [0, pi/2] rad (0 to 90 deg)");
  j["part"]["grasp_points"] = {{{"pose", nlohmann::json::object()}, {"rotation_tolerance", -0.1}}};
  EXPECT_EQ(errorOf(j),
            "part.grasp_points[0].rotation_tolerance: must be within [0, pi] rad (0 to 180 deg)");
  j["part"]["grasp_points"] = {{{"position", {0, 0, 0}}, {"approach", {0, 0, 0}}}};
  EXPECT_EQ(errorOf(j), "part.grasp_points[0].approach: must not be the zero vector");
  j["part"]["grasp_points"] = {{{"approach", {0, 0, 1}}}};
  EXPECT_EQ(errorOf(j), "part.grasp_points[0].position: is required but missing");
  j["part"]["grasp_points"] = {{{"priority", 1}}};
  EXPECT_EQ(errorOf(j), "part.grasp_points[0]: needs 'pose', or 'position' and 'approach'");
  j["part"]["grasp_points"] = {
      {{"pose", nlohmann::json::object()}, {"position", {0, 0, 0}}, {"approach", {0, 0, 1}}}};
  EXPECT_EQ(errorOf(j),
            "part.grasp_points[0]: give either 'pose' or 'position' and 'approach', not both");
  j["part"]["grasp_points"] = {{{"pose", nlohmann::json::object()}, {"approach_distance", 0}}};
  EXPECT_NE(errorOf(j).find("part.grasp_points[0].approach_distance"), std::string::npos);
  j["part"]["grasp_points"] = {{{"pose", nlohmann::json::object()}},
                               {{"pose", nlohmann::json::object()}, {"priority", "high"}}};
  EXPECT_NE(errorOf(j).find("part.grasp_points[1].priority"), std::string::npos);
  j = demoCellJson();
  j["part"]["symmetry"] = {{"discrete_order", 0}};
  EXPECT_EQ(errorOf(j), "part.symmetry.discrete_order: must be >= 1");
}

TEST(RobotMountingJson, MountingIsCheckedAgainstTheBasePose) {
  auto j = demoCellJson();
  j["robot"]["mounting"] = "floor";
  auto floor = cell::cellFromJson(j);
  ASSERT_TRUE(floor) << floor.error().message;
  EXPECT_EQ(floor->robot.mounting, cell::Mounting::Floor);

  j["robot"]["mounting"] = "ceiling";
  EXPECT_EQ(errorOf(j).rfind("robot.mounting: 'ceiling' needs base_pose's z axis pointing down "
                             "(base_pose's z axis is 0 deg from world +Z)",
                             0),
            0u)
      << errorOf(j);
  j["robot"]["base_pose"] = {{"position", {0, 0, 2.5}}, {"rpy", {kPi, 0, 0.5}}};
  auto ceiling = cell::cellFromJson(j);
  ASSERT_TRUE(ceiling) << ceiling.error().message;
  EXPECT_EQ(ceiling->robot.mounting, cell::Mounting::Ceiling);
  EXPECT_TRUE(ceiling->robot.basePose.isApprox(
      cell::mountedBasePose(cell::Mounting::Ceiling, {0, 0, 2.5}, 0.5), 1e-9));

  j["robot"]["mounting"] = "wall";
  EXPECT_NE(errorOf(j).find("robot.mounting: 'wall' needs base_pose's z axis horizontal"),
            std::string::npos);
  j["robot"]["base_pose"] = {{"position", {0, 0, 1}}, {"rpy", {0, kPi / 2, 0}}};
  EXPECT_TRUE(cell::cellFromJson(j));
  j["robot"]["mounting"] = "roof";
  EXPECT_EQ(errorOf(j), "robot.mounting: 'roof' is not one of: custom, floor, ceiling, wall");

  j["robot"]["mounting"] = "wall";
  j["robot"]["package_paths"] = {"vendor/robots", "/opt/robots"};
  auto withPaths = cell::cellFromJson(j);
  ASSERT_TRUE(withPaths) << withPaths.error().message;
  EXPECT_EQ(withPaths->robot.packagePaths,
            (std::vector<std::string>{"vendor/robots", "/opt/robots"}));
  auto again = cell::cellFromJson(cell::toJson(*withPaths));
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(again->robot.mounting, cell::Mounting::Wall);
  EXPECT_EQ(again->robot.packagePaths, withPaths->robot.packagePaths);
  j["robot"]["package_paths"] = {"ok", ""};
  EXPECT_EQ(errorOf(j), "robot.package_paths[1]: must be a folder name");
}
