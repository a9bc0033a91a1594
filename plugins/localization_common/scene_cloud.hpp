#pragma once
// The scene as localizers use it: the frame's valid points inside the ROI, in the camera frame,
// with unit normals (stored ones renormalised, missing ones estimated), at two resolutions; and
// the depth view that verification projects model points into.

#include <optional>
#include <stop_token>
#include <vector>

#include <Eigen/Core>

#include "engine/core/error.hpp"
#include "engine/core/frame.hpp"
#include "plugins/localization_common/roi.hpp"

namespace pdk::plugins::localization_common {

/// Oriented points, camera frame, metres.
struct OrientedPoints {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> normals;  ///< unit, facing the camera
  bool empty() const { return points.empty(); }
  std::size_t size() const { return points.size(); }
};

/// How the scene is prepared.
struct SceneOptions {
  double fineSpacing = 0.002;    ///< m: voxel edge of the fine cloud (ICP, verification)
  double coarseSpacing = 0.007;  ///< m: voxel edge of the coarse cloud (voting)
  double normalRadius = 0.004;   ///< m: neighbourhood for estimated normals
  std::optional<Roi> roi;        ///< crop; none = every valid point
  int threads = 1;               ///< for the voxel grids and the normals
  /// True: one sensor at the origin saw the scene, every normal is turned towards it. False
  /// (views merged): stored normals are kept as they are (each view's own orientation) and only
  /// estimated ones are turned towards the origin, which then is a point most of the surface
  /// faces (the caller puts the camera frame there).
  bool sensorAtOrigin = true;
};

/// The prepared scene.
struct Scene {
  OrientedPoints fine;
  OrientedPoints coarse;
  std::size_t pointsInRoi = 0;  ///< valid frame points inside the ROI
};

/// Checks the frame's cloud (InvalidInput when it is empty, inconsistent or has no valid point)
/// and prepares it. Aborted when `stop` is requested. An empty ROI gives an empty scene, not an
/// error: there is nothing to find in it.
Result<Scene> prepareScene(const Frame& frame, const SceneOptions& options, std::stop_token stop);

/// Voxel average of oriented points (normals averaged and renormalised when given), voxels in
/// (x, y, z) order whatever the thread count.
OrientedPoints voxelDownsample(const std::vector<Eigen::Vector3f>& points,
                               const std::vector<Eigen::Vector3f>& normals, double spacing,
                               int threads = 1);

/// Unit normals by PCA over neighbours within `radius`, turned towards `viewpoint`, on `threads`
/// threads.
std::vector<Eigen::Vector3f> estimateNormals(const std::vector<Eigen::Vector3f>& points,
                                             double radius, const Eigen::Vector3f& viewpoint,
                                             int threads = 1);

/// Measured depth per pixel, from the frame's organized cloud or depth image.
class DepthView {
 public:
  /// nullopt when the frame has neither an organized cloud matching its intrinsics nor a depth
  /// image (verification then falls back to nearest-neighbour support only).
  static std::optional<DepthView> fromFrame(const Frame& frame);
  /// Depth (m) at pixel (u, v); 0 when unknown or outside.
  float depth(int u, int v) const {
    if (u < 0 || v < 0 || u >= static_cast<int>(k_.width) || v >= static_cast<int>(k_.height))
      return 0.0f;
    return z_[static_cast<std::size_t>(v) * k_.width + static_cast<std::size_t>(u)];
  }
  const CameraIntrinsics& intrinsics() const { return k_; }
  /// True when the depth image came with an unorganized cloud (rendered from its points, as
  /// `pdk localize` does for a file): verification then takes support from the scene points
  /// near the model and only free space and occlusion from the pixels.
  bool pointSupport() const { return pointSupport_; }

 private:
  CameraIntrinsics k_;
  bool pointSupport_ = false;
  std::vector<float> z_;
};

}  // namespace pdk::plugins::localization_common
