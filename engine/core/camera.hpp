#pragma once
// Pinhole camera intrinsics.

#include <cstddef>

#include <Eigen/Core>

namespace pdk {

/// Pinhole intrinsics in pixels; the camera looks along +Z, X right, Y down (OpenCV convention).
struct CameraIntrinsics {
  std::size_t width = 0;
  std::size_t height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;

  bool isValid() const { return width > 0 && height > 0 && fx > 0 && fy > 0; }
  /// Pixel coordinates of a point in the camera frame (z > 0).
  Eigen::Vector2d project(const Eigen::Vector3d& p) const {
    return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
  }
  /// Unit-depth ray through pixel (u, v): the point at depth z is z * ray.
  Eigen::Vector3d ray(double u, double v) const { return {(u - cx) / fx, (v - cy) / fy, 1.0}; }
};

}  // namespace pdk
