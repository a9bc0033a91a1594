// EdgeMatchingLocalization on ray-traced frames of the demo camera over a thin test plate
// (test/data/plate_150x80x3.stl, made by make_plate.py): flat and tilted plates are found within
// 2 mm / 1 degree, scenes without the plate give no pose, a plate with something above it ranks
// below a free one, bad parameters and frames give typed errors.

#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/cell/cell_json.hpp"
#include "plugins/capture_virtual/bin_geometry.hpp"
#include "plugins/capture_virtual/mesh_loader.hpp"
#include "plugins/capture_virtual/structured_light_renderer.hpp"
#include "plugins/localization_edge/edge_localization.hpp"

namespace pdk::plugins::localization_edge {
namespace {

namespace cv = capture_virtual;

constexpr double kDeg = std::numbers::pi / 180;
const std::filesystem::path kData = PDK_EDGE_TEST_DATA;

/// The demo cell with the plate as its part.
cell::Cell plateCell() {
  std::ifstream in(std::filesystem::path(PDK_SOURCE_DIR) / "resources/cells/demo/cell.json");
  auto json = nlohmann::json::parse(in);
  json["part"]["grasp_points"] = nlohmann::json::array();  // localizers do not use them
  auto c = cell::cellFromJson(json);
  EXPECT_TRUE(c.has_value()) << c.error().describe();
  cell::Cell cell = c.value_or(cell::Cell{});
  cell.part.mesh = "plate_150x80x3.stl";
  cell.part.meshScale = 0.001;
  cell.part.symmetry.discreteOrder = 2;
  return cell;
}

Frame render(const cell::Cell& cell, const std::vector<Pose>& plates,
             const std::vector<cv::TriangleMesh>& obstacles = {}, double scale = 0.5) {
  auto mesh = cv::loadMesh(kData / cell.part.mesh, cell.part.meshScale, "part");
  EXPECT_TRUE(mesh.has_value());
  std::vector<cv::TriangleMesh> statics{cv::binMesh(cell.bin)};
  statics.insert(statics.end(), obstacles.begin(), obstacles.end());
  auto renderer = cv::StructuredLightRenderer::create(*mesh, statics);
  EXPECT_TRUE(renderer.has_value());
  Frame frame;
  frame.intrinsics = cv::scaleIntrinsics(cell.camera.intrinsics, scale);
  frame.worldFromCamera = cell.camera.worldFromCamera;
  std::vector<cv::RenderedPart> drawn;
  for (std::size_t i = 0; i < plates.size(); ++i) drawn.push_back({std::int64_t(i), plates[i]});
  cv::RenderSettings settings;
  settings.computeFractions = false;
  auto out = (*renderer)->render(frame.intrinsics, frame.worldFromCamera, drawn, settings, {});
  EXPECT_TRUE(out.has_value());
  frame.cloud = std::move(out->cloud);
  frame.gray = std::move(out->gray);
  return frame;
}

/// A plate lying on the bin floor at (x, y) of the bin frame, turned by `yaw`.
Pose flat(const cell::Cell& cell, double x, double y, double yaw) {
  return cell.bin.pose * Eigen::Translation3d(x, y, 0.0015) *
         Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
}

std::unique_ptr<EdgeMatchingLocalization> configured(const cell::Cell& cell,
                                                     const nlohmann::json& params = nlohmann::json::object()) {
  const auto schema = EdgeMatchingLocalization::schema();
  EXPECT_TRUE(params::validate(schema, params).empty());
  auto service = std::make_unique<EdgeMatchingLocalization>();
  ServiceContext context;
  context.cell = &cell;
  context.dataDir = kData;
  const auto status = service->configure(params::withDefaults(schema, params), context);
  EXPECT_TRUE(status.has_value()) << status.error().describe();
  return service;
}

/// Position and angle error to the nearest of the plate's four equivalent poses (it is
/// symmetric about all three of its axes: a half turn about any of them).
std::pair<double, double> plateError(const Pose& found, const Pose& truth) {
  double angle = 1e9;
  for (const Eigen::Matrix3d s :
       {Eigen::Matrix3d(Eigen::Matrix3d::Identity()),
        Eigen::Matrix3d(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX())),
        Eigen::Matrix3d(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY())),
        Eigen::Matrix3d(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()))}) {
    const Eigen::Matrix3d d = (truth.linear() * s).transpose() * found.linear();
    angle = std::min(angle, Eigen::AngleAxisd(d).angle());
  }
  return {(found.translation() - truth.translation()).norm(), angle};
}

void expectFound(const std::vector<ObjectPose>& poses, const Pose& truth) {
  double best = 1e9, bestAngle = 1e9;
  for (const auto& p : poses) {
    const auto [dp, da] = plateError(p.pose, truth);
    if (dp < best) best = dp, bestAngle = da;
  }
  EXPECT_LT(best, 0.002) << "position error " << best * 1e3 << " mm";
  EXPECT_LT(bestAngle, 1 * kDeg) << "angle error " << bestAngle / kDeg << " deg";
}

TEST(EdgeMatchingLocalization, FindsAFlatPlateWithin2mmAnd1Degree) {
  const cell::Cell cell = plateCell();
  const Pose truth = flat(cell, 0.06, -0.04, 0.5);
  auto poses = configured(cell)->localize(render(cell, {truth}), {});
  ASSERT_TRUE(poses.has_value()) << poses.error().describe();
  ASSERT_EQ(poses->size(), 1u);
  expectFound(*poses, truth);
  EXPECT_GT(poses->front().score, 0.5);
}

TEST(EdgeMatchingLocalization, FindsTiltedPlatesWithin2mmAnd1Degree) {
  const cell::Cell cell = plateCell();
  // Tilted about a diagonal axis, and about the long axis, clear of the floor.
  const Pose diagonal = cell.bin.pose * Eigen::Translation3d(-0.13, 0.06, 0.04) *
                        Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(20 * kDeg, Eigen::Vector3d(1, 1, 0).normalized());
  const Pose sideways = cell.bin.pose * Eigen::Translation3d(0.12, -0.05, 0.03) *
                        Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(25 * kDeg, Eigen::Vector3d::UnitX());
  auto poses = configured(cell)->localize(render(cell, {diagonal, sideways}), {});
  ASSERT_TRUE(poses.has_value()) << poses.error().describe();
  ASSERT_EQ(poses->size(), 2u);
  expectFound(*poses, diagonal);
  expectFound(*poses, sideways);
}

TEST(EdgeMatchingLocalization, ScenesWithoutThePlateGiveNoPose) {
  const cell::Cell cell = plateCell();
  auto service = configured(cell);
  auto poses = service->localize(render(cell, {}), {});
  ASSERT_TRUE(poses.has_value()) << poses.error().describe();
  EXPECT_TRUE(poses->empty());
  // Boxes of other sizes: a block, a plate too small, and a plate too long.
  const Pose at = cell.bin.pose * Eigen::Translation3d(0.0, 0.0, 0.015);
  const std::vector<cv::TriangleMesh> others{
      cv::makeBox({0.08, 0.06, 0.03}, at),
      cv::makeBox({0.10, 0.06, 0.003}, cell.bin.pose * Eigen::Translation3d(-0.18, 0.1, 0.0015)),
      cv::makeBox({0.20, 0.08, 0.003}, cell.bin.pose * Eigen::Translation3d(0.15, -0.1, 0.0015))};
  poses = service->localize(render(cell, {}, others), {});
  ASSERT_TRUE(poses.has_value()) << poses.error().describe();
  EXPECT_TRUE(poses->empty()) << poses->size() << " false poses";
}

TEST(EdgeMatchingLocalization, PlateWithSomethingAboveItRanksLower) {
  const cell::Cell cell = plateCell();
  const Pose free = flat(cell, -0.15, 0.0, 0.0);
  const Pose covered = flat(cell, 0.12, 0.0, 0.0);
  // A bar hanging 30 mm above the covered plate's long side, just outside its outline.
  const cv::TriangleMesh bar = cv::makeBox(
      {0.16, 0.02, 0.01}, cell.bin.pose * Eigen::Translation3d(0.12, 0.04 + 0.012 + 0.01, 0.035));
  auto poses = configured(cell)->localize(render(cell, {free, covered}, {bar}), {});
  ASSERT_TRUE(poses.has_value()) << poses.error().describe();
  ASSERT_EQ(poses->size(), 2u);
  expectFound({poses->front()}, free);
  expectFound({poses->back()}, covered);
  EXPECT_GT(poses->front().score, 1.5 * poses->back().score);
}

TEST(EdgeMatchingLocalization, SchemaRejectsBadParameters) {
  const auto schema = EdgeMatchingLocalization::schema();
  EXPECT_TRUE(params::validate(schema, nlohmann::json::object()).empty());
  EXPECT_FALSE(params::validate(schema, {{"size_tolerance", 0.0}}).empty());
  EXPECT_FALSE(params::validate(schema, {{"canny_low", -5.0}}).empty());
  EXPECT_FALSE(params::validate(schema, {{"min_plane_fraction", 1.5}}).empty());
  EXPECT_FALSE(params::validate(schema, {{"max_poses", "all"}}).empty());
  EXPECT_FALSE(params::validate(schema, {{"canny", 3.0}}).empty());

  const cell::Cell cell = plateCell();
  ServiceContext context;
  context.cell = &cell;
  context.dataDir = kData;
  const nlohmann::json swapped{{"canny_low", 100.0}, {"canny_high", 50.0}};
  EdgeMatchingLocalization service;
  auto status = service.configure(params::withDefaults(schema, swapped), context);
  ASSERT_FALSE(status.has_value());
  EXPECT_EQ(status.error().code, ErrorCode::InvalidParameter);

  // The demo's hat part is no plate: a clear error names the other localizers.
  cell::Cell hat = plateCell();
  hat.part.mesh = "models/part/hat_part.stl";
  context.cell = &hat;
  context.dataDir = std::filesystem::path(PDK_SOURCE_DIR) / "resources/cells/demo";
  status = service.configure(params::withDefaults(schema, nlohmann::json::object()), context);
  ASSERT_FALSE(status.has_value());
  EXPECT_EQ(status.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(status.error().message.find("not a thin plate"), std::string::npos);
}

TEST(EdgeMatchingLocalization, MissingImageOrUnorganizedCloudGivesTypedErrors) {
  const cell::Cell cell = plateCell();
  auto service = configured(cell);
  Frame frame = render(cell, {flat(cell, 0, 0, 0)});

  Frame noGray = frame;
  noGray.gray = Image{};
  auto r = service->localize(noGray, {});
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(r.error().message.find("grey image"), std::string::npos);

  Frame flatCloud = frame;
  flatCloud.cloud.width = flatCloud.cloud.points.size();
  flatCloud.cloud.height = 1;
  r = service->localize(flatCloud, {});
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(r.error().message.find("organized"), std::string::npos);

  r = service->localize(Frame{}, {});
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::InvalidInput);

  std::stop_source stop;
  stop.request_stop();
  r = service->localize(frame, stop.get_token());
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::Aborted);
}

}  // namespace
}  // namespace pdk::plugins::localization_edge
