// PPFLocalization's floor cut: a part lying flat on the bin floor keeps its lowest faces in the
// scene (the flanges of an upright hat, the channel floor of one upside down, a thin plate), so
// a lone part there is found; the floor itself is still cut. Frames are ray-traced with the
// sensor's depth noise, the parts placed by hand.

#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/cell/cell_json.hpp"
#include "plugins/localization_ppf/ppf_localization.hpp"
#include "plugins/localization_ppf/test/demo_scene.hpp"
#include "plugins/localization_ppf/test/placed_scene.hpp"

namespace pdk::plugins::localization_ppf {
namespace {

using test::demoCell;
using test::onFloor;
using test::poseError;
using test::renderPlaced;

constexpr double kDeg = std::numbers::pi / 180;
const std::filesystem::path kHatMesh = test::kDemo / "models/part/hat_part.stl";
// The thin plate of the edge-matching tests: 150 x 80 x 3 mm, centred at its origin.
const std::filesystem::path kPlateMesh =
    std::filesystem::path(PDK_SOURCE_DIR) / "plugins/localization_edge/test/data/plate_150x80x3.stl";

std::unique_ptr<PpfLocalization> configured(const cell::Cell& cell, const std::filesystem::path& dir,
                                            const nlohmann::json& params = nlohmann::json::object()) {
  auto ppf = std::make_unique<PpfLocalization>();
  ServiceContext context;
  context.cell = &cell;
  context.dataDir = dir;
  const auto status = ppf->configure(params::withDefaults(PpfLocalization::schema(), params), context);
  EXPECT_TRUE(status.has_value()) << (status ? "" : status.error().describe());
  return ppf;
}

/// The best pose's error to `truth` in the camera frame of `frame`: distance (m), angle (rad).
template <class Error>
std::pair<double, double> bestError(const std::vector<PpfLocalization::Detection>& found,
                                    const Frame& frame, const Pose& truth, Error error) {
  std::pair<double, double> best{1e9, 1e9};
  for (const auto& d : found) {
    const auto e = error(frame.worldFromCamera * d.cameraFromModel, truth);
    if (e.first < best.first) best = e;
  }
  return best;
}

struct Placement {
  double x, y, yaw;
};
const Placement kPlacements[] = {{0.04, -0.03, 0.4}, {-0.19, 0.11, 2.0}};

void expectLoneHatFound(bool upsideDown) {
  const cell::Cell& cell = demoCell();
  const auto ppf = configured(cell, test::kDemo);
  for (const auto& at : kPlacements) {
    // Upright the model's z = 0 (flange underside) is on the floor; upside down its top (z = 25 mm).
    const Pose truth = onFloor(cell, at.x, at.y, at.yaw, upsideDown ? 0.025 : 0.0, upsideDown);
    const Frame frame = renderPlaced(cell, kHatMesh, {truth});
    PpfLocalization::Stats st;
    const auto found = ppf->detect(frame, {}, &st);
    ASSERT_TRUE(found.has_value()) << found.error().describe();
    EXPECT_TRUE(st.floorMeasured);
    EXPECT_LT(st.floorCut, 0.002) << "the floor cut reaches the part's 2 mm faces";
    const auto [dist, angle] = bestError(*found, frame, truth, poseError);
    EXPECT_LT(dist, 0.003) << "part at (" << at.x << ", " << at.y << ")";
    EXPECT_LT(angle, 2 * kDeg) << "part at (" << at.x << ", " << at.y << ")";
    EXPECT_LE(found->size(), 1u) << "one part gives at most one pose";
  }
}

TEST(PpfFloorCut, FindsALoneHatLyingUprightOnTheFloor) { expectLoneHatFound(false); }

TEST(PpfFloorCut, FindsALoneHatLyingUpsideDownOnTheFloor) { expectLoneHatFound(true); }

/// The demo cell with the 3 mm plate as its part (symmetric under half turns about its axes).
cell::Cell plateCell() {
  cell::Cell cell = demoCell();
  cell.part.mesh = kPlateMesh.string();
  cell.part.meshScale = 0.001;
  cell.part.symmetry.discreteOrder = 2;
  cell.part.graspPoints.clear();
  return cell;
}

/// Distance and angle to the nearest of the plate's four equivalent poses.
std::pair<double, double> plateError(const Pose& found, const Pose& truth) {
  double angle = 1e9;
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(),
                                  Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  for (const auto& axis : axes) {
    const Eigen::Matrix3d s = axis.isZero() ? Eigen::Matrix3d::Identity()
                                            : Eigen::AngleAxisd(std::numbers::pi, axis).matrix();
    const Eigen::Matrix3d d = (truth.linear() * s).transpose() * found.linear();
    angle = std::min(angle, Eigen::AngleAxisd(d).angle());
  }
  return {(found.translation() - truth.translation()).norm(), angle};
}

TEST(PpfFloorCut, KeepsAThinPlateLyingOnTheFloorAndCutsTheFloor) {
  const cell::Cell cell = plateCell();
  const auto ppf = configured(cell, kPlateMesh.parent_path());
  const Pose truth = onFloor(cell, 0.05, 0.02, 0.3, 0.0015);
  const Frame frame = renderPlaced(cell, kPlateMesh, {truth});
  // The plate's top face in the frame: points above its footprint (2 mm inside its outline).
  const Pose plateFromCamera = truth.inverse() * frame.worldFromCamera;
  std::size_t top = 0;
  for (const auto& p : frame.cloud.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d q = plateFromCamera * p.cast<double>();
    top += std::abs(q.x()) < 0.073 && std::abs(q.y()) < 0.038 && q.z() > 0.0;
  }
  ASSERT_GT(top, 20000u);
  PpfLocalization::Stats st;
  const auto found = ppf->detect(frame, {}, &st);
  ASSERT_TRUE(found.has_value()) << found.error().describe();
  EXPECT_TRUE(st.floorMeasured);
  // The plate stays (its top is 3 mm up, the floor cut about 1.5 mm); the floor goes, but for
  // noise beyond the cut and the plate's rim.
  EXPECT_GT(st.roiPoints, top * 95 / 100) << "the plate's top face was cropped away";
  EXPECT_LT(st.roiPoints, top * 115 / 100) << "the floor was not cut";
  const auto [dist, angle] = bestError(*found, frame, truth, plateError);
  EXPECT_LT(dist, 0.003);
  EXPECT_LT(angle, 2 * kDeg);
}

TEST(PpfFloorCut, FixedCutTakesTheFloorMarginAsBefore) {
  const cell::Cell& cell = demoCell();
  const auto ppf = configured(cell, test::kDemo, {{"floor_cut", "fixed"}, {"floor_margin", 5.0}});
  const Frame frame = renderPlaced(cell, kHatMesh, {onFloor(cell, 0.0, 0.0, 0.0, 0.0)});
  PpfLocalization::Stats st;
  ASSERT_TRUE(ppf->detect(frame, {}, &st).has_value());
  EXPECT_FALSE(st.floorMeasured);
  EXPECT_DOUBLE_EQ(st.floorCut, 0.005);
}

}  // namespace
}  // namespace pdk::plugins::localization_ppf
