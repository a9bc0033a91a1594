#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "plugins/grasping_virtual/grasp_point_grasping.hpp"

using namespace pdk;

namespace {

constexpr double kPi = std::numbers::pi;

cell::Cell hatCell() {
  cell::Cell c;
  c.bin.pose = poseFromXyzRpy({1.0, 0, 0.4}, {0, 0, 0});
  c.bin.innerSize = {0.6, 0.4, 0.25};
  c.tool.flangeFromTcp = poseFromXyzRpy({0, 0, 0.2}, {0, 0, 0});
  c.tool.contactRadius = 0.015;
  cell::GraspPoint top;  // crown top, approach down onto it
  top.pose = poseFromXyzRpy({0, 0, 0.025}, {kPi, 0, 0});
  top.approachDistance = 0.08;
  top.tiltTolerance = 0.6;
  top.rotationTolerance = kPi;
  top.priority = 1;
  cell::GraspPoint inside = top;  // inside the crown, for a part lying upside down
  inside.pose = poseFromXyzRpy({0, 0, 0.023}, {0, 0, 0});
  inside.priority = 0;
  c.part.graspPoints = {top, inside};
  return c;
}

plugins::GraspPointGrasping configured(const cell::Cell& cell, nlohmann::json params = nlohmann::json::object()) {
  plugins::GraspPointGrasping g;
  ServiceContext ctx;
  ctx.cell = &cell;
  const auto schema = plugins::GraspPointGrasping::schema();
  EXPECT_TRUE(params::validate(schema, params).empty());
  EXPECT_TRUE(g.configure(params::withDefaults(schema, params), ctx));
  return g;
}

/// Part ids in the order their first grasp appears.
std::vector<std::int64_t> objectOrder(const std::vector<Grasp>& grasps) {
  std::vector<std::int64_t> order;
  for (const auto& g : grasps)
    if (std::find(order.begin(), order.end(), g.objectId) == order.end()) order.push_back(g.objectId);
  return order;
}

ObjectPose part(std::int64_t id, Eigen::Vector3d binXyz, Eigen::Vector3d rpy, const cell::Cell& c) {
  ObjectPose o;
  o.id = id;
  o.score = 0.9;
  o.pose = c.bin.pose * poseFromXyzRpy(binXyz, rpy);
  return o;
}

TEST(VirtualGrasping, FlatPartIsGraspedFromAboveOnItsCrown) {
  const auto c = hatCell();
  auto g = configured(c);
  GraspRequest request;
  request.objects = {part(4, {0, 0, 0.0}, {0, 0, 0.3}, c)};
  auto grasps = g.computeGrasps(request, {});
  ASSERT_TRUE(grasps);
  // The calm-wrist grasp first, then the three other quarter turns (the bin centre needs no lean).
  ASSERT_EQ(grasps->size(), 4u) << (g.rejections().empty() ? "" : g.rejections()[0]);
  for (const auto& variant : *grasps) {
    EXPECT_EQ(variant.graspPointIndex, 0);
    EXPECT_TRUE(variant.tcpPose.translation().isApprox(Eigen::Vector3d(1.0, 0, 0.425), 1e-9));
    EXPECT_LT(variant.score, grasps->front().score + 1e-12);
  }
  EXPECT_NEAR((*grasps)[3].tcpPose.linear().col(0).x(), -1.0, 1e-9);  // the half turn
  const auto& grasp = grasps->front();
  EXPECT_EQ(grasp.objectId, 4);
  EXPECT_EQ(grasp.graspPointIndex, 0);
  EXPECT_TRUE(grasp.tcpPose.translation().isApprox(Eigen::Vector3d(1.0, 0, 0.425), 1e-9));
  EXPECT_NEAR(grasp.tcpPose.linear().col(2).z(), -1.0, 1e-9);
  // The wrist turn follows the bin's x axis.
  EXPECT_NEAR(grasp.tcpPose.linear().col(0).x(), 1.0, 1e-9);
  // The part stays where it is relative to the TCP once gripped.
  EXPECT_TRUE((grasp.tcpPose * grasp.partInTcp).isApprox(request.objects[0].pose, 1e-9));
  // The inside point faces up on a flat part: rejected for its tilt (180 deg less 34 deg tolerance).
  ASSERT_EQ(g.rejections().size(), 1u);
  EXPECT_NE(g.rejections()[0].find("grasp point 1: approach 145 deg"), std::string::npos) << g.rejections()[0];
}

TEST(VirtualGrasping, UpsideDownPartIsGraspedInside) {
  const auto c = hatCell();
  auto g = configured(c);
  GraspRequest request;
  request.objects = {part(1, {0, 0, 0.027}, {kPi, 0, 0}, c)};
  const auto grasps = *g.computeGrasps(request, {});
  ASSERT_EQ(grasps.size(), 4u);
  for (const auto& variant : grasps) EXPECT_EQ(variant.graspPointIndex, 1);
  EXPECT_NEAR(grasps[0].tcpPose.linear().col(2).z(), -1.0, 1e-9);
}

TEST(VirtualGrasping, TiltToleranceStraightensTheApproach) {
  const auto c = hatCell();
  auto g = configured(c);
  GraspRequest request;
  request.objects = {part(2, {0, 0, 0.02}, {0.5, 0, 0}, c)};  // tilted 0.5 rad < tolerance 0.6
  const auto grasps = *g.computeGrasps(request, {});
  ASSERT_FALSE(grasps.empty());
  EXPECT_NEAR(grasps[0].tcpPose.linear().col(2).z(), -1.0, 1e-9);
  // A part tilted beyond tolerance + maximum approach tilt gets no grasp at its crown.
  request.objects = {part(3, {0, 0, 0.05}, {0.6 + 50 * kPi / 180, 0, 0}, c)};
  EXPECT_TRUE(g.computeGrasps(request, {})->empty());
}

TEST(VirtualGrasping, GraspsThatWouldHitTheBinWallAreRejected) {
  const auto c = hatCell();
  auto g = configured(c, {{"max_approach_tilt", 60.0}});
  GraspRequest request;
  // A part standing on its edge against the +x wall: grasping the crown top means coming from the
  // bin centre (fine), grasping inside means a tool leaning out over the +x wall (rejected).
  request.objects = {part(5, {0.27, 0, 0.05}, {0, -1.5, 0}, c)};
  const auto grasps = *g.computeGrasps(request, {});
  ASSERT_FALSE(grasps.empty());
  for (const auto& variant : grasps) EXPECT_EQ(variant.graspPointIndex, 0);
  ASSERT_EQ(g.rejections().size(), 1u);
  EXPECT_NE(g.rejections()[0].find("grasp point 1: the tool hits the bin wall +x"), std::string::npos)
      << g.rejections()[0];
  // The same part in the middle of the bin can be grasped both ways.
  request.objects = {part(5, {0.0, 0, 0.05}, {0, -1.5, 0}, c)};
  const auto both = *g.computeGrasps(request, {});
  EXPECT_TRUE(std::any_of(both.begin(), both.end(), [](const auto& x) { return x.graspPointIndex == 0; }));
  EXPECT_TRUE(std::any_of(both.begin(), both.end(), [](const auto& x) { return x.graspPointIndex == 1; }));
  EXPECT_TRUE(g.rejections().empty());
}

TEST(VirtualGrasping, NearAWallVariantsLeanTheToolTowardsTheCentre) {
  const auto c = hatCell();
  auto g = configured(c);
  GraspRequest request;
  request.objects = {part(7, {0.2, 0, 0.0}, {0, 0, 0}, c)};  // flat, 10 cm from the +x wall
  const auto grasps = *g.computeGrasps(request, {});
  ASSERT_EQ(grasps.size(), 12u);  // 3 leans x 4 wrist turns
  EXPECT_NEAR(grasps[0].tcpPose.linear().col(2).z(), -1.0, 1e-9);
  // The leaned variants' tool body (along -approach) points back towards the bin centre (-x).
  const Eigen::Vector3d toolAxis = -grasps[4].tcpPose.linear().col(2);
  EXPECT_LT(toolAxis.x(), -0.15);
  EXPECT_NEAR(std::acos(-grasps[8].tcpPose.linear().col(2).z()), 0.4, 1e-9);
  for (const auto& variant : grasps) {
    EXPECT_TRUE(variant.tcpPose.translation().isApprox(grasps[0].tcpPose.translation(), 1e-12));
    EXPECT_TRUE((variant.tcpPose * variant.partInTcp).isApprox(request.objects[0].pose, 1e-9));
  }
}

TEST(VirtualGrasping, GraspsThatPlungeIntoANeighbourAreRejected) {
  const auto c = hatCell();
  auto g = configured(c);
  Frame frame;  // camera at the world origin, cloud given in the world frame
  // A neighbouring part's points 5 cm above the crown, right in the tool's path.
  for (int i = 0; i < 400; ++i)
    frame.cloud.points.emplace_back(1.0f + 0.0005f * (i % 20), 0.0005f * (i / 20), 0.475f);
  frame.cloud.width = frame.cloud.points.size();
  frame.cloud.height = 1;
  GraspRequest request;
  request.frame = &frame;
  request.objects = {part(6, {0, 0, 0.0}, {0, 0, 0}, c)};
  EXPECT_TRUE(g.computeGrasps(request, {})->empty());
  EXPECT_NE(g.rejections()[0].find("plunge into a neighbouring part"), std::string::npos);
  // Points on the part's own crown (the contact zone) do not count.
  for (auto& p : frame.cloud.points) p.z() = 0.4255f;
  EXPECT_FALSE(g.computeGrasps(request, {})->empty());
}

TEST(VirtualGrasping, AToolAlongTheNormalFitsTheCrownOfATiltedUpsideDownPart) {
  // Upside down and tilted 0.3 rad about the channel's length: straightened to the vertical, a
  // 17 mm tool clips the crown's inner walls (18 mm from the channel's axis); along the crown's
  // own normal it fits between them, and that candidate must be offered.
  const auto c = hatCell();
  auto g = configured(c, {{"tool_radius", 17.0}});
  const ObjectPose hat = part(8, {0, 0, 0.03}, {kPi + 0.3, 0, 0}, c);
  Frame frame;
  for (double x = -0.06; x <= 0.06; x += 0.002)
    for (double z = 0.0; z <= 0.023; z += 0.002)
      for (double y : {-0.018, 0.018})
        frame.cloud.points.push_back((hat.pose * Eigen::Vector3d(x, y, z)).cast<float>());
  frame.cloud.width = frame.cloud.points.size();
  frame.cloud.height = 1;
  GraspRequest request;
  request.frame = &frame;
  request.objects = {hat};
  const auto grasps = *g.computeGrasps(request, {});
  ASSERT_FALSE(grasps.empty()) << (g.rejections().empty() ? "" : g.rejections()[0]);
  const Eigen::Vector3d normal = (hat.pose * c.part.graspPoints[1].pose).linear().col(2);
  const Eigen::Vector3d down = -c.bin.pose.linear().col(2);
  bool alongNormal = false;
  for (const auto& variant : grasps) {
    EXPECT_EQ(variant.graspPointIndex, 1);
    const Eigen::Vector3d approach = variant.tcpPose.linear().col(2);
    EXPECT_LT(approach.dot(down), std::cos(0.05)) << "a vertical tool clips the crown's walls";
    alongNormal = alongNormal || approach.dot(normal) > 1 - 1e-9;
  }
  EXPECT_TRUE(alongNormal);
}

TEST(VirtualGrasping, OrderFollowsTheStrategyAndSkipsAvoidedParts) {
  const auto c = hatCell();
  GraspRequest request;
  request.objects = {part(0, {0.2, 0.1, 0.0}, {0, 0, 0}, c), part(1, {0, 0, 0.1}, {0, 0, 0}, c),
                     part(2, {0.02, 0.0, 0.05}, {0, 0, 0}, c)};
  request.objects[0].score = 0.99;
  auto highest = configured(c);
  auto grasps = *highest.computeGrasps(request, {});
  // Every variant of a part comes before the next part's grasps.
  EXPECT_EQ(objectOrder(grasps), (std::vector<std::int64_t>{1, 2, 0}));
  for (std::size_t i = 1; i < grasps.size(); ++i)
    if (grasps[i].objectId != grasps[i - 1].objectId)
      EXPECT_EQ(std::count_if(grasps.begin() + static_cast<long>(i), grasps.end(),
                              [&](const auto& x) { return x.objectId == grasps[i - 1].objectId; }),
                0);
  auto best = configured(c, {{"strategy", "best_score"}});
  EXPECT_EQ(best.computeGrasps(request, {})->front().objectId, 0);
  auto centre = configured(c, {{"strategy", "closest_to_center"}});
  EXPECT_EQ(centre.computeGrasps(request, {})->front().objectId, 1);
  request.avoidObjectIds = {1};
  grasps = *highest.computeGrasps(request, {});
  EXPECT_EQ(objectOrder(grasps), (std::vector<std::int64_t>{2, 0}));
}

TEST(VirtualGrasping, ConfigureNeedsGraspPoints) {
  auto c = hatCell();
  c.part.graspPoints.clear();
  plugins::GraspPointGrasping g;
  ServiceContext ctx;
  ctx.cell = &c;
  const auto status = g.configure(params::withDefaults(plugins::GraspPointGrasping::schema(), {}), ctx);
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::InvalidInput);
}

}  // namespace
