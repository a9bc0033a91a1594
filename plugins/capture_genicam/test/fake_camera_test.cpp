// GenICamCapture against Aravis's fake GigE Vision camera on 127.0.0.1: discovery, features set
// from the schema and read back, frames of the region's size, lost packets, a time-out while the
// camera is frozen, a reconnect after it is killed and restarted, the faults a user can cause,
// and the Capture2D conformance suite.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "engine/cell/cell.hpp"
#include "engine/params/schema.hpp"
#include "engine/plugin/registry.hpp"
// The suite's header trips -Wdangling-else, which this target turns on.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdangling-else"
#include "engine/test_suite/capture_suite.hpp"
#pragma GCC diagnostic pop
#include "plugins/capture_genicam/aravis_camera.hpp"
#include "plugins/capture_genicam/genicam_capture.hpp"
#include "plugins/capture_genicam/test/fake_3d_camera.hpp"
#include "plugins/capture_genicam/test/fake_camera.hpp"

using namespace pdk;
using namespace pdk::capture_genicam;
using pdk::capture_genicam::test::Fake3dFeatures;
using pdk::capture_genicam::test::FakeCamera;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr const char* kSerial = "PDK-FAKE-1";

/// The fake camera of this test process, started before the first test.
FakeCamera& fake() {
  static FakeCamera camera(kSerial);
  return camera;
}

class FakeCameraEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    lock_ = std::make_unique<test::MachineLock>(std::chrono::seconds(30));
    ASSERT_TRUE(lock_->held()) << "another test run on this machine has held the fake camera "
                                  "for 30 s (/tmp/pdk-arv-fake-gv-camera.lock); run again";
    ASSERT_TRUE(fake().start());
  }
  void TearDown() override {
    fake().kill();
    lock_.reset();
  }

 private:
  std::unique_ptr<test::MachineLock> lock_;
};

[[maybe_unused]] ::testing::Environment* const environment =
    ::testing::AddGlobalTestEnvironment(new FakeCameraEnvironment);

/// A cell whose camera intrinsics fit width x height images.
cell::Cell cellWithCamera(std::size_t width, std::size_t height) {
  cell::Cell cell;
  cell.camera.intrinsics = {width, height, 400, 400, (width - 1) / 2.0, (height - 1) / 2.0};
  return cell;
}

/// A GenICamCapture configured with `params` on top of the schema's defaults.
class Camera {
 public:
  explicit Camera(nlohmann::json params, std::size_t width = 320, std::size_t height = 240)
      : cell_(cellWithCamera(width, height)) {
    if (!params.contains("width")) params["width"] = width;
    if (!params.contains("height")) params["height"] = height;
    const auto schema = GenICamCapture::schema();
    const auto issues = params::validate(schema, params);
    EXPECT_TRUE(issues.empty()) << params::describe(issues);
    context_.cell = &cell_;
    context_.log = [this](LogLevel level, const std::string& line) {
      if (level == LogLevel::Warning) warnings_.push_back(line);
    };
    auto status = capture_.configure(params::withDefaults(schema, params), context_);
    EXPECT_TRUE(status) << status.error().describe();
  }
  GenICamCapture* operator->() { return &capture_; }
  GenICamCapture& operator*() { return capture_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  cell::Cell cell_;
  ServiceContext context_;
  GenICamCapture capture_;
  std::vector<std::string> warnings_;
};

nlohmann::json bySerial(nlohmann::json more = nlohmann::json::object()) {
  more["serial"] = kSerial;
  return more;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// Tests that may pause, kill or degrade the fake camera; it is put back after each.
class FakeGigECamera : public ::testing::Test {
 protected:
  void TearDown() override { fake().restoreNormal(); }
};
using FakeGigECameraFaults = FakeGigECamera;

/// Captures until a frame comes, at most `attempts` times; the last result. Where a test is not
/// about packet loss, a frame spoiled on a loaded machine (UDP on loopback) is tried again.
Result<Frame> captureUntilAFrameComes(GenICamCapture& camera, int attempts) {
  Result<Frame> frame = fail(ErrorCode::Internal, "no attempt");
  for (int i = 0; i < attempts; ++i) {
    frame = camera.capture2D({});
    if (frame) return frame;
  }
  return frame;
}

}  // namespace

TEST(FakeCamera, DiscoveryFindsItOnLoopback) {
  const auto found = discoverCameras();
  auto chosen = chooseCamera({kSerial, "", ""}, found);
  ASSERT_TRUE(chosen) << chosen.error().describe();
  EXPECT_EQ(chosen->address, "127.0.0.1");
  EXPECT_EQ(chosen->protocol, "GigEVision");
  EXPECT_EQ(chosen->id, std::string("Aravis-Fake-") + kSerial);
}

TEST_F(FakeGigECamera, OpensTheCameraBySerialAddressOrName) {
  const std::vector<nlohmann::json> selectors{
      {{"serial", kSerial}},
      {{"address", "127.0.0.1"}},
      {{"address", "127.0.0.1"}, {"serial", kSerial}},
      {{"name", std::string("Aravis-Fake-") + kSerial}}};
  for (const auto& selector : selectors) {
    Camera camera(selector);
    auto status = camera->connect({});
    ASSERT_TRUE(status) << selector.dump() << ": " << status.error().describe();
    EXPECT_TRUE(contains(camera->deviceLabel(), std::string("serial ") + kSerial))
        << camera->deviceLabel();
    auto frame = captureUntilAFrameComes(*camera, 3);
    EXPECT_TRUE(frame) << selector.dump() << ": " << frame.error().describe();
    camera->disconnect();
  }
}

TEST_F(FakeGigECamera, FeaturesSetFromTheSchemaReachTheCamera) {
  Camera camera(bySerial({{"exposure_us", 2500.0},
                          {"gain_db", 3.0},
                          {"packet_size", 1000},
                          {"trigger", "software"},
                          {"features", "AcquisitionFrameRate=50"}}),
                256, 128);
  ASSERT_TRUE(camera->connect({}));
  const std::map<std::string, std::string> expected{
      {"ExposureTimeAbs", "2500"}, {"GainRaw", "3"},         {"GevSCPSPacketSize", "1000"},
      {"TriggerMode", "On"},       {"TriggerSource", "Software"}, {"Width", "256"},
      {"Height", "128"},           {"AcquisitionFrameRate", "50"}};
  for (const auto& [feature, value] : expected) {
    auto read = camera->featureValue(feature);
    ASSERT_TRUE(read) << read.error().describe();
    EXPECT_EQ(*read, value) << feature;
  }
  ASSERT_TRUE(captureUntilAFrameComes(*camera, 3)) << "streams with the packet size asked for";
  camera->disconnect();

  Camera freeRun(bySerial({{"trigger", "free_run"}}));
  ASSERT_TRUE(freeRun->connect({}));
  EXPECT_EQ(*freeRun->featureValue("TriggerMode"), "Off");
}

TEST_F(FakeGigECamera, FramesHaveTheRegionsSizeAndFollowEachOther) {
  for (const std::string format : {"Mono8", "Mono16"}) {
    for (const std::string trigger : {"software", "free_run"}) {
      // The fake camera's ramp at exposure 10 ms and gain 0: (x + y + frame) % 255 in Mono8.
      Camera camera(bySerial({{"pixel_format_2d", format},
                              {"trigger", trigger},
                              {"exposure_us", 10000.0},
                              {"gain_db", 0.0}}),
                    320, 240);
      ASSERT_TRUE(camera->connect({}));
      std::uint64_t sequence = 0;
      for (int i = 0; i < 3; ++i) {
        auto frame = captureUntilAFrameComes(*camera, 3);
        ASSERT_TRUE(frame) << format << " " << trigger << ": " << frame.error().describe();
        EXPECT_EQ(frame->gray.width, 320u);
        EXPECT_EQ(frame->gray.height, 240u);
        EXPECT_EQ(frame->gray.format, PixelFormat::Gray8);
        EXPECT_EQ(frame->gray.data.size(), 320u * 240u);
        EXPECT_EQ(frame->intrinsics.width, 320u);
        EXPECT_EQ(frame->source, "GenICamCapture");
        EXPECT_GT(frame->sequence, sequence);
        sequence = frame->sequence;
        if (format != "Mono8") continue;  // the fake camera draws its pattern in Mono8 only
        std::size_t offRamp = 0;
        for (std::size_t y = 0; y < 240; ++y)
          for (std::size_t x = 0; x + 1 < 320; ++x)
            if ((frame->gray.at<std::uint8_t>(x + 1, y) + 255 - frame->gray.at<std::uint8_t>(x, y)) %
                    255 != 1)
              ++offRamp;
        EXPECT_EQ(offRamp, 0u) << "pixels in row order, rows tightly packed";
      }
      EXPECT_EQ(camera->statistics().frames, 3u);
    }
  }
}

TEST_F(FakeGigECamera, LostPacketsAreCountedAndIncompleteFramesAskedForAgain) {
  ASSERT_TRUE(fake().start(/*lossPerThousand=*/5));
  Camera camera(bySerial({{"frame_timeout", 10.0}}), 320, 240);
  ASSERT_TRUE(camera->connect({}));
  // About 110 packets a frame at 5 in 1000 lost: some four frames in ten lose one.
  for (int i = 0; i < 30 && camera->statistics().incompleteFrames == 0; ++i) {
    auto frame = camera->capture2D({});
    ASSERT_TRUE(frame) << frame.error().describe();
    EXPECT_EQ(frame->gray.data.size(), 320u * 240u);
  }
  const auto stats = camera->statistics();
  EXPECT_GT(stats.incompleteFrames, 0u);
  EXPECT_GT(stats.missingPackets, 0u);
  ASSERT_FALSE(camera.warnings().empty()) << "lost packets are logged";
  EXPECT_TRUE(contains(camera.warnings().back(), "stream packets lost"))
      << camera.warnings().back();
}

TEST_F(FakeGigECamera, PacketLossThatSpoilsEveryFrameIsATimeoutNamingTheLoss) {
  ASSERT_TRUE(fake().start(/*lossPerThousand=*/100));
  Camera camera(bySerial({{"frame_timeout", 1.0}}), 320, 240);
  ASSERT_TRUE(camera->connect({}));
  auto frame = camera->capture2D({});
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::Timeout);
  EXPECT_TRUE(contains(frame.error().message, "stream packets lost")) << frame.error().message;
  EXPECT_TRUE(contains(frame.error().message, "lower packet_size")) << frame.error().message;
}

TEST_F(FakeGigECamera, FrozenCameraTimesOutWithinTheFrameTimeoutAndRecovers) {
  Camera camera(bySerial({{"frame_timeout", 0.5}}));
  ASSERT_TRUE(camera->connect({}));
  ASSERT_TRUE(captureUntilAFrameComes(*camera, 3));
  fake().pause();
  const auto started = Clock::now();
  auto frame = camera->capture2D({});
  const double waited = std::chrono::duration<double>(Clock::now() - started).count();
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::Timeout) << frame.error().describe();
  EXPECT_TRUE(contains(frame.error().message, kSerial)) << "names the camera";
  EXPECT_TRUE(contains(frame.error().message, "within 0.50 s (frame_timeout)"))
      << frame.error().message;
  // The bound the runner relies on: the time-out, not Aravis's GVCP retries (seconds).
  EXPECT_LT(waited, 0.5 + 1.0) << "the capture returned " << waited << " s after it began";
  fake().resume();
  auto again = captureUntilAFrameComes(*camera, 20);
  ASSERT_TRUE(again) << again.error().describe();
  EXPECT_EQ(again->gray.width, 320u);
}

TEST_F(FakeGigECamera, StopRequestedWhileWaitingIsAborted) {
  Camera camera(bySerial({{"frame_timeout", 30.0}}));
  ASSERT_TRUE(camera->connect({}));
  fake().pause();
  std::stop_source stop;
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    stop.request_stop();
  });
  const auto started = Clock::now();
  auto frame = camera->capture2D(stop.get_token());
  const double waited = std::chrono::duration<double>(Clock::now() - started).count();
  stopper.join();
  fake().resume();
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::Aborted) << frame.error().describe();
  EXPECT_LT(waited, 10.0) << "a stop does not wait for the 30 s frame_timeout";
}

TEST_F(FakeGigECamera, ReconnectsAfterTheCameraIsKilledAndRestarted) {
  Camera camera(bySerial({{"frame_timeout", 1.0}}));
  ASSERT_TRUE(camera->connect({}));
  ASSERT_TRUE(captureUntilAFrameComes(*camera, 3));
  fake().kill();
  auto lost = camera->capture2D({});
  ASSERT_FALSE(lost) << "no frame from a camera that is gone";
  EXPECT_TRUE(lost.error().code == ErrorCode::Timeout ||
              lost.error().code == ErrorCode::NotConnected)
      << lost.error().describe();
  EXPECT_TRUE(contains(lost.error().message, kSerial)) << lost.error().message;
  ASSERT_TRUE(fake().start());
  auto back = captureUntilAFrameComes(*camera, 20);
  ASSERT_TRUE(back) << back.error().describe();
  EXPECT_EQ(back->gray.width, 320u);
  EXPECT_GE(camera->statistics().reconnects, 1u);
}

TEST_F(FakeGigECamera, CameraThatStaysAwayIsNotConnectedNamingItAndWhatToDo) {
  Camera camera(bySerial({{"frame_timeout", 3.0}}));
  ASSERT_TRUE(camera->connect({}));
  ASSERT_TRUE(captureUntilAFrameComes(*camera, 3));
  fake().kill();
  (void)camera->capture2D({});  // notices the loss
  auto frame = camera->capture2D({});
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::NotConnected) << frame.error().describe();
  EXPECT_TRUE(contains(frame.error().message, kSerial)) << frame.error().message;
  EXPECT_TRUE(contains(frame.error().message, "the next capture tries again"))
      << frame.error().message;
  ASSERT_TRUE(fake().start());
}

TEST_F(FakeGigECameraFaults, DeviceNotFoundNamesTheSerialAndWhatToDo) {
  Camera camera(nlohmann::json{{"serial", "NO-SUCH-CAMERA"}});
  auto status = camera->connect({});
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::NotFound);
  const auto& message = status.error().message;
  EXPECT_TRUE(contains(message, "GenICamCapture: no GenICam camera with serial 'NO-SUCH-CAMERA'"))
      << message;
  EXPECT_TRUE(contains(message, std::string("Aravis-Fake-") + kSerial)) << "lists what it found";
  EXPECT_TRUE(contains(message, "arv-camera-test-0.8")) << message;
  auto frame = camera->capture2D({});
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::NotConnected);
}

TEST_F(FakeGigECameraFaults, SerialThatDiffersFromTheCameraAtTheAddressIsNotFound) {
  Camera camera(nlohmann::json{{"address", "127.0.0.1"}, {"serial", "OTHER"}});
  auto status = camera->connect({});
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::NotFound);
  EXPECT_TRUE(contains(status.error().message, "not serial OTHER")) << status.error().message;
}

TEST_F(FakeGigECamera, Capture3dReadsTheScan3dFeaturesAndDecodesCoord3dC16) {
  ASSERT_TRUE(test::startAs3dCamera(fake()));
  Camera camera(bySerial({{"pixel_format_3d", "Coord3D_C16"}, {"intrinsics", "device"}}), 320,
                240);
  ASSERT_TRUE(camera->connect({}));
  auto frame = camera->capture3D({});
  ASSERT_TRUE(frame) << frame.error().describe();
  const CameraIntrinsics& k = frame->intrinsics;
  EXPECT_EQ(k.width, 320u);
  EXPECT_EQ(k.height, 240u);
  EXPECT_EQ(k.fx, Fake3dFeatures::focalLength) << "Scan3dFocalLength";
  EXPECT_EQ(k.fy, Fake3dFeatures::focalLength);
  EXPECT_EQ(k.cx, Fake3dFeatures::principalU) << "Scan3dPrincipalPointU";
  EXPECT_EQ(k.cy, Fake3dFeatures::principalV) << "Scan3dPrincipalPointV";
  const PointCloud& cloud = frame->cloud;
  ASSERT_EQ(cloud.width, 320u);
  ASSERT_EQ(cloud.height, 240u);
  ASSERT_TRUE(cloud.isConsistent());
  ASSERT_EQ(frame->depth.width, 320u);
  // The raw values are whatever the fake camera sends; the decoding must still put every point
  // at offset + raw x scale (mm) along its pixel's ray, with the invalid-data flag off.
  EXPECT_EQ(cloud.validCount(), cloud.size()) << "no invalid-data value while the flag is off";
  std::size_t offGrid = 0, offRay = 0;
  for (std::size_t v = 0; v < cloud.height; ++v)
    for (std::size_t u = 0; u < cloud.width; ++u) {
      const Eigen::Vector3d p = cloud.points[v * cloud.width + u].cast<double>();
      const double raw = (p.z() * 1000 - Fake3dFeatures::offsetC) / Fake3dFeatures::scaleC;
      if (raw < -1e-3 || raw > 65535.001 || std::abs(raw - std::round(raw)) > 2e-3) ++offGrid;
      const Eigen::Vector3d ray = k.ray(static_cast<double>(u), static_cast<double>(v));
      if ((p - p.z() * ray).norm() > 1e-5) ++offRay;
    }
  EXPECT_EQ(offGrid, 0u) << "depths are Scan3dCoordinateOffset + raw x Scan3dCoordinateScale";
  EXPECT_EQ(offRay, 0u) << "points lie on the rays of the device's intrinsics";
}

TEST_F(FakeGigECamera, Capture3dDecodesCoord3dAbc32fAndSwitchesBackTo2d) {
  ASSERT_TRUE(test::startAs3dCamera(fake()));
  Camera camera(bySerial({{"pixel_format_3d", "Coord3D_ABC32f"}}), 320, 240);
  ASSERT_TRUE(camera->connect({}));
  auto frame = camera->capture3D({});
  ASSERT_TRUE(frame) << frame.error().describe();
  EXPECT_EQ(frame->cloud.width, 320u);
  EXPECT_EQ(frame->cloud.height, 240u);
  EXPECT_TRUE(frame->cloud.isConsistent());
  EXPECT_EQ(*camera->featureValue("PixelFormat"), "Coord3D_ABC32f");
  auto gray = camera->capture2D({});
  ASSERT_TRUE(gray) << "one device serves both: " << gray.error().describe();
  EXPECT_EQ(gray->gray.width, 320u);
  EXPECT_EQ(*camera->featureValue("PixelFormat"), "Mono8");
}

TEST_F(FakeGigECameraFaults, WrongPixelFormatNamesTheFormatsTheCameraOffers) {
  ASSERT_TRUE(fake().start());  // the fake camera's own description: no 3D format
  Camera camera(bySerial());
  ASSERT_TRUE(camera->connect({}));
  auto frame = camera->capture3D({});
  ASSERT_FALSE(frame) << "the fake camera has no 3D format";
  EXPECT_EQ(frame.error().code, ErrorCode::Unsupported);
  const auto& message = frame.error().message;
  EXPECT_TRUE(contains(message, "does not offer pixel format Coord3D_C16")) << message;
  EXPECT_TRUE(contains(message, "Mono8")) << "lists what it offers: " << message;
  EXPECT_TRUE(contains(message, kSerial)) << message;
  EXPECT_TRUE(camera->capture2D({})) << "the 2D service of the same device still works";
}

TEST_F(FakeGigECameraFaults, FeatureValueOutsideTheCamerasBoundsIsRefused) {
  Camera camera(bySerial({{"gain_db", 50.0}}));
  auto status = camera->connect({});
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::InvalidParameter) << status.error().describe();
  EXPECT_TRUE(contains(status.error().message, "Gain = 50 dB: it accepts 0 to 10 dB")) << status.error().message;

  Camera tooWide(bySerial({{"width", 100000}}));
  status = tooWide->connect({});
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::InvalidParameter);
  EXPECT_TRUE(contains(status.error().message, "it accepts width")) << status.error().message;
}

TEST_F(FakeGigECameraFaults, ImageSizeThatDiffersFromTheCellsIntrinsicsIsRefused) {
  nlohmann::json params = bySerial({{"width", 256}, {"height", 256}});
  Camera camera(params, 320, 240);  // cell intrinsics for 320 x 240
  ASSERT_TRUE(camera->connect({}));
  auto frame = camera->capture2D({});
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::InvalidInput);
  EXPECT_TRUE(contains(frame.error().message, "sends 256 x 256 images")) << frame.error().message;
}

TEST(GenICamCapturePlugin, RegistersOneDeviceForBothCaptureServices) {
  plugin::Registry registry;
  ASSERT_TRUE(registry.loadLibrary(PDK_CAPTURE_GENICAM_PLUGIN));
  EXPECT_NE(registry.find(ServiceType::Capture3D, "GenICamCapture"), nullptr);
  EXPECT_NE(registry.find(ServiceType::Capture2D, "GenICamCapture"), nullptr);
  auto camera = plugin::createAs<Capture3D>(registry, "GenICamCapture");
  ASSERT_TRUE(camera);
  EXPECT_NE(dynamic_cast<Capture2D*>(camera->get()), nullptr) << "one device serves both";
}

namespace pdk::test_suite {

/// The fake camera in the demo cell, its region set to the cell camera's 1280 x 1024.
Subject fakeCameraInDemoCell() {
  Subject s;
  s.label = "FakeGigECamera";
  s.plugin = "GenICamCapture";
  s.params = {{"serial", kSerial}, {"width", 1280}, {"height", 1024}};
  s.cellDir = fs::path(PDK_SOURCE_DIR) / "resources/cells/demo";
  s.pluginDirs = {fs::path(PDK_CAPTURE_GENICAM_PLUGIN).parent_path()};
  return s;
}

/// The fake camera as a 3D camera (its Scan3d intrinsics, Coord3D_C16) in the demo cell.
Subject fake3dCameraInDemoCell() {
  Subject s = fakeCameraInDemoCell();
  s.label = "Fake3dGigECamera";
  s.params = {{"serial", kSerial}, {"width", 320}, {"height", 240}, {"intrinsics", "device"}};
  s.prepare = [](Harness&, nlohmann::json&) {
    ASSERT_TRUE(capture_genicam::test::startAs3dCamera(fake()));
  };
  return s;
}

INSTANTIATE_TEST_SUITE_P(Aravis, Capture2DConformance, ::testing::Values(fakeCameraInDemoCell()),
                         SubjectName{});
INSTANTIATE_TEST_SUITE_P(Aravis, Capture3DConformance, ::testing::Values(fake3dCameraInDemoCell()),
                         SubjectName{});

}  // namespace pdk::test_suite
