// Piling parts into the bin with Bullet: containment, rest, determinism, re-settling.

#include <algorithm>
#include <map>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "plugins/capture_virtual/bin_physics.hpp"
#include "plugins/capture_virtual/mesh_loader.hpp"
#include "plugins/capture_virtual/pile_generator.hpp"
#include "plugins/capture_virtual/test/test_cell.hpp"
#include "plugins/capture_virtual/virtual_pile.hpp"

namespace pdk::capture_virtual {
namespace {

PartCollisionModel hatModel() {
  auto mesh = loadMesh(test::demoDir() / "models/part/hat_part.stl", 0.001, "hat");
  EXPECT_TRUE(mesh);
  auto model = buildCollisionModel(*mesh, 0.15, "auto", 0.001);
  EXPECT_TRUE(model);
  return *model;
}

struct Pile {
  std::unique_ptr<BinPhysics> physics;
  FillReport report;
};

Pile makePile(int count, std::uint64_t seed) {
  const cell::Cell cell = test::demoCell();
  Pile pile;
  pile.physics = std::make_unique<BinPhysics>(cell.bin, hatModel(), PhysicsSettings{});
  DropSettings drop;
  drop.count = count;
  std::mt19937_64 rng(seed);
  auto report = fillBin(*pile.physics, 0, drop, rng, {});
  EXPECT_TRUE(report) << report.error().describe();
  pile.report = *report;
  return pile;
}

/// Checks that the pile stays put over one more rest window (within twice the rest thresholds: a
/// settled pile still creeps a little) and that nothing moves fast.
void expectAtRest(BinPhysics& physics) {
  const PhysicsSettings& settings = physics.settings();
  std::map<std::int64_t, Pose> before;
  for (const auto id : physics.partIds()) before[id] = *physics.partPose(id);
  physics.step(settings.restSteps);
  const double window = settings.restSteps / settings.rateHz;
  for (const auto id : physics.partIds()) {
    const Pose now = *physics.partPose(id);
    EXPECT_LT((now.translation() - before[id].translation()).norm(),
              2 * settings.restLinearVelocity * window)
        << "part " << id;
    EXPECT_LT(rotationAngleBetween(now, before[id]), 2 * settings.restAngularVelocity * window)
        << "part " << id;
  }
  // Contact jitter of a resting pile stays far below falling or sliding speeds.
  const auto [linear, angular] = physics.maxVelocities();
  EXPECT_LT(linear, 5 * settings.restLinearVelocity);
  EXPECT_LT(angular, 5 * settings.restAngularVelocity);
}

void expectInsideTheBin(const BinPhysics& physics) {
  const cell::Bin& bin = physics.bin();
  for (const auto id : physics.partIds()) {
    const Pose pose = *physics.partPose(id);
    // Every corner of the part's hull is inside the inner volume (1 mm for contact tolerance).
    for (const auto& p : physics.partModel().hullPoints)
      EXPECT_TRUE(insideInnerVolume(bin, pose * p, 0.001))
          << "part " << id << " pokes out of the bin at " << (pose * p).transpose();
  }
}

TEST(BinPhysics, SettledPileLiesInsideTheBinAtRest) {
  Pile pile = makePile(13, 42);
  BinPhysics& physics = *pile.physics;
  EXPECT_TRUE(pile.report.atRest);
  EXPECT_EQ(pile.report.outside, 0);
  ASSERT_EQ(physics.partCount(), 13u);
  expectInsideTheBin(physics);
  // Resting parts do not sink into each other or the bin.
  EXPECT_LT(physics.deepestPenetration(), 0.0005);
  // A loose pile of 13 hats is far below the rim.
  EXPECT_LT(physics.pileTop() - physics.bin().pose.translation().z(), physics.bin().innerSize.z());
  expectAtRest(physics);
}

TEST(BinPhysics, FiftyPartsSettleInsideTheBin) {
  Pile pile = makePile(50, 7);
  EXPECT_TRUE(pile.report.atRest);
  EXPECT_EQ(pile.report.outside, 0);
  EXPECT_EQ(pile.report.batches, 7);  // batches of 8
  expectInsideTheBin(*pile.physics);
  EXPECT_LT(pile.physics->deepestPenetration(), 0.0005);
  expectAtRest(*pile.physics);
}

TEST(BinPhysics, SameSeedSamePosesOtherSeedOthers) {
  const Pile a = makePile(10, 3), b = makePile(10, 3), c = makePile(10, 4);
  double differ = 0;
  for (const auto id : a.physics->partIds()) {
    const Pose pa = *a.physics->partPose(id), pb = *b.physics->partPose(id);
    EXPECT_EQ(pa.matrix(), pb.matrix()) << "part " << id;
    differ = std::max(differ, (pa.translation() - c.physics->partPose(id)->translation()).norm());
  }
  EXPECT_GT(differ, 0.01);
}

TEST(BinPhysics, RemovingASupportingPartLetsThePileResettle) {
  Pile pile = makePile(13, 42);
  BinPhysics& physics = *pile.physics;
  // The part under most others: the one whose removal should move the pile.
  std::int64_t lowest = -1;
  double lowestZ = 1e9;
  for (const auto id : physics.partIds()) {
    const double z = physics.partPose(id)->translation().z();
    int above = 0;
    for (const auto other : physics.partIds()) {
      const Eigen::Vector3d d =
          physics.partPose(other)->translation() - physics.partPose(id)->translation();
      above += other != id && d.z() > 0.005 && d.head<2>().norm() < 0.08;
    }
    if (above > 0 && z < lowestZ) {
      lowestZ = z;
      lowest = id;
    }
  }
  ASSERT_GE(lowest, 0) << "no part lies under another in this pile";
  std::map<std::int64_t, Pose> before;
  for (const auto id : physics.partIds()) before[id] = *physics.partPose(id);

  physics.removePart(lowest);
  auto settled = physics.settle({});
  ASSERT_TRUE(settled);
  EXPECT_TRUE(settled->atRest);
  EXPECT_GT(settled->steps, physics.settings().restSteps);  // more than the one quiet window
  EXPECT_FALSE(physics.hasPart(lowest));
  double moved = 0;
  for (const auto id : physics.partIds())
    moved =
        std::max(moved, (physics.partPose(id)->translation() - before[id].translation()).norm());
  EXPECT_GT(moved, 0.001);
}

TEST(BinPhysics, SettleHonoursTheStopToken) {
  const cell::Cell cell = test::demoCell();
  BinPhysics physics(cell.bin, hatModel(), PhysicsSettings{});
  physics.addPart(0, Pose(Eigen::Translation3d(1.05, 0, 0.6)));
  std::stop_source stop;
  stop.request_stop();
  auto settled = physics.settle(stop.get_token());
  ASSERT_FALSE(settled);
  EXPECT_EQ(settled.error().code, ErrorCode::Aborted);
}

TEST(BinPhysics, APartDroppedOnTheFloorComesToRestOnIt) {
  const cell::Cell cell = test::demoCell();
  BinPhysics physics(cell.bin, hatModel(), PhysicsSettings{});
  Pose pose = cell.bin.pose;
  pose.translate(Eigen::Vector3d(0, 0, 0.1));
  physics.addPart(5, pose);
  auto settled = physics.settle({});
  ASSERT_TRUE(settled);
  EXPECT_TRUE(settled->atRest);
  const Pose rest = *physics.partPose(5);
  // Dropped upright: it stands on its flanges, the model origin on the floor.
  EXPECT_NEAR(rest.translation().z(), cell.bin.pose.translation().z(), 0.001);
  EXPECT_NEAR(rest.linear().col(2).z(), 1.0, 1e-3);
}

TEST(VirtualPile, AShakenBinTopplesAPartStandingOnItsEnd) {
  // A hat channel standing on its 80 x 25 mm end offers no face a vacuum cup can reach from
  // above; the bin vibrator (SimulatedCell::agitate) must knock it over, inside the bin.
  const cell::Cell cell = test::demoCell();
  auto simulation = std::make_shared<sim::SimulatedCell>();
  Pose standing = cell.bin.pose;
  standing.translate(Eigen::Vector3d(0, 0, 0.0605));  // half the 120 mm length, plus 0.5 mm
  standing.rotate(Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitY()));
  Pose flat = cell.bin.pose;  // a second part lying on its flanges away from the first
  flat.translate(Eigen::Vector3d(0.15, 0.1, 0.0005));
  simulation->setParts({{0, standing, sim::PartState::InBin}, {1, flat, sim::PartState::InBin}});
  PileSettings settings;
  settings.seed = 3;
  VirtualPile pile(cell.bin, hatModel(), {}, settings, simulation);
  ASSERT_TRUE(pile.initialize({}));           // adopts the two parts
  simulation->setParts(simulation->parts());  // a new pile version: settle it as it is
  ASSERT_TRUE(pile.update({}));
  auto upright = [&](std::int64_t id) {
    return std::abs(pile.physics().partPose(id)->linear().col(0).z());  // 1: the end is down
  };
  ASSERT_GT(upright(0), 0.95) << "the part did not stand on its end before the shake";

  // The pipeline shakes up to three times; the part must be down by then, the pile at rest.
  int shakes = 0;
  while (upright(0) > 0.5 && shakes < 3) {
    simulation->agitate(0.4);
    ++shakes;
    auto view = pile.update({});
    ASSERT_TRUE(view) << view.error().describe();
    EXPECT_TRUE(pile.lastSettle().atRest);
    EXPECT_GT(pile.lastSettle().steps, 0);
    EXPECT_FALSE(simulation->takeAgitation());  // applied once
    EXPECT_EQ(view->inBin.size(), 2u);
  }
  EXPECT_LT(upright(0), 0.5) << "still standing after " << shakes << " shakes";
  expectInsideTheBin(pile.physics());
}

}  // namespace
}  // namespace pdk::capture_virtual
