#pragma once
// The frame `pdk localize` hands the localizer for a cloud file: the cloud re-expressed in the
// frame of the sensor that measured it (engine/io/sensor_view.hpp), found from what the file and
// the user say, or estimated.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/core/frame.hpp"
#include "engine/io/sensor_view.hpp"

namespace pdk::cli {

/// --viewpoint: auto (from the file, or estimated), none (views merged), or a position.
struct ViewpointChoice {
  enum class Kind { Auto, None, Position } kind = Kind::Auto;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, scene frame
};

/// Parses "auto", "none" or "X,Y,Z" (in `toMetres` units); InvalidParameter otherwise.
Result<ViewpointChoice> parseViewpoint(const std::string& text, double toMetres);

/// The frames to try, best guess first, and how the sensor was found. Where nothing says where
/// the sensor was there are up to three: the cloud's origin looking along +z (when the cloud lies
/// in front of it) and the estimated sensor on either side of the view axis (a single view does
/// not tell from which side it was seen).
struct SceneFrames {
  std::vector<Frame> frames;
  std::vector<io::SensorView> views;  ///< one per frame
  bool singleView = true;             ///< false: --viewpoint none
};

/// `cloud` in metres, read from `path` (its PCD VIEWPOINT is in `toMetres` units).
Result<SceneFrames> sceneFrames(const PointCloud& cloud, const std::filesystem::path& path,
                                double toMetres, const ViewpointChoice& choice);

}  // namespace pdk::cli
