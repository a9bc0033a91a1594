// The evaluation library on hand-made cases with known answers: MSSD with and without
// symmetry, greedy matching (TP, FP, FN, ignored), and a BOP dataset round trip.

#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>
#include <unistd.h>

#include "engine/studies/evaluation.hpp"
#include "engine/io/bop_writer.hpp"

namespace pdk::studies::evaluation {
namespace {

/// A 100 x 50 x 20 mm box, 2-fold symmetric about z.
BopModel boxModel(bool symmetric) {
  BopModel m;
  for (int x : {-1, 1})
    for (int y : {-1, 1})
      for (int z : {0, 1}) m.vertices.emplace_back(0.05 * x, 0.025 * y, 0.02 * z);
  m.diameter = std::sqrt(0.1 * 0.1 + 0.05 * 0.05 + 0.02 * 0.02);
  m.symmetries.push_back(Pose::Identity());
  if (symmetric) {
    Pose s = Pose::Identity();
    s.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    m.symmetries.push_back(s);
  }
  return m;
}

Pose at(double x, double y, double z, double yaw = 0) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(x, y, z);
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

ObjectPose object(std::int64_t id, const Pose& pose, double visible, double score = 0) {
  ObjectPose o;
  o.id = id;
  o.pose = pose;
  o.visibleFraction = visible;
  o.score = score;
  return o;
}

TEST(Evaluation, MssdIsTheLargestVertexDistanceOverSymmetries) {
  const BopModel plain = boxModel(false), symmetric = boxModel(true);
  const Pose truth = at(0.2, 0.1, 0.3);
  EXPECT_NEAR(mssd(at(0.2, 0.1, 0.31), truth, plain), 0.01, 1e-9);
  const Pose flipped = at(0.2, 0.1, 0.3, std::numbers::pi);
  EXPECT_NEAR(mssd(flipped, truth, symmetric), 0.0, 1e-9);
  EXPECT_NEAR(mssd(flipped, truth, plain), 2 * std::sqrt(0.05 * 0.05 + 0.025 * 0.025), 1e-9);
}

TEST(Evaluation, CountsTruePositivesFalsePositivesAndMisses) {
  const BopModel model = boxModel(true);
  // A, B and D are detectable; C is only 30 % visible.
  const std::vector<ObjectPose> truth{object(0, at(0, 0, 0), 0.9), object(1, at(0.3, 0, 0), 0.8),
                                      object(2, at(0, 0.3, 0), 0.3),
                                      object(3, at(0.3, 0.3, 0), 0.7)};
  const std::vector<ObjectPose> detections{
      object(10, at(0.001, 0, 0), -1, 0.9),               // A: TP
      object(11, at(0.3, 0, 0, std::numbers::pi), -1, 0.8),  // B turned by its symmetry: TP
      object(12, at(0, 0.302, 0), -1, 0.7),               // C: correct but not detectable
      object(13, at(-0.5, -0.5, 0), -1, 0.6),             // nothing there: FP
      object(14, at(0.002, 0, 0), -1, 0.5),               // A again: FP
      object(15, at(0.3, 0.325, 0), -1, 0.4),             // D 25 mm off (limit 22.7 mm): FP
  };
  const FrameResult r = scoreFrame(detections, truth, model, {});
  EXPECT_EQ(r.parts, 4);
  EXPECT_EQ(r.detectable, 3);
  EXPECT_EQ(r.tp, 2);
  EXPECT_EQ(r.fp, 3);
  EXPECT_EQ(r.fn, 1);
  EXPECT_EQ(r.ignored, 1);
  EXPECT_NEAR(r.precision(), 0.4, 1e-12);
  EXPECT_NEAR(r.recall(), 2.0 / 3.0, 1e-12);
  ASSERT_EQ(r.detections.size(), 6u);
  EXPECT_EQ(r.detections[0].groundTruth, 0);
  EXPECT_EQ(r.detections[1].groundTruth, 1);
  EXPECT_EQ(r.detections[1].kind, DetectionResult::Kind::TruePositive);

  // Without the symmetry, B's turned pose is wrong.
  const FrameResult plain = scoreFrame(detections, truth, boxModel(false), {});
  EXPECT_EQ(plain.tp, 1);
  EXPECT_EQ(plain.fp, 4);
  EXPECT_EQ(plain.fn, 2);

  // A lower visibility threshold makes C detectable and its pose a TP.
  EvalOptions loose;
  loose.minVisibleFraction = 0.2;
  const FrameResult all = scoreFrame(detections, truth, model, loose);
  EXPECT_EQ(all.detectable, 4);
  EXPECT_EQ(all.tp, 3);
  EXPECT_EQ(all.ignored, 0);
}

TEST(Evaluation, MatchesInScoreOrder) {
  const BopModel model = boxModel(true);
  const std::vector<ObjectPose> truth{object(0, at(0, 0, 0), 1.0)};
  // The better-scored pose is 15 mm off, the worse one exact: the first claims the part.
  const std::vector<ObjectPose> detections{object(1, at(0, 0, 0), -1, 0.2),
                                           object(2, at(0.015, 0, 0), -1, 0.9)};
  const FrameResult r = scoreFrame(detections, truth, model, {});
  EXPECT_EQ(r.tp, 1);
  EXPECT_EQ(r.fp, 1);
  EXPECT_NEAR(r.detections[0].mssd, 0.015, 1e-9);
}

/// Reports the ground truth it is handed, and one extra pose far away.
class OracleLocalization : public Localization {
 public:
  Status configure(const nlohmann::json&, const ServiceContext&) override { return {}; }
  Result<std::vector<ObjectPose>> localize(const Frame& frame, std::stop_token) override {
    std::vector<ObjectPose> out = frame.groundTruth->objects;
    for (auto& o : out) o.score = 0.9;
    ObjectPose wrong;
    wrong.pose = frame.worldFromCamera * at(0.4, 0.4, 1.0);
    wrong.score = 0.1;
    out.push_back(wrong);
    return out;
  }
};

TEST(Evaluation, RunsALocalizerOverABopDataset) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("pdk_eval_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto model =
      io::writeBopModel(dir, std::filesystem::path(PDK_SOURCE_DIR) /
                                 "resources/cells/demo/models/part/hat_part.stl",
                        0.001, cell::Symmetry{2, false});
  ASSERT_TRUE(model.has_value()) << model.error().describe();
  auto writer = io::BopSceneWriter::open(dir, 1, "test", *model);
  ASSERT_TRUE(writer.has_value()) << writer.error().describe();
  for (int i = 0; i < 2; ++i) {
    Frame frame;
    frame.sequence = static_cast<std::uint64_t>(i);
    frame.intrinsics = {8, 6, 10.0, 10.0, 3.5, 2.5};
    frame.worldFromCamera = at(1.0, 0.0, 1.5, 0.3 * i);
    frame.worldFromCamera.linear() =
        frame.worldFromCamera.linear() *
        Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
    frame.cloud.width = 8;
    frame.cloud.height = 6;
    frame.cloud.points.assign(48, Eigen::Vector3f(0, 0, 1.2f));
    GroundTruth gt;
    gt.objects = {object(0, at(1.0, 0.0, 0.3, 0.5), 0.9), object(1, at(1.1, 0.1, 0.3), 0.2 + 0.6 * i)};
    gt.instanceMask = Image::zeros(8, 6, PixelFormat::Gray16);
    frame.groundTruth = gt;
    ASSERT_TRUE(writer->addFrame(frame));
  }
  auto dataset = io::openBopDataset(dir);
  ASSERT_TRUE(dataset.has_value()) << dataset.error().describe();
  EXPECT_EQ(dataset->images.size(), 2u);
  // Flange corner to flange corner.
  EXPECT_NEAR(dataset->model.diameter, std::sqrt(120.0 * 120 + 80 * 80) * 1e-3, 1e-4);
  EXPECT_EQ(dataset->model.symmetries.size(), 2u);
  auto frame = io::loadBopFrame(*dataset, 1);
  ASSERT_TRUE(frame.has_value()) << frame.error().describe();
  EXPECT_TRUE(frame->worldFromCamera.isApprox(
      at(1.0, 0.0, 1.5, 0.3) *
          Pose(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX())),
      1e-6));
  ASSERT_EQ(frame->groundTruth->objects.size(), 2u);
  EXPECT_TRUE(frame->groundTruth->objects[0].pose.isApprox(at(1.0, 0.0, 0.3, 0.5), 1e-6));

  OracleLocalization oracle;
  auto report = evaluate(oracle, *dataset, {}, {}, "Oracle");
  ASSERT_TRUE(report.has_value()) << report.error().describe();
  ASSERT_EQ(report->frames.size(), 2u);
  // Frame 0: part 1 is 20 % visible (ignored); frame 1: both detectable.
  EXPECT_EQ(report->frames[0].detectable, 1);
  EXPECT_EQ(report->frames[0].ignored, 1);
  EXPECT_EQ(report->frames[1].detectable, 2);
  EXPECT_EQ(report->tp(), 3);
  EXPECT_EQ(report->fp(), 2);
  EXPECT_EQ(report->fn(), 0);
  EXPECT_NEAR(report->precision(), 0.6, 1e-12);
  EXPECT_NEAR(report->recall(), 1.0, 1e-12);
  const auto json = reportJson(*report);
  EXPECT_EQ(json["totals"]["tp"], 3);
  EXPECT_NE(reportCsv(*report).find("total,2,4,3,3,2,0,1,"), std::string::npos);
  EXPECT_NE(reportTable(*report).find("symmetry-aware (discrete (2))"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pdk::studies::evaluation
