#pragma once
// The engine's own point cloud: plugins convert to PCL or OpenCV inside their .cpp files.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace pdk {

/// A point cloud, organized (width x height, row-major, invalid points NaN) or not (height 1).
/// Coordinates are metres in the frame named by the owner (the camera frame for captures).
struct PointCloud {
  std::size_t width = 0;
  std::size_t height = 0;
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> normals;  ///< empty, or one unit normal per point
  std::vector<float> intensity;          ///< empty, or one value in [0, 1] per point

  bool empty() const { return points.empty(); }
  std::size_t size() const { return points.size(); }
  bool isOrganized() const { return height > 1; }
  bool hasNormals() const { return !normals.empty() && normals.size() == points.size(); }
  bool hasIntensity() const { return !intensity.empty() && intensity.size() == points.size(); }
  /// True when the point at `index` holds a measurement (organized clouds mark holes with NaN).
  bool isValid(std::size_t index) const { return points[index].allFinite(); }
  /// Number of points that hold a measurement.
  std::size_t validCount() const;
  /// Checks that sizes agree (width * height == points, normals and intensity sized alike).
  bool isConsistent() const;
};

}  // namespace pdk
