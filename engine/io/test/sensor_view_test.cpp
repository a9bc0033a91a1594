// Where the sensor of a cloud file was: a pinhole fit of organized clouds in any frame, the PCD
// VIEWPOINT, the estimate for unorganized clouds, and the frame re-expressed in the sensor's.

#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/io/pcd_header.hpp"
#include "engine/io/sensor_view.hpp"

using namespace pdk;
using namespace pdk::io;

namespace {

CameraIntrinsics camera() {
  CameraIntrinsics k;
  k.width = 200;
  k.height = 150;
  k.fx = 180;
  k.fy = 182;
  k.cx = 101.5;
  k.cy = 73.25;
  return k;
}

/// A range image of a ball (r 0.1 m at 0.9 m) on a floor 1.0 m away, tilted 10 deg, in the
/// camera frame; the corners of the image see nothing (NaN).
PointCloud rangeImage() {
  const auto k = camera();
  PointCloud c;
  c.width = k.width;
  c.height = k.height;
  const Eigen::Vector3d centre(0.02, -0.01, 0.9);
  const Eigen::Vector3d floorNormal =
      Eigen::AngleAxisd(10 * std::numbers::pi / 180, Eigen::Vector3d::UnitX()) * Eigen::Vector3d(0, 0, -1);
  for (std::size_t v = 0; v < k.height; ++v)
    for (std::size_t u = 0; u < k.width; ++u) {
      const Eigen::Vector3d ray = k.ray(double(u), double(v));
      Eigen::Vector3f p = Eigen::Vector3f::Constant(NAN);
      const Eigen::Vector3d d = ray.normalized();
      const double b = d.dot(centre), disc = b * b - (centre.squaredNorm() - 0.01);
      if (disc >= 0) {
        p = (d * (b - std::sqrt(disc))).cast<float>();
      } else {
        // floor: n.x = n.(0,0,1)
        const double s = floorNormal.dot(Eigen::Vector3d(0, 0, 1)) / floorNormal.dot(ray);
        if (u > 10 || v > 10) p = (s * ray).cast<float>();
      }
      c.points.push_back(p);
    }
  return c;
}

Pose someFrame() {
  Pose p = Pose::Identity();
  p.linear() = (Eigen::AngleAxisd(2.5, Eigen::Vector3d(0.3, -0.8, 0.5).normalized()))
                   .toRotationMatrix();
  p.translation() = Eigen::Vector3d(0.4, -1.1, 0.7);
  return p;
}

PointCloud transformed(const PointCloud& c, const Pose& p) {
  PointCloud out = c;
  for (auto& q : out.points)
    if (q.allFinite()) q = (p * q.cast<double>()).cast<float>();
  return out;
}

PointCloud unorganized(const PointCloud& c) {
  PointCloud out;
  for (const auto& q : c.points)
    if (q.allFinite()) out.points.push_back(q);
  out.width = out.points.size();
  out.height = 1;
  return out;
}

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

}  // namespace

TEST(SensorView, FitsThePinholeCameraOfAnOrganizedCloudInAnyFrame) {
  const Pose cloudFromSensor = someFrame();
  const auto view = fitPinholeCamera(transformed(rangeImage(), cloudFromSensor));
  ASSERT_TRUE(view.has_value());
  EXPECT_EQ(view->source, "fitted");
  EXPECT_LT((view->cloudFromSensor.translation() - cloudFromSensor.translation()).norm(), 1e-4);
  EXPECT_LT(angleBetween(view->cloudFromSensor.linear(), cloudFromSensor.linear()), 1e-4);
  ASSERT_TRUE(view->intrinsics.has_value());
  EXPECT_NEAR(view->intrinsics->fx, camera().fx, 0.05);
  EXPECT_NEAR(view->intrinsics->fy, camera().fy, 0.05);
  EXPECT_NEAR(view->intrinsics->cx, camera().cx, 0.05);
  EXPECT_NEAR(view->intrinsics->cy, camera().cy, 0.05);
}

TEST(SensorView, NoCameraFitsAMirroredOrAnUnorganizedCloud) {
  PointCloud mirrored = rangeImage();
  for (auto& p : mirrored.points) std::swap(p.y(), p.z());  // a left-handed frame
  EXPECT_FALSE(fitPinholeCamera(mirrored).has_value());
  EXPECT_FALSE(fitPinholeCamera(unorganized(rangeImage())).has_value());
}

TEST(SensorView, FrameSeenFromTheFittedCameraIsTheOriginalRangeImage) {
  const PointCloud original = rangeImage();
  const Pose cloudFromSensor = someFrame();
  const PointCloud moved = transformed(original, cloudFromSensor);
  const Frame frame = frameSeenFrom(moved, *fitPinholeCamera(moved));
  ASSERT_EQ(frame.cloud.size(), original.size());
  EXPECT_EQ(frame.cloud.width, original.width);
  for (std::size_t i = 0; i < original.size(); ++i) {
    if (!original.points[i].allFinite()) {
      EXPECT_FALSE(frame.cloud.points[i].allFinite());
      continue;
    }
    ASSERT_LT((frame.cloud.points[i] - original.points[i]).norm(), 2e-5f) << i;
  }
  EXPECT_LT((frame.worldFromCamera.translation() - cloudFromSensor.translation()).norm(), 1e-4);
}

TEST(SensorView, AnUnorganizedCloudGetsADepthImageOfItsNearestPoints) {
  SensorView view;
  view.source = "origin";
  const Frame frame = frameSeenFrom(unorganized(rangeImage()), view);
  ASSERT_TRUE(frame.intrinsics.isValid());
  ASSERT_EQ(frame.depth.width, frame.intrinsics.width);
  std::size_t filled = 0, agree = 0;
  for (const auto& p : frame.cloud.points) {
    const auto uv = frame.intrinsics.project(p.cast<double>());
    const float d = frame.depth.at<float>(static_cast<std::size_t>(std::lround(uv.x())),
                                          static_cast<std::size_t>(std::lround(uv.y())));
    if (d > 0) ++filled;
    if (std::abs(d - p.z()) < 0.01f) ++agree;
  }
  // Every point lands on a pixel that holds a depth, and nearly all of them on their own
  // surface (the ball's outline mixes ball and floor in one pixel).
  EXPECT_EQ(filled, frame.cloud.size());
  EXPECT_GT(agree, frame.cloud.size() * 95 / 100);
}

TEST(SensorView, TheCameraSeesItsOwnCloudBetterThanAViewpointBesideIt) {
  const PointCloud c = unorganized(rangeImage());
  Pose beside = Pose::Identity();
  beside.translation() = Eigen::Vector3d(2, 0, 0.9);
  beside.linear() = Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const double own = viewScore(c, Pose::Identity());
  EXPECT_GT(own, 0.9);
  EXPECT_LT(viewScore(c, beside), own - 0.3);
}

TEST(SensorView, EstimatesTheViewAxisOfAnUnorganizedCloudAndPutsTheSensorsSideFirst) {
  const Pose cloudFromSensor = someFrame();
  const auto candidates = estimateSensor(unorganized(transformed(rangeImage(), cloudFromSensor)));
  const Eigen::Vector3d trueAxis = cloudFromSensor.linear().col(2);
  const Eigen::Vector3d axis = candidates[0].cloudFromSensor.linear().col(2);
  EXPECT_EQ(candidates[0].source, "estimated");
  // The view axis within 15 deg, the sensor on its own side, and the other candidate mirrored.
  EXPECT_GT(axis.dot(trueAxis), std::cos(15 * std::numbers::pi / 180));
  EXPECT_LT(candidates[1].cloudFromSensor.linear().col(2).dot(trueAxis), -0.9);
}

TEST(SensorView, ReadsThePcdViewpointAndIgnoresTheDefaultOne) {
  const auto dir = std::filesystem::temp_directory_path() / "pdk_sensor_view_test";
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& viewpoint) {
    std::ofstream(dir / name) << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                 "WIDTH 1\nHEIGHT 1\n" << viewpoint << "POINTS 1\nDATA ascii\n0 0 1\n";
    return dir / name;
  };
  const auto given = readPcdViewpoint(write("given.pcd", "VIEWPOINT 100 -20 1350 0 1 0 0\n"), 1e-3);
  ASSERT_TRUE(given.has_value());
  ASSERT_TRUE(given->has_value());
  EXPECT_LT(((*given)->translation() - Eigen::Vector3d(0.1, -0.02, 1.35)).norm(), 1e-9);
  EXPECT_LT(angleBetween((*given)->linear(),
                         Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix()),
            1e-9);
  const auto defaults = readPcdViewpoint(write("default.pcd", "VIEWPOINT 0 0 0 1 0 0 0\n"));
  ASSERT_TRUE(defaults.has_value());
  EXPECT_FALSE(defaults->has_value());
  const auto bad = readPcdViewpoint(write("bad.pcd", "VIEWPOINT 0 0 0 2 0 0 0\n"));
  ASSERT_FALSE(bad.has_value());
  EXPECT_NE(bad.error().message.find("--viewpoint"), std::string::npos);
  std::filesystem::remove_all(dir);
}
