#pragma once
// JSON forms used by recordings: exact poses (row-major 4x4, every double round-trips),
// intrinsics, ground-truth objects and a frame's metadata (meta.json).

#include <nlohmann/json.hpp>

#include "engine/core/camera.hpp"
#include "engine/core/frame.hpp"
#include "engine/core/json_io.hpp"

namespace pdk::io {

using Json = nlohmann::json;

/// meta.json format this engine writes and reads.
inline constexpr int kFrameFormat = 1;

/// A pose from the row-major 4x4 form of json_io::matrixJson; the bottom row must be 0 0 0 1.
Pose poseFromMatrixJson(json_io::Reader reader);

Json intrinsicsJson(const CameraIntrinsics& intrinsics);
CameraIntrinsics intrinsicsFromJson(json_io::Reader reader);

/// {"id", "pose" (4x4), "score", "visible_fraction"}: exact, unlike json_io::toJson's rpy form.
Json objectPoseJson(const ObjectPose& pose);
ObjectPose objectPoseFromJson(json_io::Reader reader);

/// Which files of a recorded frame exist (names inside the frame folder, empty when absent).
struct FrameFiles {
  std::string cloud;       ///< "cloud.pcd"
  std::string gray;        ///< "gray.png"
  std::string depthPng;    ///< "depth.png": 16-bit, 0.1 mm units (as BOP)
  std::string depthExact;  ///< "depth.tiff": 32-bit float metres, exact
  std::string mask;        ///< "mask.png": Gray16 instance mask, id + 1
};

/// meta.json of a frame: everything but the pixel and point data.
Json frameMetaJson(const Frame& frame, const FrameFiles& files);
/// Reads meta.json into `frame` (no pixel or point data) and the file names; FormatError names
/// the field.
Status frameMetaFromJson(const Json& json, Frame& frame, FrameFiles& files);

}  // namespace pdk::io
