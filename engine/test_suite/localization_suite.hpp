#pragma once
// Conformance of Localization implementations on a virtual pile of the cell's part: poses are
// rigid, scored, ordered, inside the bin; bad input and cancellation give typed errors.

#include <algorithm>

#include "engine/services/localization.hpp"
#include "engine/test_suite/harness.hpp"

namespace pdk::test_suite {

class LocalizationConformance : public ServiceSuite {
 protected:
  std::shared_ptr<Localization> localizer() {
    auto service = harness().createSubject<Localization>();
    EXPECT_TRUE(service) << service.error().describe();
    if (!service) return nullptr;
    auto status = (*service)->connect({});
    EXPECT_TRUE(status) << status.error().describe();
    return status ? *service : nullptr;
  }
};

TEST_P(LocalizationConformance, SchemaDefaultsValidateAndUnknownKeysAreRefused) {
  expectSchemaIsSound<Localization>();
}

TEST_P(LocalizationConformance, FindsPartsInAPileWithRigidScoredOrderedPoses) {
  auto frame = harness().virtualFrame();
  ASSERT_TRUE(frame) << frame.error().describe();
  auto service = localizer();
  ASSERT_TRUE(service);
  auto poses = service->localize(*frame, {});
  ASSERT_TRUE(poses) << poses.error().describe();
  ASSERT_FALSE(poses->empty()) << "a pile of 13 parts must give at least one pose";
  const auto& bin = harness().cell().bin;
  const double margin = 0.05;  // parts may stick out of the bin's inner volume a little
  for (std::size_t i = 0; i < poses->size(); ++i) {
    const auto& p = (*poses)[i];
    EXPECT_LT(rigidityError(p.pose), 1e-6) << "pose " << i << " is not a rigid transform";
    EXPECT_GE(p.score, 0.0);
    EXPECT_LE(p.score, 1.0);
    if (i > 0) EXPECT_GE((*poses)[i - 1].score, p.score) << "poses come best first";
    const Eigen::Vector3d inBin = bin.pose.inverse() * p.pose.translation();
    EXPECT_LE(std::abs(inBin.x()), bin.innerSize.x() / 2 + margin) << "pose " << i;
    EXPECT_LE(std::abs(inBin.y()), bin.innerSize.y() / 2 + margin) << "pose " << i;
    EXPECT_GE(inBin.z(), -margin) << "pose " << i << " lies below the bin floor";
    EXPECT_LE(inBin.z(), bin.innerSize.z() + margin) << "pose " << i << " lies above the bin";
  }
  std::vector<std::int64_t> ids;
  for (const auto& p : *poses) ids.push_back(p.id);
  std::ranges::sort(ids);
  EXPECT_EQ(std::ranges::adjacent_find(ids), ids.end()) << "instance ids are unique in a result";
}

TEST_P(LocalizationConformance, EmptyCloudIsInvalidInput) {
  auto frame = harness().virtualFrame();
  ASSERT_TRUE(frame) << frame.error().describe();
  frame->cloud = PointCloud{};
  frame->groundTruth.reset();
  auto service = localizer();
  ASSERT_TRUE(service);
  auto poses = service->localize(*frame, {});
  ASSERT_FALSE(poses) << "an empty cloud is an error, not 'no part found'";
  EXPECT_EQ(poses.error().code, ErrorCode::InvalidInput) << poses.error().describe();
}

TEST_P(LocalizationConformance, InconsistentCloudIsInvalidInput) {
  auto frame = harness().virtualFrame();
  ASSERT_TRUE(frame) << frame.error().describe();
  frame->cloud.width += 1;  // width x height no longer matches the points
  auto service = localizer();
  ASSERT_TRUE(service);
  auto poses = service->localize(*frame, {});
  ASSERT_FALSE(poses);
  EXPECT_EQ(poses.error().code, ErrorCode::InvalidInput) << poses.error().describe();
}

TEST_P(LocalizationConformance, StopRequestedIsAborted) {
  auto frame = harness().virtualFrame();
  ASSERT_TRUE(frame) << frame.error().describe();
  auto service = localizer();
  ASSERT_TRUE(service);
  auto poses = service->localize(*frame, Harness::stoppedToken());
  ASSERT_FALSE(poses);
  EXPECT_EQ(poses.error().code, ErrorCode::Aborted) << poses.error().describe();
}

TEST_P(LocalizationConformance, EmptyBinGivesNoPoses) {
  auto frame = harness().emptyBinFrame();
  ASSERT_TRUE(frame) << frame.error().describe();
  auto service = localizer();
  ASSERT_TRUE(service);
  auto poses = service->localize(*frame, {});
  ASSERT_TRUE(poses) << poses.error().describe();
  EXPECT_TRUE(poses->empty()) << "an empty bin has no part to find; found " << poses->size();
}

}  // namespace pdk::test_suite
