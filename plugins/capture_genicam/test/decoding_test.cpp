// The 3D and grey decoding, the intrinsics choice and the camera choice: pure functions, tested
// on buffers made from a VirtualCapture frame whose cloud is known.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "engine/test_suite/harness.hpp"
#include "plugins/capture_genicam/aravis_camera.hpp"
#include "plugins/capture_genicam/frame_intrinsics.hpp"
#include "plugins/capture_genicam/gray_decoding.hpp"
#include "plugins/capture_genicam/scan3d_decoding.hpp"
#include "plugins/capture_genicam/test/scan3d_encoding.hpp"

using namespace pdk;
using namespace pdk::capture_genicam;
using pdk::capture_genicam::test::encodeCoord3dAbc32f;
using pdk::capture_genicam::test::encodeCoord3dC16;
namespace fs = std::filesystem;

namespace {

/// One VirtualCapture frame of the demo cell (a settled pile of 5 parts), made once.
const Frame& virtualFrame() {
  static const Frame frame = [] {
    test_suite::Subject subject;
    subject.label = "VirtualCapture";
    subject.plugin = "VirtualCapture";
    subject.cellDir = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";
    subject.pluginDirs = {PDK_BUILD_PLUGIN_DIR};
    test_suite::Harness harness(subject);
    EXPECT_TRUE(harness.ok()) << harness.problem();
    auto captured = harness.virtualFrame({{"part_count", 5}});
    EXPECT_TRUE(captured) << captured.error().describe();
    return captured ? *captured : Frame{};
  }();
  return frame;
}

CameraSelector bySerial(std::string serial) {
  CameraSelector selector;
  selector.serial = std::move(serial);
  return selector;
}

CameraSelector byName(std::string name) {
  CameraSelector selector;
  selector.name = std::move(name);
  return selector;
}

Scan3dParameters depthParameters() {
  Scan3dParameters p;
  p.c = {0.05, 500.0};  // 0.05 mm steps from 500 mm: 500 mm to 3.77 m
  p.metresPerUnit = 0.001;
  p.invalidDataFlag = true;
  p.invalidDataValue = 0;
  return p;
}

}  // namespace

TEST(Scan3dDecoding, Coord3dC16RoundTripKeepsTheCloudWithinTheQuantization) {
  const Frame& frame = virtualFrame();
  ASSERT_TRUE(frame.cloud.isOrganized());
  ASSERT_GT(frame.cloud.validCount(), 1000u);
  const auto p = depthParameters();
  const auto buffer = encodeCoord3dC16(frame.cloud, p);
  auto decoded =
      decodeCoord3dC16(buffer, frame.cloud.width, frame.cloud.height, p, frame.intrinsics);
  ASSERT_TRUE(decoded) << decoded.error().describe();
  const PointCloud& cloud = decoded->cloud;
  ASSERT_EQ(cloud.width, frame.cloud.width);
  ASSERT_EQ(cloud.height, frame.cloud.height);
  EXPECT_EQ(cloud.validCount(), frame.cloud.validCount()) << "holes stay holes, points stay";
  const double halfStep = 0.5 * p.c.scale * p.metresPerUnit;
  double worstZ = 0, worstXy = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    ASSERT_EQ(cloud.isValid(i), frame.cloud.isValid(i)) << "pixel " << i;
    if (!cloud.isValid(i)) {
      EXPECT_EQ(decoded->depth.at<float>(i % cloud.width, i / cloud.width), 0.0f);
      continue;
    }
    const Eigen::Vector3d a = frame.cloud.points[i].cast<double>();
    const Eigen::Vector3d b = cloud.points[i].cast<double>();
    worstZ = std::max(worstZ, std::abs(a.z() - b.z()));
    // x and y scale with the depth along the pixel's ray: their error is the ray's share of dz.
    const double rayXy = std::hypot(a.x() / a.z(), a.y() / a.z());
    worstXy = std::max(worstXy, std::hypot(a.x() - b.x(), a.y() - b.y()) / std::max(rayXy, 1e-9));
    EXPECT_FLOAT_EQ(decoded->depth.at<float>(i % cloud.width, i / cloud.width),
                    static_cast<float>(b.z()));
  }
  EXPECT_LE(worstZ, halfStep + 1e-6) << "depth off by more than half a quantization step";
  EXPECT_LE(worstXy, halfStep + 2e-6) << "x/y off by more than the ray's share of the step";
}

TEST(Scan3dDecoding, Coord3dAbc32fRoundTripKeepsThePointMap) {
  const Frame& frame = virtualFrame();
  Scan3dParameters p;
  p.a = {1.0, 0.0};
  p.b = {1.0, 0.0};
  p.c = {1.0, 0.0};
  p.metresPerUnit = 0.001;  // millimetres, as Scan3dDistanceUnit says
  p.invalidDataFlag = true;
  p.invalidDataValue = 0;
  const auto buffer = encodeCoord3dAbc32f(frame.cloud, p);
  auto decoded = decodeCoord3dAbc32f(buffer, frame.cloud.width, frame.cloud.height, p);
  ASSERT_TRUE(decoded) << decoded.error().describe();
  EXPECT_EQ(decoded->cloud.validCount(), frame.cloud.validCount());
  for (std::size_t i = 0; i < frame.cloud.size(); ++i) {
    ASSERT_EQ(decoded->cloud.isValid(i), frame.cloud.isValid(i)) << "pixel " << i;
    if (frame.cloud.isValid(i)) {
      ASSERT_LT((decoded->cloud.points[i] - frame.cloud.points[i]).norm(), 1e-6f) << i;
    }
  }
}

TEST(Scan3dDecoding, InvalidDataValueMarksHolesOnlyWhenTheFlagIsSet) {
  // Two pixels, raw 0 and 1000, offset 500 mm: raw 0 is a point at 0.5 m unless flagged invalid.
  const std::vector<std::uint8_t> buffer{0, 0, 0xe8, 0x03};
  const CameraIntrinsics camera{2, 1, 100, 100, 0.5, 0};
  auto p = depthParameters();
  auto flagged = decodeCoord3dC16(buffer, 2, 1, p, camera);
  ASSERT_TRUE(flagged) << flagged.error().describe();
  EXPECT_FALSE(flagged->cloud.isValid(0));
  EXPECT_TRUE(std::isnan(flagged->cloud.points[0].z()));
  EXPECT_NEAR(flagged->cloud.points[1].z(), 0.55, 1e-6);
  p.invalidDataFlag = false;
  auto unflagged = decodeCoord3dC16(buffer, 2, 1, p, camera);
  ASSERT_TRUE(unflagged);
  EXPECT_NEAR(unflagged->cloud.points[0].z(), 0.5, 1e-6) << "without the flag raw 0 is data";
}

TEST(Scan3dDecoding, PointsAtOrBehindTheCameraAndNonFiniteValuesAreHoles) {
  Scan3dParameters p;  // no invalid flag
  const float values[6] = {10.f, 20.f, -5.f, 1.f, 2.f, std::nanf("")};
  std::vector<std::uint8_t> buffer(sizeof(values));
  std::memcpy(buffer.data(), values, sizeof(values));
  auto decoded = decodeCoord3dAbc32f(buffer, 2, 1, p);
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->cloud.validCount(), 0u);
}

TEST(Scan3dDecoding, BuffersOfTheWrongSizeAreFormatErrors) {
  const std::vector<std::uint8_t> buffer(10);
  const CameraIntrinsics camera{4, 4, 100, 100, 2, 2};
  auto depth = decodeCoord3dC16(buffer, 4, 4, depthParameters(), camera);
  ASSERT_FALSE(depth);
  EXPECT_EQ(depth.error().code, ErrorCode::FormatError);
  EXPECT_NE(depth.error().message.find("expected 32"), std::string::npos) << depth.error().message;
  auto points = decodeCoord3dAbc32f(buffer, 4, 4, depthParameters());
  ASSERT_FALSE(points);
  EXPECT_EQ(points.error().code, ErrorCode::FormatError);
}

TEST(Scan3dDecoding, DepthWithoutMatchingIntrinsicsIsRefused) {
  const std::vector<std::uint8_t> buffer(32);
  auto missing = decodeCoord3dC16(buffer, 4, 4, depthParameters(), {});
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(missing.error().message.find("Scan3dFocalLength"), std::string::npos);
  auto otherSize = decodeCoord3dC16(buffer, 4, 4, depthParameters(), {8, 8, 100, 100, 4, 4});
  ASSERT_FALSE(otherSize);
  EXPECT_NE(otherSize.error().message.find("for 8 x 8"), std::string::npos)
      << otherSize.error().message;
}

TEST(GrayDecoding, DeepMonoFormatsKeepTheirMostSignificantBits) {
  const std::vector<std::uint8_t> mono16{0x34, 0x12, 0xff, 0xff};  // 0x1234, 0xffff
  auto gray = decodeMono(mono16, 2, 1, "Mono16");
  ASSERT_TRUE(gray) << gray.error().describe();
  EXPECT_EQ(gray->format, PixelFormat::Gray8);
  EXPECT_EQ(gray->data, (std::vector<std::uint8_t>{0x12, 0xff}));
  const std::vector<std::uint8_t> mono12{0x00, 0x08, 0xff, 0x0f};  // 0x800, 0xfff
  EXPECT_EQ(decodeMono(mono12, 2, 1, "Mono12")->data, (std::vector<std::uint8_t>{0x80, 0xff}));
  const std::vector<std::uint8_t> mono8{1, 2, 3};
  EXPECT_EQ(decodeMono(mono8, 3, 1, "Mono8")->data, mono8);
}

TEST(GrayDecoding, ColourFormatsAndShortBuffersAreRefused) {
  const std::vector<std::uint8_t> data(6);
  auto colour = decodeMono(data, 2, 1, "RGB8");
  ASSERT_FALSE(colour);
  EXPECT_EQ(colour.error().code, ErrorCode::Unsupported);
  auto shortBuffer = decodeMono(data, 4, 1, "Mono16");
  ASSERT_FALSE(shortBuffer);
  EXPECT_EQ(shortBuffer.error().code, ErrorCode::FormatError);
}

TEST(FrameIntrinsics, DeviceIntrinsicsComeFirstAndTheCellsMustFitTheImage) {
  const CameraIntrinsics device{640, 480, 500, 500, 320, 240};
  const CameraIntrinsics cell{1280, 1024, 2200, 2200, 639.5, 511.5};
  auto chosen = chooseIntrinsics(IntrinsicsSource::Auto, device, cell, 640, 480, "camera X");
  ASSERT_TRUE(chosen);
  EXPECT_EQ(chosen->fx, 500);
  chosen = chooseIntrinsics(IntrinsicsSource::Auto, std::nullopt, cell, 1280, 1024, "camera X");
  ASSERT_TRUE(chosen);
  EXPECT_EQ(chosen->fx, 2200);
  chosen = chooseIntrinsics(IntrinsicsSource::Cell, device, cell, 1280, 1024, "camera X");
  ASSERT_TRUE(chosen);
  EXPECT_EQ(chosen->fx, 2200) << "intrinsics: cell ignores the device's";
  auto mismatch = chooseIntrinsics(IntrinsicsSource::Cell, device, cell, 640, 480, "camera X");
  ASSERT_FALSE(mismatch);
  EXPECT_EQ(mismatch.error().code, ErrorCode::InvalidInput);
  EXPECT_NE(mismatch.error().message.find("camera X sends 640 x 480 images"), std::string::npos)
      << mismatch.error().message;
  auto noDevice = chooseIntrinsics(IntrinsicsSource::Device, std::nullopt, cell, 1280, 1024, "c");
  ASSERT_FALSE(noDevice);
  EXPECT_NE(noDevice.error().message.find("set intrinsics to cell"), std::string::npos);
  auto none = chooseIntrinsics(IntrinsicsSource::Auto, std::nullopt, std::nullopt, 8, 8, "c");
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("calibrate"), std::string::npos);
}

TEST(CameraChoice, SerialOrNameSelectsOneCameraAndOtherwiseListsWhatWasFound) {
  const std::vector<DeviceInfo> found{
      {"Acme-3D-0001", "Acme", "3D", "0001", "10.0.0.5", "GigEVision"},
      {"Acme-3D-0002", "Acme", "3D", "0002", "10.0.0.6", "GigEVision"}};
  auto serialMatch = chooseCamera(bySerial("0002"), found);
  ASSERT_TRUE(serialMatch);
  EXPECT_EQ(serialMatch->id, "Acme-3D-0002");
  auto nameMatch = chooseCamera(byName("Acme-3D-0001"), found);
  ASSERT_TRUE(nameMatch);
  EXPECT_EQ(nameMatch->serial, "0001");
  auto missing = chooseCamera(bySerial("0003"), found);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
  EXPECT_NE(missing.error().message.find("serial '0003'"), std::string::npos);
  EXPECT_NE(missing.error().message.find("Acme-3D-0001 (serial 0001 at 10.0.0.5)"),
            std::string::npos)
      << missing.error().message;
  auto several = chooseCamera(byName("3D"), found);
  ASSERT_FALSE(several);
  EXPECT_NE(several.error().message.find("2 cameras fit"), std::string::npos);
  auto nothing = chooseCamera({}, {});
  ASSERT_FALSE(nothing);
  EXPECT_NE(nothing.error().message.find("found no camera at all"), std::string::npos);
}
