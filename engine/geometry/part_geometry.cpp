#include "engine/geometry/part_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <tuple>

#include <Eigen/Geometry>

namespace pdk::geometry {

Eigen::AlignedBox3d boundingBox(const std::vector<Eigen::Vector3d>& points) {
  Eigen::AlignedBox3d box;
  for (const auto& p : points) box.extend(p);
  return box;
}

double diameter(std::vector<Eigen::Vector3d> points) {
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
    return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() > 20000) {
    // Keep the extreme points along many directions: the diameter's ends are hull vertices.
    std::mt19937_64 rng(7);
    std::normal_distribution<double> normal;
    std::vector<char> keep(points.size(), 0);
    for (int d = 0; d < 1000; ++d) {
      const Eigen::Vector3d dir =
          Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
      std::size_t lo = 0, hi = 0;
      for (std::size_t i = 1; i < points.size(); ++i) {
        const double t = points[i].dot(dir);
        if (t < points[lo].dot(dir)) lo = i;
        if (t > points[hi].dot(dir)) hi = i;
      }
      keep[lo] = keep[hi] = 1;
    }
    std::vector<Eigen::Vector3d> extreme;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (keep[i]) extreme.push_back(points[i]);
    points = std::move(extreme);
  }
  double best = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j)
      best = std::max(best, (points[i] - points[j]).squaredNorm());
  return std::sqrt(best);
}

std::vector<Pose> symmetryTransforms(const cell::Symmetry& symmetry, int continuousSteps) {
  const int n = symmetry.continuous ? std::max(1, continuousSteps)
                                    : std::max(1, symmetry.discreteOrder);
  std::vector<Pose> out;
  for (int i = 0; i < n; ++i) {
    Pose p = Pose::Identity();
    p.linear() =
        Eigen::AngleAxisd(2 * std::numbers::pi * i / n, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    out.push_back(p);
  }
  return out;
}

}  // namespace pdk::geometry
