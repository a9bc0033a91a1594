#include "plugins/localization_common/roi.hpp"

namespace pdk::plugins::localization_common {

std::optional<Roi> binRoi(const cell::Bin& bin, const Pose& worldFromCamera, double wallMargin,
                          double floorMargin, double aboveRim) {
  if (!(bin.innerSize.minCoeff() > 0)) return std::nullopt;
  Roi roi;
  // The bin pose is the centre of the inner floor, +z up out of the bin.
  const Pose boxFromCamera = bin.pose.inverse() * worldFromCamera;
  roi.rotation = boxFromCamera.linear().cast<float>();
  roi.translation = boxFromCamera.translation().cast<float>();
  const Eigen::Vector3d half = 0.5 * bin.innerSize;
  roi.min = Eigen::Vector3d(-half.x() + wallMargin, -half.y() + wallMargin, floorMargin).cast<float>();
  roi.max = Eigen::Vector3d(half.x() - wallMargin, half.y() - wallMargin,
                            bin.innerSize.z() + aboveRim)
                .cast<float>();
  return roi;
}

}  // namespace pdk::plugins::localization_common
