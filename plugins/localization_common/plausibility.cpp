#include "plugins/localization_common/plausibility.hpp"

#include <algorithm>

namespace pdk::plugins::localization_common {

double binPenetration(const ModelCloud& model, const Pose& worldFromModel, const cell::Bin& bin) {
  if (!(bin.innerSize.minCoeff() > 0)) return 0;
  // The bin pose is the centre of the inner floor, +z up out of the bin.
  const Pose binFromModel = bin.pose.inverse() * worldFromModel;
  const Eigen::Matrix3f r = binFromModel.linear().cast<float>();
  const Eigen::Vector3f t = binFromModel.translation().cast<float>();
  const float hx = static_cast<float>(0.5 * bin.innerSize.x());
  const float hy = static_cast<float>(0.5 * bin.innerSize.y());
  float worst = 0;
  for (const auto& m : model.points) {
    const Eigen::Vector3f p = r * m + t;
    worst = std::max({worst, -p.z(), std::abs(p.x()) - hx, std::abs(p.y()) - hy});
  }
  return worst;
}

}  // namespace pdk::plugins::localization_common
