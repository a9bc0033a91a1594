// The shared localization library: model sampling, ROI, grid queries, ICP and verification.

#include <numbers>
#include <iostream>
#include <random>

#include <gtest/gtest.h>

#include "plugins/localization_common/icp.hpp"
#include "plugins/localization_common/model_cloud.hpp"
#include "plugins/localization_common/plausibility.hpp"
#include "plugins/localization_common/point_grid.hpp"
#include "plugins/localization_common/roi.hpp"
#include "plugins/localization_common/scene_cloud.hpp"
#include "plugins/localization_common/verification.hpp"

namespace pdk::plugins::localization_common {
namespace {

const std::filesystem::path kHat =
    std::filesystem::path(PDK_SOURCE_DIR) / "resources/cells/demo/models/part/hat_part.stl";

ModelCloud hat(double spacing) {
  auto surface = loadModelSurface(kHat, 0.001);
  EXPECT_TRUE(surface.has_value()) << (surface ? "" : surface.error().describe());
  auto model = sampleModel(*surface, spacing, cell::Symmetry{2, false});
  EXPECT_TRUE(model.has_value());
  return *model;
}

TEST(ModelCloud, SamplesTheHatEvenlyWithOutwardNormals) {
  const ModelCloud m = hat(0.004);
  // Flange corner to flange corner at least; never more than the bounding box diagonal.
  EXPECT_GE(m.diameter, std::sqrt(0.12 * 0.12 + 0.08 * 0.08) - 1e-6);
  EXPECT_LE(m.diameter, std::sqrt(0.12 * 0.12 + 0.08 * 0.08 + 0.025 * 0.025) + 1e-6);
  EXPECT_GT(m.points.size(), 300u);
  EXPECT_EQ(m.points.size(), m.normals.size());
  EXPECT_EQ(m.symmetries.size(), 2u);
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    EXPECT_NEAR(m.normals[i].norm(), 1.0f, 1e-4f);
    EXPECT_LE(m.points[i].z(), 0.0251f);
    EXPECT_GE(m.points[i].z(), -0.0001f);
  }
}

TEST(ModelCloud, RejectsMissingFilesAndBadSpacing) {
  EXPECT_EQ(loadModelSurface("/no/such/part.stl", 0.001).error().code, ErrorCode::NotFound);
  auto surface = loadModelSurface(kHat, 0.001);
  ASSERT_TRUE(surface.has_value());
  EXPECT_FALSE(sampleModel(*surface, 0.0, {}).has_value());
}

TEST(ModelCloud, SymmetricDistanceIgnoresTheSymmetry) {
  const auto sym = symmetryTransforms(cell::Symmetry{2, false});
  Pose a = Pose::Identity();
  Pose b = a * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(symmetricPoseDistance(a, b, sym).first, 0.0, 1e-9);
  EXPECT_NEAR(symmetricPoseDistance(a, b, symmetryTransforms({})).first, std::numbers::pi, 1e-9);
}

TEST(Roi, KeepsTheBinsInnerVolume) {
  cell::Bin bin;
  bin.pose = Pose::Identity();
  bin.pose.translation() = Eigen::Vector3d(1, 0, 0.4);
  Pose worldFromCamera = Pose::Identity();
  worldFromCamera.translation() = Eigen::Vector3d(1, 0, 1.75);
  worldFromCamera.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto roi = binRoi(bin, worldFromCamera, 0.005, 0.005, 0.1);
  ASSERT_TRUE(roi);
  auto cam = [&](double x, double y, double z) -> Eigen::Vector3f {
    return (worldFromCamera.inverse() * Eigen::Vector3d(x, y, z)).cast<float>();
  };
  EXPECT_TRUE(roi->contains(cam(1.0, 0.0, 0.45)));
  EXPECT_FALSE(roi->contains(cam(1.0, 0.0, 0.401)));  // floor
  EXPECT_FALSE(roi->contains(cam(1.299, 0.0, 0.45)));  // wall
  EXPECT_FALSE(roi->contains(cam(1.0, 0.0, 0.8)));  // far above the rim
  bin.innerSize = Eigen::Vector3d::Zero();
  EXPECT_FALSE(binRoi(bin, worldFromCamera, 0, 0, 0));
}

TEST(Plausibility, MeasuresHowFarAPoseReachesThroughTheBin) {
  cell::Bin bin;  // 0.6 x 0.4 x 0.25 m
  bin.pose = Pose::Identity();
  bin.pose.translation() = Eigen::Vector3d(1, 0, 0.4);
  ModelCloud box;  // a 40 x 20 x 10 mm block's corners, model origin at its bottom centre
  for (float x : {-0.02f, 0.02f})
    for (float y : {-0.01f, 0.01f})
      for (float z : {0.0f, 0.01f}) box.points.emplace_back(x, y, z);
  Pose onFloor = Pose::Identity();
  onFloor.translation() = Eigen::Vector3d(1, 0, 0.4);
  EXPECT_NEAR(binPenetration(box, onFloor, bin), 0.0, 1e-6);
  Pose sunk = onFloor;
  sunk.translation().z() -= 0.008;
  EXPECT_NEAR(binPenetration(box, sunk, bin), 0.008, 1e-5);
  Pose throughWall = onFloor;
  throughWall.translation().x() += 0.3 - 0.02 + 0.005;  // 5 mm past the +x wall
  EXPECT_NEAR(binPenetration(box, throughWall, bin), 0.005, 1e-5);
  Pose tipped = onFloor;  // standing on its end, lower half below the floor
  tipped.linear() =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_NEAR(binPenetration(box, tipped, bin), 0.02, 1e-5);
  bin.innerSize = Eigen::Vector3d::Zero();  // no bin: nothing to penetrate
  EXPECT_EQ(binPenetration(box, sunk, bin), 0.0);
}

TEST(PointGrid, FindsNeighboursAsBruteForce) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-0.1f, 0.1f);
  std::vector<Eigen::Vector3f> pts(2000);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  PointGrid grid(pts, 0.02f);
  std::vector<std::uint32_t> near;
  for (int q = 0; q < 20; ++q) {
    const Eigen::Vector3f c(u(rng), u(rng), u(rng));
    grid.radius(c, 0.03f, near);
    std::size_t brute = 0;
    std::int64_t best = -1;
    float bestD = 0.03f;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const float d = (pts[i] - c).norm();
      if (d <= 0.03f) ++brute;
      if (d <= bestD) bestD = d, best = static_cast<std::int64_t>(i);
    }
    EXPECT_EQ(near.size(), brute);
    EXPECT_EQ(grid.nearest(c, 0.03f), best);
  }
}

/// The hat's camera-facing model points at `pose` as a scene (camera at the origin).
OrientedPoints viewOf(const ModelCloud& m, const Pose& pose) {
  OrientedPoints s;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    const Eigen::Vector3f p = (pose * m.points[i].cast<double>()).cast<float>();
    const Eigen::Vector3f n = (pose.linear() * m.normals[i].cast<double>()).cast<float>();
    if (n.dot(p) < 0) {
      s.points.push_back(p);
      s.normals.push_back(n);
    }
  }
  return s;
}

// The hat is a profile extruded along model x: ICP fixes the other directions and reports x as
// the direction it cannot constrain.
TEST(Icp, ConvergesFromAFewMillimetresAndDegreesAndFindsTheExtrusionAxis) {
  const ModelCloud fine = hat(0.002), coarse = hat(0.005);
  Pose truth = Pose::Identity();
  truth.translation() = Eigen::Vector3d(0.05, -0.02, 1.2);
  truth.linear() = Eigen::AngleAxisd(std::numbers::pi * 0.9, Eigen::Vector3d(1, 0.2, 0).normalized())
                       .toRotationMatrix();
  const OrientedPoints scene = viewOf(fine, truth);
  PointGrid grid(scene.points, 0.006f);
  Pose start = truth;
  start.translation() += Eigen::Vector3d(0.003, -0.002, 0.002);
  start.linear() = start.linear() * Eigen::AngleAxisd(0.06, Eigen::Vector3d::UnitY());
  const auto r = refineIcp(coarse, start, scene, grid, {30, 0.008, 0.003, 0.6});
  const Eigen::Vector3d error = r.pose.translation() - truth.translation();
  const Eigen::Vector3d along = truth.linear().col(0);
  EXPECT_LT((error - error.dot(along) * along).norm(), 0.0005);
  EXPECT_LT(r.weakRatio, 0.05);
  EXPECT_GT(std::abs(r.weakAxis.dot(along)), 0.95);
  EXPECT_LT(rotationAngleBetween(r.pose, truth), 0.005);
}

// Pure point-to-plane ICP on a noisy view leaves the extrusion axis without constraint: the
// noise must not be amplified into a jump along it (it once threw poses 0.2 m off the part).
TEST(Icp, DoesNotMoveAlongADirectionTheSurfaceLeavesFree) {
  const ModelCloud fine = hat(0.002);
  Pose truth = Pose::Identity();
  truth.translation() = Eigen::Vector3d(-0.03, 0.04, 1.3);
  truth.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  OrientedPoints scene = viewOf(fine, truth);
  std::mt19937 rng(11);
  std::normal_distribution<float> noise(0.0f, 0.001f);
  for (auto& p : scene.points) p += Eigen::Vector3f(noise(rng), noise(rng), noise(rng));
  for (auto& n : scene.normals)
    n = (n + 100 * Eigen::Vector3f(noise(rng), noise(rng), noise(rng))).normalized();
  PointGrid grid(scene.points, 0.008f);
  IcpOptions o{10, 0.004, 0.002, 0.6};
  o.pointWeight = 0;
  const auto r = refineIcp(fine, truth, scene, grid, o);
  EXPECT_LT((r.pose.translation() - truth.translation()).norm(), 0.002);
  EXPECT_LT(rotationAngleBetween(r.pose, truth), 0.01);
}

TEST(Verification, SupportsTheTruePoseAndRejectsAShiftedOne) {
  const ModelCloud m = hat(0.003);
  Pose truth = Pose::Identity();
  truth.translation() = Eigen::Vector3d(0, 0, 1.2);
  truth.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // An organized depth view of a plane 10 mm behind the hat's crown, with the hat in front.
  Frame frame;
  frame.intrinsics = {400, 300, 500, 500, 199.5, 149.5};
  frame.cloud.width = 400;
  frame.cloud.height = 300;
  frame.cloud.points.assign(400 * 300, Eigen::Vector3f::Constant(NAN));
  std::vector<float> z(400 * 300, 1.2f + 0.035f);
  const OrientedPoints visible = viewOf(hat(0.001), truth);
  for (const auto& p : visible.points) {
    const auto uv = frame.intrinsics.project(p.cast<double>());
    const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
    if (u >= 0 && v >= 0 && u < 400 && v < 300) z[v * 400 + u] = std::min(z[v * 400 + u], p.z());
  }
  for (int v = 0; v < 300; ++v)
    for (int u = 0; u < 400; ++u)
      frame.cloud.points[v * 400 + u] =
          (frame.intrinsics.ray(u, v) * z[v * 400 + u]).cast<float>();
  const auto view = DepthView::fromFrame(frame);
  ASSERT_TRUE(view);
  const OrientedPoints scene = viewOf(m, truth);
  PointGrid grid(scene.points, 0.005f);
  const auto good = verifyPose(m, truth, view, scene, grid);
  EXPECT_GT(good.support(), 0.7);
  EXPECT_LT(good.violation(), 0.05);
  Pose shifted = truth;
  shifted.translation() += Eigen::Vector3d(0.0, 0.07, 0.0);
  const auto bad = verifyPose(m, shifted, view, scene, grid);
  EXPECT_LT(bad.support(), 0.5);
  EXPECT_GT(bad.violation(), 0.3);
  // Claimed pixels do not confirm a second pose.
  ClaimMask claims(frame.intrinsics);
  verifyPose(m, truth, view, scene, grid, {}, &claims, true);
  EXPECT_LT(verifyPose(m, truth, view, scene, grid, {}, &claims, false).support(), 0.1);
}

}  // namespace
}  // namespace pdk::plugins::localization_common
