#include <fstream>

#include <gtest/gtest.h>

#include "engine/io/frame_recorder.hpp"
#include "engine/io/run_recorder.hpp"
#include "engine/io/test/test_data.hpp"

using namespace pdk;
using namespace pdk::io;
using namespace pdk::io::test;
using pipeline::Event;
using pipeline::EventType;

namespace {

std::vector<nlohmann::json> readLines(const std::filesystem::path& path) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

}  // namespace

TEST(RunRecorder, RecordsFramesAndOneJsonLinePerEvent) {
  TempDir dir("run");
  auto recorder = RunRecorder::open(dir.path());
  ASSERT_TRUE(recorder) << recorder.error().describe();
  auto observer = (*recorder)->observer();

  const auto frame = std::make_shared<const Frame>(syntheticFrame(1));
  Event started{.type = EventType::CycleStarted, .cycle = 1, .simTime = 0.5};
  Event captured{.type = EventType::FrameCaptured, .cycle = 1, .simTime = 0.8};
  captured.frame = frame;
  Event poses{.type = EventType::PosesFound, .cycle = 1, .simTime = 1.0};
  poses.poses = frame->groundTruth->objects;
  Event step{.type = EventType::StepExecuted, .cycle = 1, .simTime = 2.5};
  step.step = "pre-pick";
  step.seconds = 1.25;
  Event fault{.type = EventType::Fault, .cycle = 1, .simTime = 3.0};
  fault.message = "reset the robot";
  fault.error = Error{ErrorCode::HardwareFault, "drive 3 overheated"};
  for (const auto* e : {&started, &captured, &poses, &step, &fault}) observer(*e);
  observer(captured);  // a second frame
  (*recorder)->flush();

  EXPECT_EQ((*recorder)->framesRecorded(), 2u);
  EXPECT_EQ((*recorder)->eventsRecorded(), 6u);
  EXPECT_FALSE((*recorder)->error());

  const auto lines = readLines(dir / "events.jsonl");
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines[0]["type"], "cycle_started");
  EXPECT_EQ(lines[0]["cycle"], 1);
  EXPECT_EQ(lines[0]["sim_time"], 0.5);
  EXPECT_EQ(lines[1]["type"], "frame_captured");
  EXPECT_EQ(lines[1]["frame"]["folder"], "frames/000001");
  EXPECT_EQ(lines[1]["frame"]["sequence"], 1);
  EXPECT_EQ(lines[2]["poses"].size(), frame->groundTruth->objects.size());
  EXPECT_EQ(lines[3]["step"], "pre-pick");
  EXPECT_EQ(lines[3]["seconds"], 1.25);
  EXPECT_EQ(lines[4]["error"]["code"], "hardware_fault");
  EXPECT_EQ(lines[4]["message"], "reset the robot");
  EXPECT_EQ(lines[5]["frame"]["folder"], "frames/000002");

  auto replayed = readFrame(dir / "frames" / "000001");
  ASSERT_TRUE(replayed);
  expectSameFrame(*frame, *replayed);
}

TEST(RunRecorder, AnUnwritableFolderIsAClearError) {
  TempDir dir("run_bad");
  std::ofstream(dir / "file") << "x";
  auto recorder = RunRecorder::open(dir / "file" / "sub");
  ASSERT_FALSE(recorder);
  EXPECT_NE(recorder.error().message.find("recording folder"), std::string::npos);
}

TEST(RunRecorder, AFrameThatCannotBeRecordedIsReportedAndTheRunGoesOn) {
  TempDir dir("run_err");
  auto recorder = *RunRecorder::open(dir.path());
  Frame bad = syntheticFrame();
  bad.cloud.points.pop_back();  // inconsistent cloud
  Event e{.type = EventType::FrameCaptured};
  e.frame = std::make_shared<const Frame>(bad);
  recorder->onEvent(e);
  recorder->flush();
  ASSERT_TRUE(recorder->error());
  EXPECT_EQ(recorder->framesRecorded(), 0u);
  EXPECT_EQ(recorder->eventsRecorded(), 1u);
  const auto lines = readLines(dir / "events.jsonl");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_TRUE(lines[0]["frame"].contains("record_error"));
}

TEST(RunRecorder, WritesInOrderWhileTheRunGoesOnAndFinishesOnDestruction) {
  TempDir dir("run_async");
  {
    auto recorder = *RunRecorder::open(dir.path(), {}, 1);  // at most one frame waits
    auto observer = recorder->observer();
    recorder.reset();  // the observer keeps it alive
    for (int i = 1; i <= 5; ++i) {
      Event e{.type = EventType::FrameCaptured, .cycle = i};
      e.frame = std::make_shared<const Frame>(syntheticFrame(static_cast<std::uint64_t>(i), 8, 6));
      observer(e);
      observer(Event{.type = EventType::CycleFinished, .cycle = i, .message = "picked"});
    }
  }  // the last owner goes: everything queued is written first
  const auto lines = readLines(dir / "events.jsonl");
  ASSERT_EQ(lines.size(), 10u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(lines[2 * i]["frame"]["sequence"], i + 1);
    EXPECT_EQ(lines[2 * i]["frame"]["folder"],
              "frames/" + frameFolderName(static_cast<std::size_t>(i + 1)));
    EXPECT_EQ(lines[2 * i + 1]["type"], "cycle_finished");
    EXPECT_EQ(
        readFrame(dir / "frames" / frameFolderName(static_cast<std::size_t>(i + 1)))->sequence,
        static_cast<std::uint64_t>(i + 1));
  }
}
