#include "engine/geometry/pose_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>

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

std::vector<Pose> symmetryTransforms(const cell::Symmetry& symmetry) {
  std::vector<Pose> out{Pose::Identity()};
  const int steps = symmetry.continuous ? 360 : std::max(1, symmetry.discreteOrder);
  for (int k = 1; k < steps; ++k) {
    Pose p = Pose::Identity();
    p.linear() = Eigen::AngleAxisd(2 * std::numbers::pi * k / steps, Eigen::Vector3d::UnitZ())
                     .toRotationMatrix();
    out.push_back(p);
  }
  return out;
}

double diameter(const std::vector<Eigen::Vector3d>& vertices) {
  double best = 0;
  for (std::size_t i = 0; i < vertices.size(); ++i)
    for (std::size_t j = i + 1; j < vertices.size(); ++j)
      best = std::max(best, (vertices[i] - vertices[j]).squaredNorm());
  return std::sqrt(best);
}

}  // namespace pdk::geometry
