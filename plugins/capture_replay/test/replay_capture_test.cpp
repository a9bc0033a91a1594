#include <gtest/gtest.h>

#include "engine/io/frame_recorder.hpp"
#include "engine/io/test/test_data.hpp"
#include "engine/params/schema.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/sim/simulated_cell.hpp"
#include "plugins/capture_replay/replay_capture.hpp"

using namespace pdk;
using namespace pdk::io::test;
using pdk::capture_replay::ReplayCapture;
namespace fs = std::filesystem;

namespace {

/// Records `n` synthetic frames (sequence 101, 102, ...) into `folder`.
std::vector<Frame> record(const fs::path& folder, int n) {
  auto recorder = io::FrameRecorder::open(folder);
  EXPECT_TRUE(recorder);
  std::vector<Frame> frames;
  for (int i = 0; i < n; ++i) {
    frames.push_back(syntheticFrame(101 + i, 10, 8));
    EXPECT_TRUE(recorder->record(frames.back()));
  }
  return frames;
}

Status configure(ReplayCapture& camera, nlohmann::json params, const ServiceContext& context = {}) {
  const auto schema = ReplayCapture::schema();
  const auto issues = params::validate(schema, params);
  EXPECT_TRUE(issues.empty()) << params::describe(issues);
  return camera.configure(params::withDefaults(schema, params), context);
}

}  // namespace

TEST(ReplayCapture, PluginRegistersForBothCaptureServices) {
  plugin::Registry registry;
  ASSERT_TRUE(registry.loadLibrary(PDK_CAPTURE_REPLAY_PLUGIN));
  EXPECT_NE(registry.find(ServiceType::Capture3D, "ReplayCapture"), nullptr);
  EXPECT_NE(registry.find(ServiceType::Capture2D, "ReplayCapture"), nullptr);
  auto camera = plugin::createAs<Capture3D>(registry, "ReplayCapture");
  ASSERT_TRUE(camera);
  EXPECT_NE(dynamic_cast<Capture2D*>(camera->get()), nullptr) << "one device serves both";
}

TEST(ReplayCapture, PlaysRecordedFramesInOrderIdentically) {
  TempDir dir("replay");
  const auto recorded = record(dir / "frames", 3);
  ReplayCapture camera;
  ASSERT_TRUE(configure(camera, {{"folder", (dir / "frames").string()}}));
  ASSERT_TRUE(camera.connect({}));
  EXPECT_EQ(camera.frameCount(), 3u);
  for (int i = 0; i < 3; ++i) {
    auto frame = camera.capture3D({});
    ASSERT_TRUE(frame) << frame.error().describe();
    EXPECT_EQ(frame->sequence, static_cast<std::uint64_t>(i + 1)) << "sequence follows the replay";
    Frame expected = recorded[static_cast<std::size_t>(i)];
    expected.sequence = frame->sequence;
    expectSameFrame(expected, *frame);
  }
  auto end = camera.capture3D({});
  ASSERT_FALSE(end);
  EXPECT_EQ(end.error().code, ErrorCode::NotFound);
  EXPECT_EQ(end.error().message, "no more recorded frames (3 played); enable loop or record more");
}

TEST(ReplayCapture, LoopWrapsAndStartIndexSkips) {
  TempDir dir("replay_loop");
  const auto recorded = record(dir.path(), 3);
  ReplayCapture camera;
  ASSERT_TRUE(
      configure(camera, {{"folder", dir.path().string()}, {"loop", true}, {"start_index", 1}}));
  ASSERT_TRUE(camera.connect({}));
  const std::vector<std::uint64_t> expected{102, 103, 101, 102, 103, 101};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    auto frame = camera.capture3D({});
    ASSERT_TRUE(frame) << frame.error().describe();
    EXPECT_EQ(frame->sequence, i + 1);
    EXPECT_EQ(frame->gray.data, recorded[expected[i] - 101].gray.data) << "frame " << i;
  }
  // Reconnecting rewinds to start_index.
  camera.disconnect();
  ASSERT_TRUE(camera.connect({}));
  EXPECT_EQ(camera.capture3D({})->gray.data, recorded[1].gray.data);
}

TEST(ReplayCapture, FolderIsResolvedAgainstTheDataFolder) {
  TempDir dir("replay_rel");
  record(dir / "frames", 2);
  ServiceContext context;
  context.dataDir = dir.path();
  ReplayCapture camera;
  ASSERT_TRUE(configure(camera, {{"folder", "frames"}}, context));
  EXPECT_EQ(camera.frameCount(), 2u);
  // A `pdk run --record` folder (frames/ inside) works too.
  ReplayCapture run;
  ASSERT_TRUE(configure(run, {{"folder", "."}}, context));
  EXPECT_EQ(run.frameCount(), 2u);
}

TEST(ReplayCapture, EmptyOrMissingFoldersAreClearErrorsAtConfigure) {
  TempDir dir("replay_empty");
  ReplayCapture camera;
  auto empty = configure(camera, {{"folder", dir.path().string()}});
  ASSERT_FALSE(empty);
  EXPECT_EQ(empty.error().code, ErrorCode::NotFound);
  EXPECT_NE(empty.error().message.find("no recorded frames"), std::string::npos)
      << empty.error().message;
  auto missing = configure(camera, {{"folder", (dir / "none").string()}});
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("does not exist"), std::string::npos);
  EXPECT_FALSE(camera.connect({})) << "never configured";

  record(dir.path(), 2);
  auto past = configure(camera, {{"folder", dir.path().string()}, {"start_index", 2}});
  ASSERT_FALSE(past);
  EXPECT_EQ(past.error().code, ErrorCode::InvalidParameter);

  ASSERT_TRUE(configure(camera, {{"folder", dir.path().string()}}));
  fs::remove_all(dir / "000001");
  fs::remove_all(dir / "000002");
  auto gone = camera.connect({});
  ASSERT_FALSE(gone);
  EXPECT_EQ(gone.error().code, ErrorCode::NotFound);
}

TEST(ReplayCapture, Capture2DGivesTheImageAndGroundTruthReachesTheSimulation) {
  TempDir dir("replay_2d");
  const auto recorded = record(dir.path(), 1);
  ServiceContext context;
  context.simulation = std::make_shared<sim::SimulatedCell>();
  ReplayCapture camera;
  ASSERT_TRUE(configure(camera, {{"folder", dir.path().string()}}, context));
  EXPECT_FALSE(camera.capture2D({})) << "not connected";
  ASSERT_TRUE(camera.connect({}));
  auto frame = camera.capture2D({});
  ASSERT_TRUE(frame);
  EXPECT_TRUE(frame->cloud.empty());
  EXPECT_TRUE(frame->depth.empty());
  EXPECT_EQ(frame->gray.data, recorded[0].gray.data);
  ASSERT_TRUE(frame->groundTruth);
  const auto parts = context.simulation->parts();
  ASSERT_EQ(parts.size(), recorded[0].groundTruth->objects.size());
  EXPECT_EQ(parts[1].id, recorded[0].groundTruth->objects[1].id);
  EXPECT_TRUE(parts[1].pose.isApprox(recorded[0].groundTruth->objects[1].pose));
}

TEST(ReplayCapture, ACancelledCaptureIsAborted) {
  TempDir dir("replay_stop");
  record(dir.path(), 1);
  ReplayCapture camera;
  ASSERT_TRUE(configure(camera, {{"folder", dir.path().string()}}));
  ASSERT_TRUE(camera.connect({}));
  std::stop_source stop;
  stop.request_stop();
  auto frame = camera.capture3D(stop.get_token());
  ASSERT_FALSE(frame);
  EXPECT_EQ(frame.error().code, ErrorCode::Aborted);
}
