#include <fstream>

#include <gtest/gtest.h>

#include "engine/io/image_io.hpp"
#include "engine/io/test/test_data.hpp"

using namespace pdk;
using namespace pdk::io;
using namespace pdk::io::test;

namespace {

Image pattern(std::size_t w, std::size_t h, PixelFormat format) {
  Image image = Image::zeros(w, h, format);
  for (std::size_t i = 0; i < image.data.size(); ++i)
    image.data[i] = static_cast<std::uint8_t>((i * 37 + i / 7) % 256);
  return image;
}

}  // namespace

TEST(ImageIo, PngRoundTripsGray8Gray16AndRgb8Exactly) {
  TempDir dir("png");
  for (auto format : {PixelFormat::Gray8, PixelFormat::Gray16, PixelFormat::Rgb8}) {
    const auto image = pattern(13, 9, format);
    const auto path = dir / ("i" + std::to_string(int(format)) + ".png");
    ASSERT_TRUE(writePng(path, image));
    auto back = readPng(path);
    ASSERT_TRUE(back) << back.error().describe();
    expectSameImage(image, *back);
  }
}

TEST(ImageIo, RgbChannelsKeepTheirOrder) {
  TempDir dir("rgb");
  Image red = Image::zeros(2, 1, PixelFormat::Rgb8);
  red.data = {255, 0, 0, 0, 0, 255};
  ASSERT_TRUE(writePng(dir / "r.png", red));
  EXPECT_EQ(readPng(dir / "r.png")->data, red.data);
}

TEST(ImageIo, DepthPngHoldsTenthsOfMillimetres) {
  TempDir dir("depth");
  Image depth = Image::zeros(5, 1, PixelFormat::Depth32F);
  depth.set<float>(0, 0, 0.81234f);
  depth.set<float>(1, 0, 0.0f);
  depth.set<float>(2, 0, kNaN);
  depth.set<float>(3, 0, 7.0f);  // beyond 6.5535 m
  depth.set<float>(4, 0, 6.5535f);
  ASSERT_TRUE(writeDepthPng(dir / "d.png", depth));
  auto raw = readPng(dir / "d.png");
  ASSERT_TRUE(raw);
  ASSERT_EQ(raw->format, PixelFormat::Gray16);
  EXPECT_EQ(raw->at<std::uint16_t>(0, 0), 8123);
  EXPECT_EQ(raw->at<std::uint16_t>(1, 0), 0);
  EXPECT_EQ(raw->at<std::uint16_t>(2, 0), 0);
  EXPECT_EQ(raw->at<std::uint16_t>(3, 0), 0);
  EXPECT_EQ(raw->at<std::uint16_t>(4, 0), 65535);
  auto back = readDepthPng(dir / "d.png");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->format, PixelFormat::Depth32F);
  EXPECT_NEAR(back->at<float>(0, 0), 0.81234f, 0.5e-4f);
  EXPECT_EQ(back->at<float>(1, 0), 0.0f);
}

TEST(ImageIo, DepthTiffIsExact) {
  TempDir dir("tiff");
  Image depth = Image::zeros(31, 17, PixelFormat::Depth32F);
  for (std::size_t y = 0; y < 17; ++y)
    for (std::size_t x = 0; x < 31; ++x)
      depth.set<float>(x, y, x == y ? 0.0f : 0.7f + 1e-5f * x * y / 3.0f);
  ASSERT_TRUE(writeDepthTiff(dir / "d.tiff", depth));
  auto back = readDepthTiff(dir / "d.tiff");
  ASSERT_TRUE(back) << back.error().describe();
  expectSameImage(depth, *back);
}

TEST(ImageIo, ErrorsNameTheFileAndTheFix) {
  TempDir dir("err");
  auto missing = readPng(dir / "none.png");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::NotFound);
  std::ofstream(dir / "junk.png") << "not a png";
  auto junk = readPng(dir / "junk.png");
  ASSERT_FALSE(junk);
  EXPECT_EQ(junk.error().code, ErrorCode::FormatError);
  EXPECT_NE(junk.error().message.find("junk.png"), std::string::npos);
  auto asFloat = writePng(dir / "f.png", Image::zeros(2, 2, PixelFormat::Depth32F));
  ASSERT_FALSE(asFloat);
  EXPECT_NE(asFloat.error().message.find("depthToPng16"), std::string::npos);
  EXPECT_FALSE(readDepthPng(dir / "junk.png"));
  ASSERT_TRUE(writePng(dir / "g.png", pattern(3, 3, PixelFormat::Gray8)));
  auto notDepth = readDepthPng(dir / "g.png");
  ASSERT_FALSE(notDepth);
  EXPECT_EQ(notDepth.error().code, ErrorCode::FormatError);
}
