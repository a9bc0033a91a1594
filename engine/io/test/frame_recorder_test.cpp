#include <fstream>

#include <gtest/gtest.h>

#include "engine/io/frame_recorder.hpp"
#include "engine/io/test/test_data.hpp"

using namespace pdk;
using namespace pdk::io;
using namespace pdk::io::test;
namespace fs = std::filesystem;

TEST(FrameRecorder, FrameRoundTripIsIdentical) {
  TempDir dir("frame");
  const auto frame = syntheticFrame();
  ASSERT_TRUE(writeFrame(dir / "000001", frame));
  for (const char* f :
       {"meta.json", "cloud.pcd", "gray.png", "depth.png", "depth.tiff", "mask.png"})
    EXPECT_TRUE(fs::exists(dir / "000001" / f)) << f;
  auto back = readFrame(dir / "000001");
  ASSERT_TRUE(back) << back.error().describe();
  expectSameFrame(frame, *back);
}

TEST(FrameRecorder, EveryCloudEncodingRoundTripsExactly) {
  for (auto encoding : {PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed}) {
    TempDir dir("frame_enc");
    const auto frame = syntheticFrame(5, 9, 7);
    ASSERT_TRUE(writeFrame(dir / "f", frame, {encoding, true}));
    auto back = readFrame(dir / "f");
    ASSERT_TRUE(back) << back.error().describe();
    expectSameCloud(frame.cloud, back->cloud);
  }
}

TEST(FrameRecorder, WithoutExactDepthTheDepthIsWithinTheQuantisation) {
  TempDir dir("frame_png");
  const auto frame = syntheticFrame();
  ASSERT_TRUE(writeFrame(dir / "f", frame, {PcdEncoding::BinaryCompressed, false}));
  EXPECT_FALSE(fs::exists(dir / "f" / "depth.tiff"));
  auto back = readFrame(dir / "f");
  ASSERT_TRUE(back);
  ASSERT_EQ(back->depth.format, PixelFormat::Depth32F);
  for (std::size_t y = 0; y < frame.depth.height; ++y)
    for (std::size_t x = 0; x < frame.depth.width; ++x)
      EXPECT_NEAR(back->depth.at<float>(x, y), frame.depth.at<float>(x, y), 0.5e-4f + 1e-7f);
}

TEST(FrameRecorder, FramesWithoutOptionalPartsRoundTrip) {
  TempDir dir("frame_min");
  Frame f;
  f.sequence = 3;
  f.gray = Image::zeros(4, 3, PixelFormat::Gray8);  // a 2D capture: no cloud, no depth
  f.gray.data[5] = 200;
  ASSERT_TRUE(writeFrame(dir / "f", f));
  EXPECT_FALSE(fs::exists(dir / "f" / "cloud.pcd"));
  auto back = readFrame(dir / "f");
  ASSERT_TRUE(back) << back.error().describe();
  expectSameFrame(f, *back);
  EXPECT_FALSE(back->groundTruth.has_value());
}

TEST(FrameRecorder, RecorderNumbersFramesAndAppendsAfterExistingOnes) {
  TempDir dir("rec");
  {
    auto rec = FrameRecorder::open(dir / "frames");
    ASSERT_TRUE(rec) << rec.error().describe();
    for (std::uint64_t s : {10, 11}) ASSERT_TRUE(rec->record(syntheticFrame(s, 6, 4)));
    EXPECT_EQ(rec->count(), 2u);
    EXPECT_EQ(rec->lastFrameFolder().filename(), "000002");
  }
  auto rec = FrameRecorder::open(dir / "frames");
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->count(), 2u);
  ASSERT_TRUE(rec->record(syntheticFrame(12, 6, 4)));
  fs::create_directories(dir / "frames" / "notes");  // ignored: not a frame number
  auto frames = listFrames(dir / "frames");
  ASSERT_TRUE(frames);
  ASSERT_EQ(frames->size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ((*frames)[i].filename(), frameFolderName(i + 1));
    EXPECT_EQ(readFrame((*frames)[i])->sequence, 10 + i);
  }
  // A run recording (frames/ inside) lists the same frames.
  auto viaRun = listFrames(dir.path());
  ASSERT_TRUE(viaRun);
  EXPECT_EQ(viaRun->size(), 3u);
}

TEST(FrameRecorder, NoHalfWrittenFrameIsLeft) {
  TempDir dir("half");
  Frame bad = syntheticFrame();
  bad.groundTruth->instanceMask = Image::zeros(4, 4, PixelFormat::Gray8);  // wrong format
  auto rec = FrameRecorder::open(dir.path());
  ASSERT_TRUE(rec);
  auto status = rec->record(bad);
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message.find("Gray16"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir.path())) << "the failed frame left files behind";
  EXPECT_EQ(rec->count(), 0u);
  ASSERT_TRUE(writeFrame(dir / "x", syntheticFrame()));
  EXPECT_FALSE(writeFrame(dir / "x", syntheticFrame())) << "never overwrites a frame";
}

TEST(FrameRecorder, BrokenRecordingsGiveClearErrors) {
  TempDir dir("broken");
  auto missing = listFrames(dir / "nothing");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::NotFound);

  fs::create_directories(dir / "empty");
  auto noMeta = readFrame(dir / "empty");
  ASSERT_FALSE(noMeta);
  EXPECT_NE(noMeta.error().message.find("not a recorded frame"), std::string::npos);

  ASSERT_TRUE(writeFrame(dir / "f", syntheticFrame()));
  std::ofstream(dir / "f" / "meta.json") << R"({"format": 1, "sequence": "x"})";
  auto badMeta = readFrame(dir / "f");
  ASSERT_FALSE(badMeta);
  EXPECT_EQ(badMeta.error().code, ErrorCode::FormatError);
  EXPECT_NE(badMeta.error().message.find("sequence"), std::string::npos) << badMeta.error().message;

  ASSERT_TRUE(writeFrame(dir / "g", syntheticFrame()));
  fs::remove(dir / "g" / "cloud.pcd");
  auto noCloud = readFrame(dir / "g");
  ASSERT_FALSE(noCloud);
  EXPECT_EQ(noCloud.error().code, ErrorCode::NotFound);
  EXPECT_NE(noCloud.error().message.find("cloud.pcd"), std::string::npos);
}
