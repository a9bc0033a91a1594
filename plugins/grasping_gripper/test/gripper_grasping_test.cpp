// PassiveGripperGrasping and ActiveGripperGrasping in the demo cell (KR20 robot, bin, vacuum
// tool) with box-shaped parts: tool fit, bin and neighbour rejection, reachability, the
// pick-ordering strategies, the avoid list and parameter validation.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <unistd.h>

#include <gtest/gtest.h>

#include "engine/cell/cell_json.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "plugins/grasping_gripper/active_gripper_grasping.hpp"
#include "plugins/grasping_gripper/passive_gripper_grasping.hpp"

namespace fs = std::filesystem;
using namespace pdk;
using namespace pdk::plugins::gripper;

namespace {

constexpr double kPi = std::numbers::pi;
const fs::path kDemo = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";

/// Writes an ASCII STL of the box lo..hi (metres) and returns its path.
fs::path writeBoxStl(const std::string& name, const Eigen::Vector3d& lo,
                     const Eigen::Vector3d& hi) {
  const fs::path dir = fs::temp_directory_path() / ("pdk_gripper_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".stl");
  std::ofstream out(file);
  out << "solid " << name << "\n";
  auto v = [&](int i) {
    return Eigen::Vector3d(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                           i & 4 ? hi.z() : lo.z());
  };
  const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : f)
    for (const auto& t : {std::array{q[0], q[1], q[2]}, std::array{q[0], q[2], q[3]}}) {
      const Eigen::Vector3d n = (v(t[1]) - v(t[0])).cross(v(t[2]) - v(t[0])).normalized();
      out << " facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n  outer loop\n";
      for (int i : t) out << "   vertex " << v(i).x() << " " << v(i).y() << " " << v(i).z() << "\n";
      out << "  endloop\n endfacet\n";
    }
  out << "endsolid " << name << "\n";
  return file;
}

/// The demo cell with a box part `size` (m, lying on z = 0 of its frame) grasped at its top
/// centre from above.
cell::Cell demoCell(const Eigen::Vector3d& size, double rotationTolerance = kPi,
                    double tiltTolerance = 0.3) {
  std::ifstream in(kDemo / "cell.json");
  auto c = cell::cellFromJson(nlohmann::json::parse(in));
  EXPECT_TRUE(c) << c.error().message;
  const std::string name = "box_" + std::to_string(static_cast<int>(size.x() * 1000)) + "_" +
                           std::to_string(static_cast<int>(size.y() * 1000)) + "_" +
                           std::to_string(static_cast<int>(size.z() * 1000));
  c->part.mesh =
      writeBoxStl(name, {-size.x() / 2, -size.y() / 2, 0}, {size.x() / 2, size.y() / 2, size.z()})
          .string();
  c->part.meshScale = 1.0;
  c->part.symmetry = {};
  cell::GraspPoint top;
  top.pose = poseFromXyzRpy({0, 0, size.z()}, {kPi, 0, 0});
  top.approachDistance = 0.08;
  top.tiltTolerance = tiltTolerance;
  top.rotationTolerance = rotationTolerance;
  c->part.graspPoints = {top};
  return *c;
}

std::shared_ptr<const robot::RobotModel> demoRobot(const cell::Cell& c) {
  auto model = robot::loadRobotModel(c, kDemo);
  EXPECT_TRUE(model) << model.error().describe();
  return model ? *model : nullptr;
}

template <typename G>
Status configure(G& g, const cell::Cell& c, nlohmann::json params,
                 std::shared_ptr<const robot::RobotModel> robot = nullptr) {
  ServiceContext ctx;
  ctx.cell = &c;
  ctx.dataDir = kDemo;
  ctx.robot = robot;
  const auto schema = G::schema();
  auto issues = params::validate(schema, params);
  EXPECT_TRUE(issues.empty()) << params::describe(issues);
  return g.configure(params::withDefaults(schema, params), ctx);
}

const nlohmann::json kNoRobot = {{"check_ik", false}, {"check_robot", false}};

ObjectPose partAt(std::int64_t id, const cell::Cell& c, Eigen::Vector3d binXyz, double yaw = 0,
                  double score = 0.9) {
  ObjectPose o;
  o.id = id;
  o.score = score;
  o.pose = c.bin.pose * poseFromXyzRpy(binXyz, {0, 0, yaw});
  return o;
}

/// A frame whose cloud (world = camera frame) samples the top faces of boxes, 2 mm apart.
Frame topFaces(const cell::Cell& c,
               const std::vector<std::pair<ObjectPose, Eigen::Vector3d>>& boxes) {
  Frame f;
  for (const auto& [pose, size] : boxes)
    for (double x = -size.x() / 2; x <= size.x() / 2 + 1e-9; x += 0.002)
      for (double y = -size.y() / 2; y <= size.y() / 2 + 1e-9; y += 0.002)
        f.cloud.points.push_back((pose.pose * Eigen::Vector3d(x, y, size.z())).cast<float>());
  (void)c;
  f.cloud.width = f.cloud.points.size();
  f.cloud.height = 1;
  return f;
}

std::vector<std::int64_t> objectOrder(const std::vector<Grasp>& grasps) {
  std::vector<std::int64_t> order;
  for (const auto& g : grasps)
    if (std::find(order.begin(), order.end(), g.objectId) == order.end())
      order.push_back(g.objectId);
  return order;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

}  // namespace

TEST(PassiveGripper, GraspsAFlatPartFromAboveAndTheRobotReachesIt) {
  const Eigen::Vector3d size(0.06, 0.06, 0.04);
  const auto c = demoCell(size);
  const auto robot = demoRobot(c);
  ASSERT_TRUE(robot);
  PassiveGripperGrasping g;
  ASSERT_TRUE(configure(g, c, nlohmann::json::object(), robot));
  GraspRequest request;
  request.objects = {partAt(7, c, {0, 0, 0})};
  request.robotState.positions = c.homeJoints;
  auto grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps) << grasps.error().describe();
  ASSERT_FALSE(grasps->empty()) << joined(g.rejections());
  EXPECT_LE(grasps->size(), 4u);  // max_grasps_per_part
  const auto& best = grasps->front();
  EXPECT_EQ(best.objectId, 7);
  EXPECT_TRUE(best.tcpPose.translation().isApprox(c.bin.pose * Eigen::Vector3d(0, 0, 0.04), 1e-9));
  EXPECT_NEAR(best.tcpPose.linear().col(2).z(), -1.0, 1e-9);
  EXPECT_TRUE((best.tcpPose * best.partInTcp).isApprox(request.objects[0].pose, 1e-9));
  EXPECT_DOUBLE_EQ(best.approachDistance, 0.08);
  for (std::size_t i = 1; i < grasps->size(); ++i)
    EXPECT_LT((*grasps)[i].score, (*grasps)[i - 1].score);
  // Reachable: IK from home lands on the grasp.
  auto q = robot->inverseKinematics(best.tcpPose, c.homeJoints);
  ASSERT_TRUE(q) << q.error().describe();
}

TEST(PassiveGripper, CupOverAnEdgeOrTooSmallAFaceIsRejected) {
  // A 20 mm wide bar is narrower than the 30 mm demo cup: no seal.
  const auto c = demoCell({0.02, 0.1, 0.03});
  PassiveGripperGrasping vacuum;
  ASSERT_TRUE(configure(vacuum, c, kNoRobot));
  GraspRequest request;
  request.objects = {partAt(1, c, {0, 0, 0})};
  auto grasps = vacuum.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_TRUE(grasps->empty());
  ASSERT_EQ(vacuum.rejections().size(), 1u);
  EXPECT_NE(vacuum.rejections()[0].find("rim is not sealed"), std::string::npos)
      << vacuum.rejections()[0];
  // A magnet needs only most of its face: 20 of 30 mm is not enough at 90 %, enough at 50 %.
  PassiveGripperGrasping magnet;
  ASSERT_TRUE(
      configure(magnet, c, {{"gripper", "magnet"}, {"check_ik", false}, {"check_robot", false}}));
  grasps = magnet.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_TRUE(grasps->empty());
  EXPECT_NE(magnet.rejections()[0].find("rests on the part's surface"), std::string::npos);
  PassiveGripperGrasping lenient;
  ASSERT_TRUE(configure(lenient, c,
                        {{"gripper", "magnet"},
                         {"min_contact_fraction", 0.5},
                         {"check_ik", false},
                         {"check_robot", false}}));
  grasps = lenient.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_FALSE(grasps->empty()) << joined(lenient.rejections());
}

TEST(PassiveGripper, ACupOnATiltedPartTiltsOnlyAsFarAsTheRobotNeeds) {
  // A plate tilted 50 deg, tilt tolerance 0.5 rad (29 deg), approach limit 45 deg: the whole
  // tolerance would leave the cup 29 deg off the face, which no cup seals; 6 deg is enough for
  // the limit and the rim still seals.
  const auto c = demoCell({0.08, 0.08, 0.01}, kPi, 0.5);
  PassiveGripperGrasping g;
  ASSERT_TRUE(configure(g, c, kNoRobot));
  GraspRequest request;
  ObjectPose tilted;
  tilted.id = 3;
  tilted.score = 0.9;
  // Tilted about y: the tool leans along the bin's long side, clear of the walls.
  tilted.pose = c.bin.pose * poseFromXyzRpy({0, 0, 0.05}, {0, 50 * kPi / 180, 0});
  request.objects = {tilted};
  auto grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  ASSERT_FALSE(grasps->empty()) << joined(g.rejections());
  const Eigen::Vector3d faceNormal = tilted.pose.linear().col(2);
  for (const auto& grasp : *grasps) {
    const Eigen::Vector3d approach = grasp.tcpPose.linear().col(2);
    const double offFace = std::acos(std::clamp(-approach.dot(faceNormal), -1.0, 1.0));
    const double fromVertical = std::acos(std::clamp(-approach.z(), -1.0, 1.0));
    EXPECT_LT(offFace, 8 * kPi / 180) << "the cup cannot seal this far off the face";
    EXPECT_LE(fromVertical, 45 * kPi / 180 + 1e-9);
  }
}

TEST(PassiveGripper, TheCupTiltsOffTheFaceNoFurtherThanItSeals) {
  // A plate tilted 20 deg with a 0.5 rad (29 deg) tilt tolerance: turning the cup upright by the
  // whole tolerance would leave it 20 deg off the face, where its rim cannot seal. The search
  // turns it by the seal angle instead, atan(0.8 x 2 mm lip / 15 mm radius) = 6.1 deg: the most
  // upright approach on which the cup still seals.
  const auto c = demoCell({0.08, 0.08, 0.01}, kPi, 0.5);
  PassiveGripperGrasping g;
  ASSERT_TRUE(configure(g, c, kNoRobot));
  ObjectPose tilted;
  tilted.id = 4;
  tilted.score = 0.9;
  tilted.pose = c.bin.pose * poseFromXyzRpy({0, 0, 0.05}, {0, 20 * kPi / 180, 0});
  GraspRequest request;
  request.objects = {tilted};
  auto grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  ASSERT_FALSE(grasps->empty()) << joined(g.rejections());
  const double sealAngle = std::atan(0.8 * 2.0 / 15.0);
  const Eigen::Vector3d faceNormal = tilted.pose.linear().col(2);
  const Eigen::Vector3d approach = grasps->front().tcpPose.linear().col(2);
  EXPECT_NEAR(std::acos(std::clamp(-approach.dot(faceNormal), -1.0, 1.0)), sealAngle, 1e-6);
  EXPECT_NEAR(std::acos(std::clamp(-approach.z(), -1.0, 1.0)), 20 * kPi / 180 - sealAngle, 1e-6);
  // A stiffer lip seals at a smaller angle, and the cup tilts less.
  PassiveGripperGrasping stiff;
  ASSERT_TRUE(configure(stiff, c,
                        {{"surface_tolerance", 0.5}, {"check_ik", false}, {"check_robot", false}}));
  grasps = stiff.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  ASSERT_FALSE(grasps->empty()) << joined(stiff.rejections());
  const Eigen::Vector3d stiffApproach = grasps->front().tcpPose.linear().col(2);
  EXPECT_NEAR(std::acos(std::clamp(-stiffApproach.dot(faceNormal), -1.0, 1.0)),
              std::atan(0.8 * 0.5 / 15.0), 1e-6);
}

TEST(PassiveGripper, ATiltedPartsOwnSurfaceIsNoObstacle) {
  // The scene cloud's 4 mm voxels holding a tilted face reach up to a voxel's diagonal above it,
  // into the cup just above the face: they are the part itself, not a neighbour.
  const Eigen::Vector3d size(0.08, 0.08, 0.01);
  const auto c = demoCell(size, kPi, 0.5);
  PassiveGripperGrasping g;
  ASSERT_TRUE(configure(g, c, kNoRobot));
  for (const double tiltDeg : {0.0, 15.0, 25.0, 35.0}) {
    ObjectPose part;
    part.id = 5;
    part.score = 0.9;
    part.pose = c.bin.pose * poseFromXyzRpy({0.01, 0.02, 0.05},
                                            {tiltDeg * kPi / 180, 0.3 * tiltDeg * kPi / 180, 0.4});
    const Frame alone = topFaces(c, {{part, size}});
    GraspRequest request;
    request.frame = &alone;
    request.objects = {part};
    auto grasps = g.computeGrasps(request, {});
    ASSERT_TRUE(grasps);
    EXPECT_FALSE(grasps->empty()) << "tilted " << tiltDeg << " deg: " << joined(g.rejections());
  }
}

TEST(PassiveGripper, AThinSheetOnTheFloorIsPickedWithTheDefaultPadding) {
  // A 1.5 mm sheet lying flat: the cup's face meets the sheet 1.5 mm above the floor. The 5 mm
  // padding keeps the cup's sides and back off the bin, not its face off the part.
  const auto c = demoCell({0.1, 0.1, 0.0015}, kPi, 0.3);
  PassiveGripperGrasping g;
  ASSERT_TRUE(configure(g, c, kNoRobot));
  GraspRequest request;
  request.objects = {partAt(6, c, {0, 0, 0})};
  auto grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_FALSE(grasps->empty()) << joined(g.rejections());
  // The padding still keeps the tool off the walls: a 120 mm body over the same sheet, its axis
  // 60 mm from a wall, leaves no room for it.
  const double nearWall = c.bin.innerSize.x() / 2 - 0.05 - 0.01;
  PassiveGripperGrasping upright;
  ASSERT_TRUE(configure(upright, demoCell({0.1, 0.1, 0.0015}, kPi, 0.0),
                        {{"body_diameter", 120.0}, {"check_ik", false}, {"check_robot", false}}));
  request.objects = {partAt(8, c, {nearWall, 0, 0})};
  grasps = upright.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_TRUE(grasps->empty());
  ASSERT_EQ(upright.rejections().size(), 1u);
  EXPECT_NE(upright.rejections()[0].find("bin wall +x"), std::string::npos)
      << upright.rejections()[0];
}

TEST(PassiveGripper, GraspThatWouldHitTheBinWallIsRejected) {
  const auto c = demoCell({0.06, 0.06, 0.04}, kPi, 0.0);
  PassiveGripperGrasping g;
  // A 100 mm tool body: the part 30 mm from the +x wall leaves it no room.
  ASSERT_TRUE(
      configure(g, c, {{"body_diameter", 100.0}, {"check_ik", false}, {"check_robot", false}}));
  const double nearWall = c.bin.innerSize.x() / 2 - 0.03;
  GraspRequest request;
  request.objects = {partAt(1, c, {nearWall, 0, 0}), partAt(2, c, {0, 0, 0})};
  auto grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_EQ(objectOrder(*grasps), (std::vector<std::int64_t>{2}));
  ASSERT_EQ(g.rejections().size(), 1u);
  EXPECT_NE(g.rejections()[0].find("part 1"), std::string::npos);
  EXPECT_NE(g.rejections()[0].find("tool body would hit the bin wall +x"), std::string::npos)
      << g.rejections()[0];
  // With a slim body the same part is fine.
  PassiveGripperGrasping slim;
  ASSERT_TRUE(configure(slim, c, kNoRobot));
  grasps = slim.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_EQ(objectOrder(*grasps).size(), 2u) << joined(slim.rejections());
}

TEST(PassiveGripper, APartLiftedOutAlongATiltedApproachMustClearTheWalls) {
  // A 300 mm plate tilted 20 deg about x, grasped along its face normal: the post-pick retreat
  // lifts it 80 mm along that normal, 27 mm sideways towards wall -y. The tool above it clears
  // the wall; the plate's low edge, 15 mm from the wall, would be driven into it.
  const Eigen::Vector3d size(0.1, 0.3, 0.01);
  const auto c = demoCell(size, kPi, 0.0);
  PassiveGripperGrasping g;
  ASSERT_TRUE(configure(g, c, kNoRobot));
  const double tilt = 20 * kPi / 180;
  // The plate's extent towards -y from its origin, tilted by +20 deg about x.
  const double reach = size.y() / 2 * std::cos(tilt) + size.z() * std::sin(tilt);
  auto plate = [&](std::int64_t id, double gapToWall, double signedTilt) {
    ObjectPose o;
    o.id = id;
    o.score = 0.9;
    const double y = -c.bin.innerSize.y() / 2 + gapToWall + reach;
    o.pose = c.bin.pose * poseFromXyzRpy({0, y, 0.06}, {signedTilt, 0, 0});
    return o;
  };
  GraspRequest request;
  request.objects = {plate(1, 0.015, tilt)};
  auto grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_TRUE(grasps->empty());
  ASSERT_EQ(g.rejections().size(), 1u);
  EXPECT_NE(g.rejections()[0].find("the part would hit the bin wall -y as the tool lifts it"),
            std::string::npos)
      << g.rejections()[0];
  // 40 mm from the wall the 27 mm sideways lift plus the 5 mm padding fit.
  request.objects = {plate(2, 0.040, tilt)};
  grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_FALSE(grasps->empty()) << joined(g.rejections());
  // Tilted the other way, the lift leads away from the near wall.
  request.objects = {plate(3, 0.015, -tilt)};
  grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_FALSE(grasps->empty()) << joined(g.rejections());
}

TEST(PassiveGripper, GraspThatWouldHitANeighbouringPartIsRejected) {
  const Eigen::Vector3d low(0.06, 0.06, 0.03), tall(0.06, 0.06, 0.12);
  const auto c = demoCell(low, kPi, 0.0);
  PassiveGripperGrasping g;
  ASSERT_TRUE(
      configure(g, c, {{"body_diameter", 80.0}, {"check_ik", false}, {"check_robot", false}}));
  // A tall neighbour 5 mm beside the part: the 80 mm body comes down over it.
  const auto part = partAt(1, c, {0, 0, 0});
  ObjectPose neighbour = partAt(2, c, {0.065, 0, 0});
  const Frame frame = topFaces(c, {{part, low}, {neighbour, tall}});
  GraspRequest request;
  request.frame = &frame;
  request.objects = {part};
  auto grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_TRUE(grasps->empty());
  ASSERT_FALSE(g.rejections().empty());
  EXPECT_NE(g.rejections()[0].find("would hit a neighbouring part"), std::string::npos)
      << g.rejections()[0];
  // Without the neighbour in the cloud the part's own surface is no obstacle.
  const Frame alone = topFaces(c, {{part, low}});
  request.frame = &alone;
  grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_FALSE(grasps->empty()) << joined(g.rejections());
}

TEST(PassiveGripper, TheRobotCheckTakesANeighbourJustAboveThePartAsAnObstacle) {
  // A 60 x 60 x 40 mm part with a neighbour's face lying 20 mm above its top, across the tool's
  // way: outside the part's box (grown by a voxel's diagonal) though inside its circumsphere.
  // The tool's sweep is let through (max_scene_contacts), so the robot check alone decides.
  const Eigen::Vector3d size(0.06, 0.06, 0.04);
  const auto c = demoCell(size, kPi, 0.0);
  const auto robot = demoRobot(c);
  PassiveGripperGrasping g;
  ASSERT_TRUE(configure(g, c, {{"max_scene_contacts", 100000}}, robot));
  const auto part = partAt(1, c, {0, 0, 0});
  const ObjectPose above = partAt(2, c, {0, 0, 0.02});
  const Frame frame = topFaces(c, {{part, size}, {above, size}});
  GraspRequest request;
  request.frame = &frame;
  request.objects = {part};
  request.robotState.positions = c.homeJoints;
  auto grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_TRUE(grasps->empty());
  ASSERT_FALSE(g.rejections().empty());
  EXPECT_NE(g.rejections()[0].find("at pick the robot collides: tool with scene cloud"),
            std::string::npos)
      << g.rejections()[0];
  // The part's own top face alone is no obstacle to the robot either.
  const Frame alone = topFaces(c, {{part, size}});
  request.frame = &alone;
  grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_FALSE(grasps->empty()) << joined(g.rejections());
}

TEST(PassiveGripper, UnreachableGraspIsRejected) {
  auto c = demoCell({0.06, 0.06, 0.04});
  c.bin.pose = poseFromXyzRpy({3.5, 0, 0.4}, {0, 0, 0});  // beyond the KR20's 1.8 m reach
  const auto robot = demoRobot(c);
  PassiveGripperGrasping g;
  ASSERT_TRUE(configure(g, c, {{"check_robot", false}}, robot));
  GraspRequest request;
  request.objects = {partAt(1, c, {0, 0, 0})};
  auto grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_TRUE(grasps->empty());
  EXPECT_NE(g.rejections().at(0).find("no inverse-kinematics solution"), std::string::npos);
}

TEST(ActiveGripper, PartMustFitTheOpening) {
  auto c = demoCell({0.03, 0.1, 0.04}, 0.0);  // closing along x only
  c.tool.kind = cell::ToolKind::ParallelJaw;
  c.part.graspPoints[0].pose = poseFromXyzRpy({0, 0, 0.02}, {kPi, 0, 0});  // mid-height
  ActiveGripperGrasping g;
  ASSERT_TRUE(configure(g, c,
                        {{"max_opening", 50.0},
                         {"finger_length", 40.0},
                         {"check_ik", false},
                         {"check_robot", false}}));
  GraspRequest request;
  request.objects = {partAt(1, c, {0, 0, 0})};
  auto grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  ASSERT_FALSE(grasps->empty()) << joined(g.rejections());
  // A grasp point turned 90 degrees puts the 100 mm side between the fingers: it does not fit.
  auto across = c;
  across.part.graspPoints[0].pose =
      c.part.graspPoints[0].pose * poseFromXyzRpy({0, 0, 0}, {0, 0, kPi / 2});
  ActiveGripperGrasping wide;
  ASSERT_TRUE(configure(wide, across,
                        {{"max_opening", 50.0},
                         {"finger_length", 40.0},
                         {"check_ik", false},
                         {"check_robot", false}}));
  grasps = wide.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_TRUE(grasps->empty());
  EXPECT_NE(wide.rejections().at(0).find("needs an opening of 110.0 mm"), std::string::npos)
      << wide.rejections()[0];
  // Fingers shorter than the part above the TCP leave the palm on the part.
  ActiveGripperGrasping shortFingers;
  ASSERT_TRUE(configure(shortFingers, c,
                        {{"max_opening", 50.0},
                         {"finger_length", 10.0},
                         {"check_ik", false},
                         {"check_robot", false}}));
  request.objects = {partAt(1, c, {0, 0, 0})};
  grasps = shortFingers.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_TRUE(grasps->empty());
  EXPECT_NE(shortFingers.rejections().at(0).find("palm"), std::string::npos);
}

TEST(ActiveGripper, FingerThatWouldHitANeighbourOrTheWallIsRejected) {
  const Eigen::Vector3d size(0.03, 0.03, 0.04);
  auto c = demoCell(size, 0.0, 0.0);
  c.tool.kind = cell::ToolKind::ParallelJaw;
  c.part.graspPoints[0].pose = poseFromXyzRpy({0, 0, 0.02}, {kPi, 0, 0});
  const nlohmann::json params = {{"max_opening", 60.0},
                                 {"finger_length", 40.0},
                                 {"palm_diameter", 40.0},
                                 {"check_ik", false},
                                 {"check_robot", false}};
  ActiveGripperGrasping g;
  ASSERT_TRUE(configure(g, c, params));
  // A neighbour 8 mm beside the part along the closing axis: the +x finger (from 15 + 5 mm
  // clearance to 10 mm further out) comes down on it.
  const auto part = partAt(1, c, {0, 0, 0});
  const auto neighbour = partAt(2, c, {0.038, 0, 0});
  const Frame frame = topFaces(c, {{part, size}, {neighbour, size}});
  GraspRequest request;
  request.frame = &frame;
  request.objects = {part};
  auto grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_TRUE(grasps->empty());
  EXPECT_NE(g.rejections().at(0).find("finger +x would hit a neighbouring part"), std::string::npos)
      << g.rejections()[0];
  // Allowed to turn the wrist, the fingers close along y instead and miss the neighbour.
  auto turnable = c;
  turnable.part.graspPoints[0].rotationTolerance = kPi / 2;
  ActiveGripperGrasping t;
  ASSERT_TRUE(configure(t, turnable, params));
  grasps = t.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  ASSERT_FALSE(grasps->empty()) << joined(t.rejections());
  EXPECT_NEAR(std::abs(grasps->front().tcpPose.linear().col(0).dot(c.bin.pose.linear().col(1))),
              1.0, 1e-9);
  // Near the -y wall (15 mm) with the fingers closing along y: the finger hits the wall.
  request.frame = nullptr;
  request.objects = {partAt(3, turnable, {0, -turnable.bin.innerSize.y() / 2 + 0.025, 0})};
  auto wallSide = turnable;
  wallSide.part.graspPoints[0].pose =
      poseFromXyzRpy({0, 0, 0.02}, {kPi, 0, 0}) * poseFromXyzRpy({0, 0, 0}, {0, 0, kPi / 2});
  wallSide.part.graspPoints[0].rotationTolerance = 0;
  ActiveGripperGrasping w;
  ASSERT_TRUE(configure(w, wallSide, params));
  grasps = w.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_TRUE(grasps->empty());
  EXPECT_NE(w.rejections().at(0).find("would hit the bin wall -y"), std::string::npos)
      << w.rejections()[0];
}

TEST(PickOrder, StrategiesOrderAHandMadeSet) {
  const Eigen::Vector3d size(0.06, 0.06, 0.04);
  const auto c = demoCell(size, kPi, 0.0);
  // 1: centre, low, good score, half hidden; 2: raised, off centre, poor score, fully visible;
  // 3: near a corner, lowest, best score, mostly visible.
  ObjectPose a = partAt(1, c, {0.0, 0.0, 0.0}, 0, 0.8);
  a.visibleFraction = 0.5;
  ObjectPose b = partAt(2, c, {0.12, 0.05, 0.06}, 0, 0.6);
  b.visibleFraction = 1.0;
  ObjectPose d = partAt(3, c, {-0.2, -0.12, -0.0}, 0, 0.95);
  d.visibleFraction = 0.8;
  d.pose = c.bin.pose * poseFromXyzRpy({-0.2, -0.12, -0.005}, {0, 0, 0});
  GraspRequest request;
  request.objects = {a, b, d};
  auto orderFor = [&](const std::string& strategy) {
    PassiveGripperGrasping g;
    EXPECT_TRUE(
        configure(g, c, {{"strategy", strategy}, {"check_ik", false}, {"check_robot", false}}));
    auto grasps = g.computeGrasps(request, {});
    EXPECT_TRUE(grasps);
    return grasps ? objectOrder(*grasps) : std::vector<std::int64_t>{};
  };
  EXPECT_EQ(orderFor("highest_first"), (std::vector<std::int64_t>{2, 1, 3}));
  EXPECT_EQ(orderFor("score"), (std::vector<std::int64_t>{3, 1, 2}));
  EXPECT_EQ(orderFor("least_occluded"), (std::vector<std::int64_t>{2, 3, 1}));
  EXPECT_EQ(orderFor("closest_to_bin_centre"), (std::vector<std::int64_t>{1, 2, 3}));
}

TEST(PickOrder, OcclusionFromTheCloudWhenVisibilityIsUnknown) {
  const Eigen::Vector3d size(0.06, 0.06, 0.04);
  const auto c = demoCell(size, kPi, 0.0);
  // Part 1 has a plate lying over half of it 60 mm up; part 2 is free.
  ObjectPose covered = partAt(1, c, {-0.1, 0, 0});
  ObjectPose free = partAt(2, c, {0.1, 0, 0});
  ObjectPose plate = partAt(9, c, {-0.1 + 0.03, 0, 0.06});
  const Frame frame =
      topFaces(c, {{covered, size}, {free, size}, {plate, Eigen::Vector3d(0.03, 0.06, 0.005)}});
  EXPECT_GT(grasping::occlusionOf(covered, &frame.cloud, c.bin, 0.04, 0.05), 0.15);
  EXPECT_NEAR(grasping::occlusionOf(free, &frame.cloud, c.bin, 0.04, 0.05), 0.0, 1e-12);
  ObjectPose known = free;
  known.visibleFraction = 0.25;
  EXPECT_NEAR(grasping::occlusionOf(known, &frame.cloud, c.bin, 0.04, 0.05), 0.75, 1e-12);
}

TEST(AvoidList, PartsThatFailedBeforeAreSkipped) {
  const auto c = demoCell({0.06, 0.06, 0.04});
  PassiveGripperGrasping g;
  ASSERT_TRUE(configure(g, c, kNoRobot));
  GraspRequest request;
  request.objects = {partAt(1, c, {0, 0, 0.05}), partAt(2, c, {0.1, 0, 0}),
                     partAt(3, c, {-0.1, 0, 0})};
  request.avoidObjectIds = {1, 3};
  auto grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_EQ(objectOrder(*grasps), (std::vector<std::int64_t>{2}));
  EXPECT_NE(joined(g.rejections()).find("part 1: on the avoid list"), std::string::npos);
  EXPECT_NE(joined(g.rejections()).find("part 3: on the avoid list"), std::string::npos);
  request.avoidObjectIds.clear();
  grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  EXPECT_EQ(objectOrder(*grasps).front(), 1);  // the highest, once allowed
}

TEST(Parameters, BadValuesAreRejected) {
  const auto passive = PassiveGripperGrasping::schema();
  EXPECT_FALSE(params::validate(passive, {{"strategy", "random"}}).empty());
  EXPECT_FALSE(params::validate(passive, {{"max_approach_tilt", 120.0}}).empty());
  EXPECT_FALSE(params::validate(passive, {{"cup_diameter", -1.0}}).empty());
  EXPECT_FALSE(params::validate(passive, {{"min_contact_fraction", 1.5}}).empty());
  EXPECT_FALSE(params::validate(passive, {{"gripper", "suction"}}).empty());
  const auto active = ActiveGripperGrasping::schema();
  EXPECT_FALSE(params::validate(active, {{"finger_length", 0.0}}).empty());
  EXPECT_FALSE(params::validate(active, {{"clearance", "wide"}}).empty());
  auto issues = params::validate(active, {{"max_grasps_per_part", 0}});
  ASSERT_FALSE(issues.empty());
  EXPECT_NE(issues[0].describe().find("max_grasps_per_part"), std::string::npos);

  // Consistent alone, inconsistent together: configure names the parameter.
  const auto c = demoCell({0.06, 0.06, 0.04});
  PassiveGripperGrasping g;
  auto area = configure(g, c,
                        {{"cup_diameter", 20.0},
                         {"min_contact_area", 1000.0},
                         {"check_ik", false},
                         {"check_robot", false}});
  ASSERT_FALSE(area);
  EXPECT_EQ(area.error().code, ErrorCode::InvalidParameter);
  EXPECT_NE(area.error().message.find("min_contact_area"), std::string::npos);
  ActiveGripperGrasping a;
  auto jaw = configure(
      a, c,
      {{"max_opening", 20.0}, {"min_width", 15.0}, {"check_ik", false}, {"check_robot", false}});
  ASSERT_FALSE(jaw);
  EXPECT_NE(jaw.error().message.find("min_width"), std::string::npos);
  // Reachability without a robot model is a configuration error, not a silent skip.
  PassiveGripperGrasping noRobot;
  auto missing = configure(noRobot, c, nlohmann::json::object());
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("cell.robot.urdf"), std::string::npos);
  // A part without a CAD model cannot be fitted.
  auto noMesh = c;
  noMesh.part.mesh.clear();
  PassiveGripperGrasping m;
  auto meshless = configure(m, noMesh, kNoRobot);
  ASSERT_FALSE(meshless);
  EXPECT_NE(meshless.error().message.find("cell.part.mesh"), std::string::npos);
}
