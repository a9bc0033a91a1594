#pragma once
// Conformance of Grasping implementations on a virtual pile: grasps are rigid, ordered, refer to
// the parts given, carry the part where it is, honour the avoid list and cancellation.

#include <set>

#include "engine/services/grasping.hpp"
#include "engine/test_suite/harness.hpp"

namespace pdk::test_suite {

class GraspingConformance : public ServiceSuite {
 protected:
  void SetUp() override {
    ServiceSuite::SetUp();
    if (HasFatalFailure()) return;
    auto frame = harness().virtualFrame();
    ASSERT_TRUE(frame) << frame.error().describe();
    frame_ = std::move(*frame);
    ASSERT_TRUE(frame_.groundTruth);
    // The parts a perfect localizer would report: those at least half visible.
    for (auto object : frame_.groundTruth->objects)
      if (object.visibleFraction >= 0.5) {
        object.score = 1.0;
        request_.objects.push_back(object);
      }
    ASSERT_FALSE(request_.objects.empty());
    request_.frame = &frame_;
    request_.robotState.positions = harness().cell().homeJoints;
    auto service = harness().createSubject<Grasping>();
    ASSERT_TRUE(service) << service.error().describe();
    ASSERT_TRUE((*service)->connect({}));
    grasping_ = *service;
  }

  Frame frame_;
  GraspRequest request_;
  std::shared_ptr<Grasping> grasping_;
};

TEST_P(GraspingConformance, SchemaDefaultsValidateAndUnknownKeysAreRefused) {
  expectSchemaIsSound<Grasping>();
}

TEST_P(GraspingConformance, GraspsAreOrderedRigidAndCarryThePartWhereItIs) {
  auto grasps = grasping_->computeGrasps(request_, {});
  ASSERT_TRUE(grasps) << grasps.error().describe();
  ASSERT_FALSE(grasps->empty()) << "a pile with " << request_.objects.size()
                                << " visible parts must give at least one grasp";
  const auto pointCount = static_cast<int>(harness().cell().part.graspPoints.size());
  for (std::size_t i = 0; i < grasps->size(); ++i) {
    const auto& g = (*grasps)[i];
    if (i > 0) EXPECT_GE((*grasps)[i - 1].score, g.score) << "grasps come best first";
    EXPECT_LT(rigidityError(g.tcpPose), 1e-6) << "grasp " << i;
    EXPECT_LT(rigidityError(g.partInTcp), 1e-6) << "grasp " << i;
    EXPECT_GT(g.approachDistance, 0.0) << "grasp " << i;
    if (pointCount > 0) {
      EXPECT_GE(g.graspPointIndex, 0);
      EXPECT_LT(g.graspPointIndex, pointCount);
    }
    const ObjectPose* object = nullptr;
    for (const auto& o : request_.objects)
      if (o.id == g.objectId) object = &o;
    ASSERT_NE(object, nullptr) << "grasp " << i << " names part " << g.objectId
                               << ", which was not among the parts given";
    const Pose carried = g.tcpPose * g.partInTcp;
    EXPECT_LT((carried.translation() - object->pose.translation()).norm(), 1e-6)
        << "tcpPose * partInTcp must be the part's pose (grasp " << i << ")";
    EXPECT_TRUE(carried.linear().isApprox(object->pose.linear(), 1e-6)) << "grasp " << i;
  }
}

TEST_P(GraspingConformance, AvoidedPartsGetNoGrasp) {
  auto grasps = grasping_->computeGrasps(request_, {});
  ASSERT_TRUE(grasps) << grasps.error().describe();
  ASSERT_FALSE(grasps->empty());
  const auto avoided = grasps->front().objectId;
  request_.avoidObjectIds = {avoided};
  auto again = grasping_->computeGrasps(request_, {});
  ASSERT_TRUE(again) << again.error().describe();
  for (const auto& g : *again) EXPECT_NE(g.objectId, avoided);
  for (const auto& o : request_.objects) request_.avoidObjectIds.insert(o.id);
  auto none = grasping_->computeGrasps(request_, {});
  ASSERT_TRUE(none) << "avoiding every part is not an error: " << none.error().describe();
  EXPECT_TRUE(none->empty());
}

TEST_P(GraspingConformance, NoPartsGiveNoGrasps) {
  request_.objects.clear();
  auto grasps = grasping_->computeGrasps(request_, {});
  ASSERT_TRUE(grasps) << grasps.error().describe();
  EXPECT_TRUE(grasps->empty());
}

TEST_P(GraspingConformance, StopRequestedIsAborted) {
  auto grasps = grasping_->computeGrasps(request_, Harness::stoppedToken());
  ASSERT_FALSE(grasps);
  EXPECT_EQ(grasps.error().code, ErrorCode::Aborted) << grasps.error().describe();
}

}  // namespace pdk::test_suite
