#include "engine/geometry/pose_error.hpp"

#include <algorithm>
#include <limits>

namespace pdk::geometry {

double mssd(const Pose& estimate, const Pose& truth, const std::vector<Eigen::Vector3d>& vertices,
            const std::vector<Pose>& symmetries) {
  double best = std::numeric_limits<double>::infinity();
  auto tryOne = [&](const Pose& symmetry) {
    const Pose t = truth * symmetry;
    double worst = 0;
    for (const auto& v : vertices) {
      worst = std::max(worst, (estimate * v - t * v).norm());
      if (worst >= best) return;  // cannot beat the best symmetry any more
    }
    best = std::min(best, worst);
  };
  tryOne(Pose::Identity());
  for (const auto& s : symmetries) tryOne(s);
  return best;
}

}  // namespace pdk::geometry
