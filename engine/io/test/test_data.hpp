#pragma once
// Synthetic clouds and frames for the pdk_io tests, and bitwise comparisons.

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "engine/core/frame.hpp"

namespace pdk::io::test {

inline constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// A fresh empty folder under the system temp folder, removed at destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& name) {
    path_ = std::filesystem::temp_directory_path() /
            ("pdk_io_" + name + "_" +
             std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// An organized w x h cloud looking at a tilted plane, with NaN holes, unit normals (NaN at the
/// holes) and intensity. Values are irregular floats, so a lossy format would show.
inline PointCloud organizedCloud(std::size_t w = 16, std::size_t h = 12, bool normals = true,
                                 bool intensity = true, unsigned seed = 3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  PointCloud c;
  c.width = w;
  c.height = h;
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const bool hole = (x * 7 + y * 3) % 11 == 0;
      Eigen::Vector3f p(0.0013f * x - 0.01f + 1e-4f * u(rng), 0.0011f * y - 0.007f,
                        0.8f + 0.01f * u(rng));
      c.points.push_back(hole ? Eigen::Vector3f::Constant(kNaN) : p);
      if (normals) {
        Eigen::Vector3f n(0.2f * u(rng), 0.2f * u(rng), -1.0f);
        c.normals.push_back(hole ? Eigen::Vector3f::Constant(kNaN)
                                 : Eigen::Vector3f(n.normalized()));
      }
      if (intensity) c.intensity.push_back(hole ? 0.0f : 0.5f + 0.4f * u(rng));
    }
  return c;
}

/// Bitwise equality of floats (NaN equals NaN with the same payload).
inline bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; }

inline void expectSameCloud(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.normals.size(), b.normals.size());
  ASSERT_EQ(a.intensity.size(), b.intensity.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(sameBits(a.points[i][k], b.points[i][k]))
          << "point " << i << " axis " << k << ": " << a.points[i][k] << " vs " << b.points[i][k];
      if (!a.normals.empty())
        ASSERT_TRUE(sameBits(a.normals[i][k], b.normals[i][k])) << "normal " << i << " axis " << k;
    }
    if (!a.intensity.empty())
      ASSERT_TRUE(sameBits(a.intensity[i], b.intensity[i])) << "intensity " << i;
  }
}

inline void expectSameImage(const Image& a, const Image& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.format, b.format);
  EXPECT_TRUE(a.data == b.data);
}

/// A frame as a simulated capture gives it: organized cloud, gray, depth, ground truth and mask.
inline Frame syntheticFrame(std::uint64_t sequence = 42, std::size_t w = 16, std::size_t h = 12) {
  Frame f;
  f.sequence = sequence;
  f.timestamp = 12.345678901234567;
  f.acquisitionSeconds = 0.3141592653589793;
  f.source = "VirtualCapture";
  f.intrinsics.width = w;
  f.intrinsics.height = h;
  f.intrinsics.fx = 2200.0 / 3.0;
  f.intrinsics.fy = 2201.0 / 7.0;
  f.intrinsics.cx = (w - 1) / 2.0;
  f.intrinsics.cy = (h - 1) / 2.0;
  f.worldFromCamera = Pose::Identity();
  f.worldFromCamera.linear() =
      Eigen::AngleAxisd(3.0, Eigen::Vector3d(0.1, 1.0, 0.2).normalized()).toRotationMatrix();
  f.worldFromCamera.translation() = Eigen::Vector3d(1.05, 0.0123456789, 1.75);
  f.cloud = organizedCloud(w, h, true, true, static_cast<unsigned>(sequence));
  f.gray = Image::zeros(w, h, PixelFormat::Gray8);
  f.depth = Image::zeros(w, h, PixelFormat::Depth32F);
  GroundTruth gt;
  gt.instanceMask = Image::zeros(w, h, PixelFormat::Gray16);
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const std::size_t i = y * w + x;
      f.gray.set<std::uint8_t>(x, y, static_cast<std::uint8_t>((x * 31 + y * 17 + sequence) % 256));
      if (f.cloud.isValid(i)) f.depth.set<float>(x, y, f.cloud.points[i].z());
      if (x < w / 2) gt.instanceMask.set<std::uint16_t>(x, y, y < h / 2 ? 1 : 4);  // ids 0 and 3
    }
  for (int id : {0, 3, 7}) {
    ObjectPose o;
    o.id = id;
    o.pose = Pose::Identity();
    o.pose.linear() =
        Eigen::AngleAxisd(0.3 * id + 0.1, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    o.pose.translation() = Eigen::Vector3d(1.0 + 0.01 * id, -0.02 * id, 0.45);
    o.score = 1.0;
    o.visibleFraction = id == 7 ? 0.0 : 0.5 + 0.1 * id;
    gt.objects.push_back(o);
  }
  f.groundTruth = gt;
  return f;
}

inline void expectSameFrame(const Frame& a, const Frame& b) {
  EXPECT_EQ(a.sequence, b.sequence);
  EXPECT_EQ(a.timestamp, b.timestamp);
  EXPECT_EQ(a.acquisitionSeconds, b.acquisitionSeconds);
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.intrinsics.width, b.intrinsics.width);
  EXPECT_EQ(a.intrinsics.height, b.intrinsics.height);
  EXPECT_EQ(a.intrinsics.fx, b.intrinsics.fx);
  EXPECT_EQ(a.intrinsics.fy, b.intrinsics.fy);
  EXPECT_EQ(a.intrinsics.cx, b.intrinsics.cx);
  EXPECT_EQ(a.intrinsics.cy, b.intrinsics.cy);
  EXPECT_TRUE(a.worldFromCamera.matrix() == b.worldFromCamera.matrix());
  expectSameCloud(a.cloud, b.cloud);
  expectSameImage(a.gray, b.gray);
  expectSameImage(a.depth, b.depth);
  ASSERT_EQ(a.groundTruth.has_value(), b.groundTruth.has_value());
  if (!a.groundTruth) return;
  ASSERT_EQ(a.groundTruth->objects.size(), b.groundTruth->objects.size());
  for (std::size_t i = 0; i < a.groundTruth->objects.size(); ++i) {
    const auto& oa = a.groundTruth->objects[i];
    const auto& ob = b.groundTruth->objects[i];
    EXPECT_EQ(oa.id, ob.id);
    EXPECT_TRUE(oa.pose.matrix() == ob.pose.matrix());
    EXPECT_EQ(oa.score, ob.score);
    EXPECT_EQ(oa.visibleFraction, ob.visibleFraction);
  }
  expectSameImage(a.groundTruth->instanceMask, b.groundTruth->instanceMask);
}

}  // namespace pdk::io::test
