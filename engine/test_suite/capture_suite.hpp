#pragma once
// Conformance of Capture3D and Capture2D implementations: connection, frame layout, sequence and
// cancellation. Instantiate with INSTANTIATE_TEST_SUITE_P(Name, Capture3DConformance, ...).

#include "engine/services/capture.hpp"
#include "engine/test_suite/harness.hpp"

namespace pdk::test_suite {

/// The camera intrinsics and the images agree in size.
inline void expectImageMatches(const Image& image, const CameraIntrinsics& camera, const char* what) {
  if (image.empty()) return;
  EXPECT_EQ(image.width, camera.width) << what << " width differs from the intrinsics";
  EXPECT_EQ(image.height, camera.height) << what << " height differs from the intrinsics";
}

class Capture3DConformance : public ServiceSuite {
 protected:
  std::shared_ptr<Capture3D> connected() {
    auto camera = harness().createSubject<Capture3D>();
    EXPECT_TRUE(camera) << camera.error().describe();
    if (!camera) return nullptr;
    auto status = (*camera)->connect({});
    EXPECT_TRUE(status) << status.error().describe();
    return status ? *camera : nullptr;
  }
};

TEST_P(Capture3DConformance, SchemaDefaultsValidateAndUnknownKeysAreRefused) {
  expectSchemaIsSound<Capture3D>();
}

TEST_P(Capture3DConformance, CaptureBeforeConnectIsNotConnected) {
  auto camera = harness().createSubject<Capture3D>();
  ASSERT_TRUE(camera) << camera.error().describe();
  auto frame = (*camera)->capture3D({});
  ASSERT_FALSE(frame) << "a capture before connect() must fail";
  EXPECT_EQ(frame.error().code, ErrorCode::NotConnected) << frame.error().describe();
  EXPECT_FALSE(frame.error().message.empty());
}

TEST_P(Capture3DConformance, FrameIsConsistentAndInFrontOfTheCamera) {
  auto camera = connected();
  ASSERT_TRUE(camera);
  auto frame = camera->capture3D({});
  ASSERT_TRUE(frame) << frame.error().describe();
  EXPECT_FALSE(frame->source.empty()) << "frames name the implementation that made them";
  ASSERT_TRUE(frame->intrinsics.isValid());
  ASSERT_FALSE(frame->cloud.empty());
  EXPECT_TRUE(frame->cloud.isConsistent());
  EXPECT_GT(frame->cloud.validCount(), 0u);
  if (frame->cloud.isOrganized()) {
    EXPECT_EQ(frame->cloud.width, frame->intrinsics.width);
    EXPECT_EQ(frame->cloud.height, frame->intrinsics.height);
  }
  expectImageMatches(frame->gray, frame->intrinsics, "the gray image");
  expectImageMatches(frame->depth, frame->intrinsics, "the depth image");
  EXPECT_LT(rigidityError(frame->worldFromCamera), 1e-6);
  std::size_t behind = 0;
  for (std::size_t i = 0; i < frame->cloud.size(); ++i)
    if (frame->cloud.isValid(i) && frame->cloud.points[i].z() <= 0) ++behind;
  EXPECT_EQ(behind, 0u) << "cloud points are in the camera frame, so every valid z is positive";
  if (frame->cloud.hasNormals())
    for (std::size_t i = 0; i < frame->cloud.size(); ++i)
      if (frame->cloud.isValid(i) && frame->cloud.normals[i].allFinite())
        ASSERT_NEAR(frame->cloud.normals[i].norm(), 1.0f, 1e-3f) << "normal " << i;
}

TEST_P(Capture3DConformance, SequenceNumbersAndTimestampsIncrease) {
  auto camera = connected();
  ASSERT_TRUE(camera);
  auto first = camera->capture3D({});
  auto second = camera->capture3D({});
  ASSERT_TRUE(first) << first.error().describe();
  ASSERT_TRUE(second) << second.error().describe();
  EXPECT_GT(second->sequence, first->sequence);
  EXPECT_GE(second->timestamp, first->timestamp);
  EXPECT_GE(first->acquisitionSeconds, 0.0);
}

TEST_P(Capture3DConformance, StopRequestedIsAborted) {
  auto camera = connected();
  ASSERT_TRUE(camera);
  auto frame = camera->capture3D(Harness::stoppedToken());
  ASSERT_FALSE(frame) << "a capture whose stop was requested must not deliver a frame";
  EXPECT_EQ(frame.error().code, ErrorCode::Aborted) << frame.error().describe();
}

TEST_P(Capture3DConformance, DisconnectIsIdempotentAndEndsCapturing) {
  auto camera = connected();
  ASSERT_TRUE(camera);
  camera->disconnect();
  camera->disconnect();
  auto frame = camera->capture3D({});
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::NotConnected) << frame.error().describe();
  ASSERT_TRUE(camera->connect({})) << "a camera can be connected again after disconnect()";
  EXPECT_TRUE(camera->capture3D({}));
}

class Capture2DConformance : public ServiceSuite {};

TEST_P(Capture2DConformance, SchemaDefaultsValidateAndUnknownKeysAreRefused) {
  expectSchemaIsSound<Capture2D>();
}

TEST_P(Capture2DConformance, CaptureBeforeConnectIsNotConnected) {
  auto camera = harness().createSubject<Capture2D>();
  ASSERT_TRUE(camera) << camera.error().describe();
  auto frame = (*camera)->capture2D({});
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::NotConnected) << frame.error().describe();
}

TEST_P(Capture2DConformance, DeliversAGrayImageOfTheCameraSize) {
  auto camera = harness().createSubject<Capture2D>();
  ASSERT_TRUE(camera) << camera.error().describe();
  ASSERT_TRUE((*camera)->connect({}));
  auto frame = (*camera)->capture2D({});
  ASSERT_TRUE(frame) << frame.error().describe();
  ASSERT_TRUE(frame->intrinsics.isValid());
  ASSERT_FALSE(frame->gray.empty()) << "a 2D capture delivers the gray image";
  EXPECT_EQ(frame->gray.format, PixelFormat::Gray8);
  expectImageMatches(frame->gray, frame->intrinsics, "the gray image");
  auto next = (*camera)->capture2D({});
  ASSERT_TRUE(next) << next.error().describe();
  EXPECT_GT(next->sequence, frame->sequence);
}

TEST_P(Capture2DConformance, StopRequestedIsAborted) {
  auto camera = harness().createSubject<Capture2D>();
  ASSERT_TRUE(camera) << camera.error().describe();
  ASSERT_TRUE((*camera)->connect({}));
  auto frame = (*camera)->capture2D(Harness::stoppedToken());
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::Aborted) << frame.error().describe();
}

}  // namespace pdk::test_suite
