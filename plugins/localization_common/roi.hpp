#pragma once
// The region of interest of a localizer: the bin's inner volume, as a box in the camera frame.

#include <optional>

#include <Eigen/Core>

#include "engine/cell/cell.hpp"
#include "engine/core/pose.hpp"

namespace pdk::plugins::localization_common {

/// An oriented box: points p with min <= rotation * p + translation <= max are inside (the
/// transform is box from camera, in float: the test runs for every point of a frame).
struct Roi {
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  Eigen::Vector3f translation = Eigen::Vector3f::Zero();
  Eigen::Vector3f min = Eigen::Vector3f::Constant(-1e9f);
  Eigen::Vector3f max = Eigen::Vector3f::Constant(1e9f);

  bool contains(const Eigen::Vector3f& cameraPoint) const {
    const Eigen::Vector3f q = rotation * cameraPoint + translation;
    return (q.array() >= min.array()).all() && (q.array() <= max.array()).all();
  }
};

/// The bin's inner volume seen from the camera, shrunk by `wallMargin` m from the walls and
/// starting `floorMargin` m above the floor (so wall and floor points are cut), reaching
/// `aboveRim` m above the rim (parts of a full pile stick out). nullopt when the cell has no bin
/// (an inner size that is not positive), where nothing is cropped.
std::optional<Roi> binRoi(const cell::Bin& bin, const Pose& worldFromCamera, double wallMargin,
                          double floorMargin, double aboveRim);

}  // namespace pdk::plugins::localization_common
