#include <gtest/gtest.h>

#include <random>

#include "engine/perception/bin_floor.hpp"

using namespace pdk;

namespace {

/// The demo's bin (0.6 x 0.4 x 0.25 m, floor centre at 1.05, 0, 0.4) seen by a camera 1.35 m
/// above its floor looking down, as an unorganized cloud sampled on a 1 mm grid.
struct SyntheticBin {
  cell::Bin bin;
  Frame frame;
  std::mt19937 random{7};

  SyntheticBin() {
    bin.pose = Pose(Eigen::Translation3d(1.05, 0, 0.4));
    frame.worldFromCamera =
        Eigen::Translation3d(1.05, 0, 1.75) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  }
  /// Adds the floor at `offset` m above the nominal one, tilted by `slopeX`, with depth noise
  /// `sigma`, except where `hole` says a part covers it.
  template <class Hole>
  void addFloor(double offset, double slopeX, double sigma, Hole hole) {
    std::normal_distribution<double> noise(0, sigma);
    for (double x = -0.3; x <= 0.3; x += 0.001)
      for (double y = -0.2; y <= 0.2; y += 0.001)
        if (!hole(x, y)) add(x, y, offset + slopeX * x + noise(random));
  }
  /// Adds a flat patch (top of a part) of `size` m at height `z` above the nominal floor.
  void addPatch(double cx, double cy, double size, double z, double sigma) {
    std::normal_distribution<double> noise(0, sigma);
    for (double x = cx - size / 2; x <= cx + size / 2; x += 0.001)
      for (double y = cy - size / 2; y <= cy + size / 2; y += 0.001) add(x, y, z + noise(random));
  }
  void add(double x, double y, double z) {
    const Eigen::Vector3d world = bin.pose * Eigen::Vector3d(x, y, z);
    frame.cloud.points.push_back((frame.worldFromCamera.inverse() * world).cast<float>());
  }
  void finish() {
    frame.cloud.width = frame.cloud.points.size();
    frame.cloud.height = 1;
  }
};

auto nothing = [](double, double) { return false; };

}  // namespace

TEST(BinOccupancy, AShiftedFloorIsMeasuredAndThePartOnItSeen) {
  SyntheticBin s;
  auto underPart = [](double x, double y) { return std::abs(x) < 0.06 && std::abs(y) < 0.04; };
  s.addFloor(0.003, 0.0, 0.0004, underPart);  // the floor 3 mm higher than the cell says
  s.addPatch(0, 0, 0.08, 0.028, 0.0004);
  s.finish();
  const auto occupancy = perception::measureBinOccupancy(s.frame, s.bin);
  ASSERT_TRUE(occupancy.floor.measured);
  EXPECT_NEAR(occupancy.floor.offset, 0.003, 1e-4);
  EXPECT_NEAR(occupancy.floor.sigma, 0.0004, 0.00006);
  EXPECT_NEAR(occupancy.threshold, occupancy.floor.offset + 4 * occupancy.floor.sigma, 1e-9);
  EXPECT_TRUE(occupancy.occupied);
  EXPECT_NEAR(occupancy.raisedArea, 0.0064, 0.001);  // the 80 x 80 mm top
}

TEST(BinOccupancy, AFloorHiddenByPartsFallsBackToTheNominalFloor) {
  SyntheticBin s;
  s.addPatch(0, 0, 0.3, 0.05, 0.0004);  // only a raised surface, no floor in the band
  s.finish();
  const auto occupancy = perception::measureBinOccupancy(s.frame, s.bin);
  EXPECT_TRUE(occupancy.occupied);
  EXPECT_FALSE(occupancy.floor.measured);
  EXPECT_DOUBLE_EQ(occupancy.threshold, perception::OccupancyOptions{}.cut.fallback);
  EXPECT_NE(occupancy.describe().find("too little of the floor is visible"), std::string::npos);
}

TEST(BinOccupancy, NoiseAloneIsAnEmptyBin) {
  SyntheticBin s;
  s.addFloor(0.0, 0.0, 0.0004, nothing);
  s.finish();
  const auto occupancy = perception::measureBinOccupancy(s.frame, s.bin);
  EXPECT_TRUE(occupancy.measured);
  EXPECT_FALSE(occupancy.occupied) << occupancy.describe();
  EXPECT_LT(occupancy.raisedArea, 1e-4);
}

TEST(BinOccupancy, AThinPlateLyingOnTheFloorIsSeen) {
  SyntheticBin s;
  auto underPlate = [](double x, double y) { return std::abs(x - 0.1) < 0.02 && std::abs(y) < 0.02; };
  s.addFloor(0.0, 0.0, 0.0003, underPlate);
  s.addPatch(0.1, 0, 0.04, 0.002, 0.0003);  // a 2 mm sheet, 40 x 40 mm
  s.finish();
  const auto occupancy = perception::measureBinOccupancy(s.frame, s.bin);
  EXPECT_TRUE(occupancy.occupied) << occupancy.describe();
  EXPECT_NEAR(occupancy.raisedArea, 0.0016, 0.0004);
  EXPECT_NE(occupancy.describe().find("cm2 of surface stands higher than"), std::string::npos);
}

TEST(BinOccupancy, PointsOutsideTheBinDoNotCount) {
  SyntheticBin s;
  s.addFloor(0.0, 0.0, 0.0003, nothing);
  for (double x = 0.35; x < 0.45; x += 0.001)  // a box on the table beside the bin
    for (double y = -0.05; y < 0.05; y += 0.001) s.add(x, y, 0.1);
  s.finish();
  EXPECT_FALSE(perception::measureBinOccupancy(s.frame, s.bin).occupied);
}

TEST(BinOccupancy, ACellWithoutABinMeasuresNothing) {
  SyntheticBin s;
  s.addPatch(0, 0, 0.1, 0.05, 0.0);
  s.finish();
  cell::Bin none;
  none.innerSize.setZero();
  EXPECT_FALSE(perception::measureBinOccupancy(s.frame, none).measured);
}
