#include <gtest/gtest.h>

#include "engine/params/schema.hpp"
#include "plugins/localization_virtual/virtual_localization.hpp"

using namespace pdk;

namespace {

Frame syntheticFrame(int parts) {
  Frame f;
  f.sequence = 7;
  f.cloud.points.assign(10, Eigen::Vector3f(0, 0, 1));
  f.cloud.width = 10;
  f.cloud.height = 1;
  GroundTruth gt;
  for (int i = 0; i < parts; ++i) {
    ObjectPose o;
    o.id = i;
    o.pose.translation() = Eigen::Vector3d(0.05 * i, 0, 0.4);
    o.visibleFraction = i % 2 == 0 ? 0.9 : 0.2;  // odd parts are hidden
    gt.objects.push_back(o);
  }
  f.groundTruth = gt;
  return f;
}

plugins::VirtualLocalization configured(nlohmann::json params) {
  plugins::VirtualLocalization loc;
  ServiceContext ctx;
  ctx.seed = 3;
  const auto schema = plugins::VirtualLocalization::schema();
  EXPECT_TRUE(params::validate(schema, params).empty());
  EXPECT_TRUE(loc.configure(params::withDefaults(schema, params), ctx));
  return loc;
}

TEST(VirtualLocalization, ReportsVisiblePartsWithinTheNoise) {
  auto loc = configured({{"position_noise", 1.0}, {"rotation_noise", 1.0}});
  const auto frame = syntheticFrame(10);
  auto poses = loc.localize(frame, {});
  ASSERT_TRUE(poses);
  ASSERT_EQ(poses->size(), 5u);
  for (const auto& p : *poses) {
    EXPECT_EQ(p.id % 2, 0);
    const auto& truth = frame.groundTruth->objects[static_cast<std::size_t>(p.id)];
    EXPECT_LT((p.pose.translation() - truth.pose.translation()).norm(), 0.006);  // 6 sigma
    EXPECT_LT(rotationAngleBetween(p.pose, truth.pose), 6.0 * 3.14159 / 180);
    EXPECT_GT(p.score, 0.0);
  }
  for (std::size_t i = 1; i < poses->size(); ++i) EXPECT_GE((*poses)[i - 1].score, (*poses)[i].score);
}

TEST(VirtualLocalization, SameSeedSameAnswerOtherSeedOther) {
  auto a = configured({{"position_noise", 2.0}});
  auto b = configured({{"position_noise", 2.0}});
  auto c = configured({{"position_noise", 2.0}, {"seed", 5}});
  const auto frame = syntheticFrame(6);
  const auto pa = *a.localize(frame, {});
  const auto pb = *b.localize(frame, {});
  const auto pc = *c.localize(frame, {});
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(pa[i].pose.isApprox(pb[i].pose, 0));
  EXPECT_FALSE(pa[0].pose.isApprox(pc[0].pose, 1e-9));
}

TEST(VirtualLocalization, MissesAndFalseDetectionsFollowTheirRates) {
  auto loc = configured({{"miss_rate", 0.5}, {"false_detections", 2.0}, {"min_visible_fraction", 0.0}});
  int reported = 0, falsePoses = 0, frames = 200;
  auto frame = syntheticFrame(10);
  for (int i = 0; i < frames; ++i) {
    frame.sequence = static_cast<std::uint64_t>(i);
    const auto poses = loc.localize(frame, {});
    ASSERT_TRUE(poses);
    for (const auto& p : *poses) (p.id >= 1000 ? falsePoses : reported)++;
  }
  EXPECT_NEAR(reported / double(frames * 10), 0.5, 0.05);
  EXPECT_NEAR(falsePoses / double(frames), 2.0, 0.3);
}

TEST(VirtualLocalization, RejectsFramesItCannotServe) {
  auto loc = configured({});
  Frame real;
  real.cloud.points.assign(4, Eigen::Vector3f::Zero());
  real.cloud.width = 4;
  real.cloud.height = 1;
  EXPECT_EQ(loc.localize(real, {}).error().code, ErrorCode::InvalidInput);
  auto empty = syntheticFrame(3);
  empty.cloud = {};
  EXPECT_EQ(loc.localize(empty, {}).error().code, ErrorCode::InvalidInput);
  std::stop_source stop;
  stop.request_stop();
  EXPECT_EQ(loc.localize(syntheticFrame(3), stop.get_token()).error().code, ErrorCode::Aborted);
}

TEST(VirtualLocalization, SchemaRejectsBadParameters) {
  const auto issues = params::validate(plugins::VirtualLocalization::schema(), {{"miss_rate", 1.5}}, "localization");
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].describe(), "localization.miss_rate: 1.5 is above the maximum 1");
}

}  // namespace
