// PPFLocalization on scenes rendered by VirtualCapture in the demo cell: it finds a known part,
// reports nothing where the part is not, rejects bad parameters and honours its stop token.

#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "plugins/localization_common/icp.hpp"
#include "plugins/localization_common/model_cloud.hpp"
#include "plugins/localization_common/scene_cloud.hpp"
#include "plugins/localization_ppf/ppf_localization.hpp"
#include "plugins/localization_ppf/test/demo_scene.hpp"

namespace pdk::plugins::localization_ppf {
namespace {

using test::demoCell;
using test::demoContext;
using test::poseError;
using test::render;

PpfLocalization configured(nlohmann::json params = nlohmann::json::object()) {
  PpfLocalization ppf;
  const auto full = params::withDefaults(PpfLocalization::schema(), params);
  EXPECT_TRUE(params::validate(PpfLocalization::schema(), full).empty());
  const auto status = ppf.configure(full, demoContext());
  EXPECT_TRUE(status.has_value()) << (status ? "" : status.error().describe());
  return ppf;
}

TEST(PpfLocalization, FindsASinglePartWithin2MillimetresAndOneDegree) {
  const Frame frame = render(1, 3);
  ASSERT_TRUE(frame.groundTruth);
  ASSERT_EQ(frame.groundTruth->objects.size(), 1u);
  auto ppf = configured();
  auto poses = ppf.localize(frame, {});
  ASSERT_TRUE(poses.has_value()) << poses.error().describe();
  ASSERT_FALSE(poses->empty());
  const auto [dist, angle] = poseError(poses->front().pose, frame.groundTruth->objects[0].pose);
  EXPECT_LT(dist, 0.002);
  EXPECT_LT(angle, std::numbers::pi / 180.0);
  EXPECT_GT(poses->front().score, 0.5);
  EXPECT_EQ(poses->size(), 1u) << "one part gives one pose";
}

TEST(PpfLocalization, ReportsNothingWhereThePartIsNot) {
  Frame frame = render(1, 3);
  ASSERT_TRUE(frame.groundTruth);
  // Remove the part's measurements (instance mask id + 1): an empty bin remains.
  const Image& mask = frame.groundTruth->instanceMask;
  ASSERT_EQ(mask.width, frame.cloud.width);
  for (std::size_t y = 0; y < mask.height; ++y)
    for (std::size_t x = 0; x < mask.width; ++x)
      if (mask.at<std::uint16_t>(x, y) != 0) {
        frame.cloud.points[y * mask.width + x] = Eigen::Vector3f::Constant(NAN);
        if (frame.cloud.hasNormals())
          frame.cloud.normals[y * mask.width + x] = Eigen::Vector3f::Constant(NAN);
      }
  auto ppf = configured();
  auto poses = ppf.localize(frame, {});
  ASSERT_TRUE(poses.has_value()) << poses.error().describe();
  EXPECT_TRUE(poses->empty()) << poses->size() << " poses in an empty bin";
}

TEST(PpfLocalization, FindsPartsOfANoisyPileWithoutFalsePoses) {
  const Frame frame = render(12, 5, 2e-4);
  ASSERT_TRUE(frame.groundTruth);
  auto ppf = configured();
  auto poses = ppf.localize(frame, {});
  ASSERT_TRUE(poses.has_value()) << poses.error().describe();
  int correct = 0;
  for (const auto& p : *poses) {
    bool matched = false;
    for (const auto& t : frame.groundTruth->objects) {
      const auto [dist, angle] = poseError(p.pose, t.pose);
      if (dist < 0.01 && angle < 5 * std::numbers::pi / 180.0) matched = true;
    }
    EXPECT_TRUE(matched) << "a pose where no part is, score " << p.score;
    correct += matched;
  }
  EXPECT_GE(correct, 3);
}

// The fine ICP of PPFLocalization's refinement, started 2 mm / 2 deg from each visible part of a
// noisy pile, stays on that part: in clutter it once jumped whole part lengths off.
TEST(PpfRefinement, FineIcpFromNearEachPartOfANoisyPileStaysOnIt) {
  namespace lc = localization_common;
  const Frame frame = render(40, 17, 2e-4);
  ASSERT_TRUE(frame.groundTruth);
  auto surface = lc::loadModelSurface(test::kDemo / demoCell().part.mesh, demoCell().part.meshScale);
  ASSERT_TRUE(surface.has_value());
  const auto model = lc::sampleModel(*surface, 0.003, demoCell().part.symmetry).value();
  lc::SceneOptions so;
  so.normalRadius = 0.005;
  const auto scene = lc::prepareScene(frame, so, {}).value();
  const lc::PointGrid grid(scene.fine.points, 0.008f);
  lc::IcpOptions icp{10, 0.004, 0.002, 0.6};
  const Pose cameraFromWorld = frame.worldFromCamera.inverse();
  int tried = 0;
  for (const auto& part : frame.groundTruth->objects) {
    if (part.visibleFraction < 0.5) continue;
    const Pose truth = cameraFromWorld * part.pose;
    Pose start = truth;
    start.translation() += Eigen::Vector3d(0.0015, -0.001, 0.001);
    start.linear() = start.linear() * Eigen::AngleAxisd(0.035, Eigen::Vector3d(1, 1, 0).normalized());
    for (const double weight : {0.3, 0.0}) {
      icp.pointWeight = weight;
      const Pose fit = lc::refineIcp(model, start, scene.fine, grid, icp).pose;
      EXPECT_LT((fit.translation() - truth.translation()).norm(), 0.01)
          << "part at " << truth.translation().transpose() << ", point weight " << weight;
    }
    ++tried;
  }
  EXPECT_GE(tried, 10);
}

TEST(PpfLocalization, SchemaRejectsBadParameters) {
  const auto schema = PpfLocalization::schema();
  EXPECT_FALSE(params::validate(schema, {{"sampling_distance", 0.0}}).empty());
  EXPECT_FALSE(params::validate(schema, {{"sampling_factor", 150.0}}).empty());
  EXPECT_FALSE(params::validate(schema, {{"min_support", -0.1}}).empty());
  EXPECT_FALSE(params::validate(schema, {{"icp_iterations", "many"}}).empty());
  EXPECT_FALSE(params::validate(schema, {{"no_such_parameter", 1}}).empty());
  EXPECT_TRUE(params::validate(schema, {{"sampling_factor", 50.0}}).empty());
}

TEST(PpfLocalization, RejectsEmptyAndInconsistentClouds) {
  auto ppf = configured();
  Frame empty;
  auto r = ppf.localize(empty, {});
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::InvalidInput);
  Frame bad;
  bad.cloud.width = 4;
  bad.cloud.height = 4;
  bad.cloud.points.assign(3, Eigen::Vector3f::Zero());
  r = ppf.localize(bad, {});
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::InvalidInput);
  Frame nan;
  nan.cloud.width = 2;
  nan.cloud.height = 1;
  nan.cloud.points.assign(2, Eigen::Vector3f::Constant(NAN));
  r = ppf.localize(nan, {});
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::InvalidInput);
}

TEST(PpfLocalization, NeedsAPartModel) {
  PpfLocalization ppf;
  cell::Cell cell = demoCell();
  cell.part.mesh = "models/part/missing.stl";
  ServiceContext context = demoContext();
  context.cell = &cell;
  const auto status =
      ppf.configure(params::withDefaults(PpfLocalization::schema(), nlohmann::json::object()),
                    context);
  ASSERT_FALSE(status.has_value());
  EXPECT_EQ(status.error().code, ErrorCode::NotFound);
}

TEST(PpfLocalization, HonoursTheStopToken) {
  const Frame frame = render(1, 3);
  auto ppf = configured();
  std::stop_source stop;
  stop.request_stop();
  auto r = ppf.localize(frame, stop.get_token());
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::Aborted);
}

}  // namespace
}  // namespace pdk::plugins::localization_ppf
