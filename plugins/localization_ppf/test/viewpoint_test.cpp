// PPFLocalization without a single viewpoint (a cloud merged from two views: viewpoint none) and
// the explanation it logs with every answer.

#include <numbers>

#include <gtest/gtest.h>

#include "engine/services/explanation.hpp"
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

/// A camera at `position` (world) aimed at `target`.
Pose aimedAt(const Eigen::Vector3d& position, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - position).normalized();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z).normalized();
  Pose p = Pose::Identity();
  p.linear().col(0) = x;
  p.linear().col(1) = z.cross(x);
  p.linear().col(2) = z;
  p.translation() = position;
  return p;
}

struct Logged {
  std::vector<std::string> lines;
  std::optional<nlohmann::json> explanation;
};

std::unique_ptr<PpfLocalization> configured(const nlohmann::json& params, Logged& log) {
  auto ppf = std::make_unique<PpfLocalization>();
  ServiceContext context = test::demoContext();
  context.log = [&log](LogLevel, const std::string& line) {
    log.lines.push_back(line);
    if (auto e = parseExplanationLine(line)) log.explanation = *e;
  };
  const auto status = ppf->configure(params::withDefaults(PpfLocalization::schema(), params), context);
  EXPECT_TRUE(status.has_value()) << (status ? "" : status.error().describe());
  return ppf;
}

/// `frame`'s valid points and normals in `cameraFromFrame`'s frame, appended to `out`.
void appendIn(PointCloud& out, const Frame& frame, const Pose& cameraFromFrame) {
  const bool normals = frame.cloud.hasNormals();
  for (std::size_t i = 0; i < frame.cloud.size(); ++i) {
    if (!frame.cloud.points[i].allFinite()) continue;
    out.points.push_back((cameraFromFrame * frame.cloud.points[i].cast<double>()).cast<float>());
    if (normals)
      out.normals.push_back((cameraFromFrame.linear() * frame.cloud.normals[i].cast<double>()).cast<float>());
  }
}

TEST(PpfViewpoint, FindsThePartInACloudMergedFromTwoViewsWithoutAViewpoint) {
  const cell::Cell& cell = demoCell();
  const Pose truth = onFloor(cell, 0.06, -0.04, 0.5, 0.0);
  const Frame first = renderPlaced(cell, kHatMesh, {truth});
  // The second view: 35 cm to the side and lower, aimed at the bin's centre.
  cell::Cell beside = cell;
  const Eigen::Vector3d centre = cell.bin.pose.translation();
  beside.camera.worldFromCamera =
      aimedAt(cell.camera.worldFromCamera.translation() + Eigen::Vector3d(0.35, 0.1, -0.2), centre);
  const Frame second = renderPlaced(beside, kHatMesh, {truth});
  ASSERT_FALSE(first.cloud.empty());
  ASSERT_FALSE(second.cloud.empty());

  // Merged in the first camera's frame, unorganized, with each view's own normals.
  Frame merged;
  merged.worldFromCamera = first.worldFromCamera;
  appendIn(merged.cloud, first, Pose::Identity());
  appendIn(merged.cloud, second, first.worldFromCamera.inverse() * second.worldFromCamera);
  merged.cloud.width = merged.cloud.points.size();
  merged.cloud.height = 1;

  Logged log;
  auto ppf = configured({{"viewpoint", "none"}}, log);
  PpfLocalization::Stats st;
  const auto found = ppf->detect(merged, {}, &st);
  ASSERT_TRUE(found.has_value()) << found.error().describe();
  ASSERT_FALSE(found->empty()) << "nothing found in the merged cloud";
  EXPECT_FALSE(st.depthView);
  EXPECT_FALSE(st.sensorAtOrigin);
  const auto [dist, angle] = poseError(merged.worldFromCamera * found->front().cameraFromModel, truth);
  EXPECT_LT(dist, 0.003);
  EXPECT_LT(angle, 2 * kDeg);
  EXPECT_EQ(found->size(), 1u);
}

TEST(PpfViewpoint, EveryAnswerIsExplainedInTheLog) {
  const cell::Cell& cell = demoCell();
  const Pose truth = onFloor(cell, -0.05, 0.03, 1.1, 0.0);
  const Frame frame = renderPlaced(cell, kHatMesh, {truth});
  Logged log;
  auto ppf = configured(nlohmann::json::object(), log);
  auto poses = ppf->localize(frame, {});
  ASSERT_TRUE(poses.has_value());
  ASSERT_EQ(poses->size(), 1u);
  ASSERT_TRUE(log.explanation.has_value()) << "no explanation line in the log";
  const auto& e = *log.explanation;
  EXPECT_EQ(e["reported"], 1);
  EXPECT_GT(e["stages"][0]["made"].get<int>(), 0);
  EXPECT_EQ(e["stages"].size(), 5u);
  EXPECT_TRUE(e["scene"]["free_space_test"].get<bool>());
  // The one-line summary at Info says the same, in words.
  EXPECT_TRUE(std::any_of(log.lines.begin(), log.lines.end(), [](const std::string& l) {
    return l.find("PPFLocalization: ") == 0 && l.find("1 reported") != std::string::npos;
  }));
  // Asked for the impossible, it says which check rejected the best hypothesis, and by how much.
  Logged strict;
  auto picky = configured({{"min_support", 1.0}}, strict);
  poses = picky->localize(frame, {});
  ASSERT_TRUE(poses.has_value());
  EXPECT_TRUE(poses->empty());
  ASSERT_TRUE(strict.explanation.has_value());
  EXPECT_EQ((*strict.explanation)["best_rejected"]["reason"], "support");
  EXPECT_NE((*strict.explanation)["summary"].get<std::string>().find("below min_support 1.00"),
            std::string::npos);
}

}  // namespace
}  // namespace pdk::plugins::localization_ppf
