#pragma once
// One capture of the cell: what perception hands to cognition.

#include <optional>
#include <string>
#include <vector>

#include "engine/core/camera.hpp"
#include "engine/core/image.hpp"
#include "engine/core/object_pose.hpp"
#include "engine/core/point_cloud.hpp"
#include "engine/core/pose.hpp"

namespace pdk {

/// Ground truth that a simulated capture knows and a real one does not.
struct GroundTruth {
  std::vector<ObjectPose> objects;  ///< every part in the bin, world frame, with visibleFraction
  Image instanceMask;               ///< Gray16: 0 = background, id + 1 = part id
};

/// A captured frame: cloud and images in the camera frame, plus where the camera was.
struct Frame {
  std::uint64_t sequence = 0;       ///< increasing number of the capture
  double timestamp = 0;             ///< seconds on the capturing service's clock
  double acquisitionSeconds = 0;    ///< time the capture took (exposure + transfer)
  CameraIntrinsics intrinsics;
  Pose worldFromCamera = Pose::Identity();
  PointCloud cloud;                 ///< organized when it comes from a 2.5D sensor
  Image gray;                       ///< Gray8 intensity image (may be empty)
  Image depth;                      ///< Depth32F in metres (may be empty)
  std::optional<GroundTruth> groundTruth;
  std::string source;               ///< implementation that produced it
};

}  // namespace pdk
