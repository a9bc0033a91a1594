// LCCPLocalization on synthetic frames rendered by the virtual camera's ray tracer: a known hat
// part is found within 2 mm / 1 degree, an empty bin or a bin with a box gives no pose, bad
// parameters are rejected by the schema, bad input gives typed errors.

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/cell/cell_json.hpp"
#include "plugins/capture_virtual/bin_geometry.hpp"
#include "plugins/capture_virtual/mesh_loader.hpp"
#include "plugins/capture_virtual/structured_light_renderer.hpp"
#include "plugins/localization_lccp/lccp_localization.hpp"
#include "plugins/localization_common/model_cloud.hpp"

namespace pdk::plugins::localization_lccp {
namespace {

namespace cv = capture_virtual;

std::filesystem::path demoDir() {
  return std::filesystem::path(PDK_SOURCE_DIR) / "resources" / "cells" / "demo";
}

cell::Cell demoCell() {
  std::ifstream in(demoDir() / "cell.json");
  auto json = nlohmann::json::parse(in);
  json["part"]["grasp_points"] = nlohmann::json::array();  // localizers do not use them
  auto c = cell::cellFromJson(json);
  EXPECT_TRUE(c.has_value()) << c.error().describe();
  return c.value_or(cell::Cell{});
}

/// A frame of the demo camera (half resolution, exact depth) over the bin with `parts` and
/// extra static `obstacles` (world frame).
Frame render(const cell::Cell& cell, const std::vector<Pose>& parts,
             const std::vector<cv::TriangleMesh>& obstacles = {}) {
  auto mesh = cv::loadMesh(demoDir() / cell.part.mesh, cell.part.meshScale, "part");
  EXPECT_TRUE(mesh.has_value());
  std::vector<cv::TriangleMesh> statics{cv::binMesh(cell.bin)};
  statics.insert(statics.end(), obstacles.begin(), obstacles.end());
  auto renderer = cv::StructuredLightRenderer::create(*mesh, statics);
  EXPECT_TRUE(renderer.has_value());
  Frame frame;
  frame.intrinsics = cv::scaleIntrinsics(cell.camera.intrinsics, 0.5);
  frame.worldFromCamera = cell.camera.worldFromCamera;
  std::vector<cv::RenderedPart> drawn;
  for (std::size_t i = 0; i < parts.size(); ++i) drawn.push_back({std::int64_t(i), parts[i]});
  cv::RenderSettings settings;
  settings.grayNoise = 0;
  settings.computeFractions = false;
  auto out = (*renderer)->render(frame.intrinsics, frame.worldFromCamera, drawn, settings, {});
  EXPECT_TRUE(out.has_value());
  frame.cloud = std::move(out->cloud);
  frame.gray = std::move(out->gray);
  frame.depth = std::move(out->depth);
  return frame;
}

/// A hat lying on the bin floor at (x, y) in the bin frame, turned by `yaw` (rad).
Pose onFloor(const cell::Cell& cell, double x, double y, double yaw) {
  return cell.bin.pose * Eigen::Translation3d(x, y, 0) *
         Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
}

std::unique_ptr<LccpLocalization> configured(const cell::Cell& cell,
                                             const nlohmann::json& params = nlohmann::json::object()) {
  const auto schema = LccpLocalization::schema();
  EXPECT_TRUE(params::validate(schema, params).empty());
  auto service = std::make_unique<LccpLocalization>();
  ServiceContext context;
  context.cell = &cell;
  context.dataDir = demoDir();
  if (std::getenv("PDK_TEST_VERBOSE"))
    context.log = [](LogLevel, const std::string& line) { std::cerr << line << "\n"; };
  const auto status = service->configure(params::withDefaults(schema, params), context);
  EXPECT_TRUE(status.has_value()) << status.error().describe();
  return service;
}

/// Position (m) and angle (rad) error to the nearest symmetric equivalent of `truth`.
std::pair<double, double> poseError(const cell::Cell& cell, const Pose& found, const Pose& truth) {
  const auto [angle, distance] = localization_common::symmetricPoseDistance(
      found, truth, localization_common::symmetryTransforms(cell.part.symmetry));
  return {distance, angle};
}

constexpr double kDeg = std::numbers::pi / 180;

TEST(LccpLocalization, FindsOnePartWithin2mmAnd1Degree) {
  const cell::Cell cell = demoCell();
  const Pose truth = onFloor(cell, 0.05, -0.03, 0.6);
  auto service = configured(cell);
  auto poses = service->localize(render(cell, {truth}), {});
  ASSERT_TRUE(poses.has_value()) << poses.error().describe();
  ASSERT_EQ(poses->size(), 1u);
  const auto [dp, da] = poseError(cell, poses->front().pose, truth);
  EXPECT_LT(dp, 0.002);
  EXPECT_LT(da, 1 * kDeg);
  EXPECT_GT(poses->front().score, 0.5);
  EXPECT_LE(poses->front().score, 1.0);
}

TEST(LccpLocalization, FindsSeparatePartsAndATiltedOne) {
  const cell::Cell cell = demoCell();
  // The second part lies on its side wall against nothing: tilted about its long axis.
  const Pose tilted = cell.bin.pose * Eigen::Translation3d(-0.15, 0.08, 0.03) *
                      Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitX());
  const std::vector<Pose> truths{onFloor(cell, 0.12, -0.06, 1.9), tilted};
  auto service = configured(cell);
  auto poses = service->localize(render(cell, truths), {});
  ASSERT_TRUE(poses.has_value()) << poses.error().describe();
  ASSERT_EQ(poses->size(), 2u);
  for (const auto& truth : truths) {
    double best = 1e9, bestAngle = 1e9;
    for (const auto& p : *poses) {
      const auto [dp, da] = poseError(cell, p.pose, truth);
      if (dp < best) best = dp, bestAngle = da;
    }
    EXPECT_LT(best, 0.002);
    EXPECT_LT(bestAngle, 1 * kDeg);
  }
  EXPECT_GE((*poses)[0].score, (*poses)[1].score);
}

TEST(LccpLocalization, EmptyBinGivesNoPose) {
  const cell::Cell cell = demoCell();
  auto poses = configured(cell)->localize(render(cell, {}), {});
  ASSERT_TRUE(poses.has_value()) << poses.error().describe();
  EXPECT_TRUE(poses->empty());
}

TEST(LccpLocalization, OtherObjectsGiveNoPose) {
  const cell::Cell cell = demoCell();
  // A box and a flat slab about the part's size: neither is the hat.
  const Pose box = cell.bin.pose * Eigen::Translation3d(0.05, 0.0, 0.015) *
                   Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ());
  const Pose slab = cell.bin.pose * Eigen::Translation3d(-0.15, -0.1, 0.01);
  auto poses = configured(cell)->localize(
      render(cell, {}, {cv::makeBox({0.08, 0.06, 0.03}, box), cv::makeBox({0.12, 0.08, 0.02}, slab)}),
      {});
  ASSERT_TRUE(poses.has_value()) << poses.error().describe();
  EXPECT_TRUE(poses->empty()) << poses->size() << " false poses, best score "
                              << poses->front().score;
}

TEST(LccpLocalization, SchemaRejectsBadParameters) {
  const auto schema = LccpLocalization::schema();
  EXPECT_TRUE(params::validate(schema, nlohmann::json::object()).empty());
  EXPECT_FALSE(params::validate(schema, {{"seed_resolution", 0.5}}).empty());
  EXPECT_FALSE(params::validate(schema, {{"concavity_tolerance", 120.0}}).empty());
  EXPECT_FALSE(params::validate(schema, {{"icp_iterations", 0}}).empty());
  EXPECT_FALSE(params::validate(schema, {{"fitness_threshold", -1.0}}).empty());
  EXPECT_FALSE(params::validate(schema, {{"min_segment_size", "many"}}).empty());
  EXPECT_FALSE(params::validate(schema, {{"voxel_size", 3.0}}).empty());  // unknown key
  for (const auto& d : schema)
    if (d.type == params::Type::Double && d.key.find("fraction") == std::string::npos &&
        d.key != "min_support" && d.key != "max_violation" && d.key.find("importance") == std::string::npos)
      EXPECT_FALSE(d.unit.empty()) << d.key << " has no unit";

  // Valid values each, inconsistent together: seeds must be coarser than voxels.
  const cell::Cell cell = demoCell();
  LccpLocalization service;
  ServiceContext context;
  context.cell = &cell;
  context.dataDir = demoDir();
  const nlohmann::json bad{{"voxel_resolution", 10.0}, {"seed_resolution", 12.0}};
  ASSERT_TRUE(params::validate(schema, bad).empty());
  const auto status = service.configure(params::withDefaults(schema, bad), context);
  ASSERT_FALSE(status.has_value());
  EXPECT_EQ(status.error().code, ErrorCode::InvalidParameter);
}

TEST(LccpLocalization, BadInputAndStopGiveTypedErrors) {
  const cell::Cell cell = demoCell();
  auto service = configured(cell);
  Frame empty;
  auto r = service->localize(empty, {});
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::InvalidInput);

  Frame broken = render(cell, {});
  broken.cloud.width += 1;  // width x height no longer matches the points
  r = service->localize(broken, {});
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::InvalidInput);

  std::stop_source stop;
  stop.request_stop();
  r = service->localize(render(cell, {onFloor(cell, 0, 0, 0)}), stop.get_token());
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::Aborted);

  LccpLocalization unconfigured;
  ServiceContext noCell;
  const auto status = unconfigured.configure(
      params::withDefaults(LccpLocalization::schema(), nlohmann::json::object()), noCell);
  ASSERT_FALSE(status.has_value());
  EXPECT_EQ(status.error().code, ErrorCode::InvalidInput);
}

}  // namespace
}  // namespace pdk::plugins::localization_lccp

