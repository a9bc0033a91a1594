// The floor estimate: on a synthetic frame of a known floor (offset from the nominal plane, depth
// noise) with parts lying on it, it recovers offset and noise; too little floor is "not measured".

#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "engine/perception/floor_estimate.hpp"

namespace pdk::perception {
namespace {

// The demo cell's bin and camera: 600 x 400 mm floor at z 0.4 m, camera 1.35 m above it.
cell::Bin demoBin() {
  cell::Bin bin;
  bin.pose = Pose::Identity();
  bin.pose.translation() = Eigen::Vector3d(1.05, 0, 0.4);
  bin.innerSize = Eigen::Vector3d(0.6, 0.4, 0.25);
  return bin;
}

Pose demoCamera() {
  Pose worldFromCamera = Pose::Identity();
  worldFromCamera.translation() = Eigen::Vector3d(1.05, 0, 1.75);
  worldFromCamera.linear() =
      Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return worldFromCamera;
}

/// A cloud (camera frame) of the bin floor on a 1 mm grid at `offset` above the nominal floor
/// with normal depth noise `sigma`; where `covered(x, y)` (bin coordinates) a part lies on the
/// floor instead, its face `cover` above it (2 mm: a flange; same noise), plus points of taller
/// parts and the walls that the band must ignore.
template <class Covered>
PointCloud floorCloud(double offset, double sigma, Covered covered, double cover = 0.002,
                      std::uint32_t seed = 7) {
  const cell::Bin bin = demoBin();
  const Pose cameraFromBin = demoCamera().inverse() * bin.pose;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  PointCloud cloud;
  auto add = [&](double x, double y, double z) {
    cloud.points.push_back((cameraFromBin * Eigen::Vector3d(x, y, z)).cast<float>());
  };
  for (double x = -0.3; x <= 0.3; x += 0.001)
    for (double y = -0.2; y <= 0.2; y += 0.001) {
      const double h = covered(x, y) ? offset + cover : offset;
      add(x, y, h + noise(rng));
      if (covered(x, y) && std::abs(x) < 0.05) add(x, y, 0.025 + noise(rng));  // a part's top
    }
  for (double z = 0; z < 0.25; z += 0.001) add(0.3, 0.0, z);  // a wall
  cloud.points.push_back(Eigen::Vector3f::Constant(NAN));     // a hole
  cloud.width = cloud.points.size();
  cloud.height = 1;
  return cloud;
}

TEST(FloorEstimate, RecoversTheOffsetAndNoiseOfAFloorWithPartsOnIt) {
  // A third of the floor under flat parts: a plain median of the band would sit between the
  // floor and their faces.
  const auto cloud = floorCloud(0.0012, 0.0004, [](double x, double) { return x > 0.1; });
  const auto floor = estimateFloor(cloud, demoBin(), demoCamera());
  ASSERT_TRUE(floor.measured);
  EXPECT_NEAR(floor.offset, 0.0012, 5e-5);
  EXPECT_NEAR(floor.sigma, 0.0004, 4e-5);
  EXPECT_GT(floor.points, 20000u);
  EXPECT_NEAR(floorCutHeight(floor, {4, 0.001, 0.005}), floor.offset + 4 * floor.sigma, 1e-12);
}

TEST(FloorEstimate, FindsTheFloorUnderMorePartFaceThanFloor) {
  // 60 % covered by 2 mm faces: the floor is the lowest strong peak, not the biggest.
  const auto cloud = floorCloud(-0.0008, 0.0003, [](double x, double) { return x > -0.06; });
  const auto floor = estimateFloor(cloud, demoBin(), demoCamera());
  ASSERT_TRUE(floor.measured);
  EXPECT_NEAR(floor.offset, -0.0008, 5e-5);
  EXPECT_NEAR(floor.sigma, 0.0003, 3e-5);
}

TEST(FloorEstimate, NoiseBelowTheMinimumKeepsTheMinimumMargin) {
  const auto cloud = floorCloud(0.0, 0.0001, [](double, double) { return false; });
  const auto floor = estimateFloor(cloud, demoBin(), demoCamera());
  ASSERT_TRUE(floor.measured);
  EXPECT_NEAR(floor.sigma, 0.0001, 2e-5);
  EXPECT_NEAR(floorCutHeight(floor, {4, 0.001, 0.005}), floor.offset + 0.001, 1e-9);
}

TEST(FloorEstimate, AFullBinOrNoBinIsNotMeasured) {
  // Parts 30 mm deep everywhere but a 20 x 20 mm corner patch of floor (a few hundred points
  // at stride 2).
  const auto full = floorCloud(
      0.0, 0.0003, [](double x, double y) { return !(x < -0.26 && y < -0.16); }, 0.03);
  const auto floor = estimateFloor(full, demoBin(), demoCamera());
  EXPECT_FALSE(floor.measured);
  // Only the noise tail of faces 6.5 mm up reaches into the band: no floor peak in it.
  const auto tails = floorCloud(0.0, 0.0004, [](double, double) { return true; }, 0.0065);
  EXPECT_FALSE(estimateFloor(tails, demoBin(), demoCamera()).measured);
  EXPECT_DOUBLE_EQ(floorCutHeight(floor, {4, 0.001, 0.005}), 0.005);
  cell::Bin none;
  none.innerSize = Eigen::Vector3d::Zero();
  EXPECT_FALSE(estimateFloor(full, none, demoCamera()).measured);
}

}  // namespace
}  // namespace pdk::perception
