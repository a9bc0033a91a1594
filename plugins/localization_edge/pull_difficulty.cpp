#include "plugins/localization_edge/pull_difficulty.hpp"

#include <algorithm>
#include <cmath>

namespace pdk::plugins::localization_edge {

double pullDifficulty(const PlateFit& plate, const Frame& frame, double margin, double clearance,
                      double height) {
  const Eigen::Vector3d n = plate.normal;
  const Eigen::Vector3d l = plate.lengthAxis;
  const Eigen::Vector3d w = n.cross(l);
  const double halfL = plate.length / 2 + margin, halfW = plate.width / 2 + margin;
  std::size_t occluding = 0;
  for (const auto& p : frame.cloud.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d d = frame.worldFromCamera * p.cast<double>() - plate.topCentre;
    const double h = d.dot(n);
    if (h <= clearance || h > height) continue;
    if (std::abs(d.dot(l)) <= halfL && std::abs(d.dot(w)) <= halfW) ++occluding;
  }
  return double(occluding) / double(std::max<std::size_t>(1, plate.planePoints));
}

}  // namespace pdk::plugins::localization_edge
