#include "plugins/localization_common/verification.hpp"

#include <algorithm>
#include <cmath>

namespace pdk::plugins::localization_common {

namespace {
/// Rounds a pixel coordinate to the nearest integer (inputs far below zero are off the image
/// whatever they round to); std::lround is a library call in the hot loop.
int nearestPixel(float x) { return static_cast<int>(x + 4096.5f) - 4096; }
}  // namespace

ClaimMask::ClaimMask(const CameraIntrinsics& k, int cellPixels)
    : cell_(std::max(1, cellPixels)),
      w_(static_cast<int>(k.width) / cell_ + 1),
      h_(static_cast<int>(k.height) / cell_ + 1),
      cells_(static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_), 0) {}

bool ClaimMask::claimed(int u, int v) const {
  if (cells_.empty() || u < 0 || v < 0) return false;
  const int x = u / cell_, y = v / cell_;
  return x < w_ && y < h_ && cells_[static_cast<std::size_t>(y) * w_ + x] != 0;
}

void ClaimMask::claim(int u, int v) {
  if (cells_.empty() || u < 0 || v < 0) return;
  const int x = u / cell_, y = v / cell_;
  if (x < w_ && y < h_) cells_[static_cast<std::size_t>(y) * w_ + x] = 1;
}

Verification verifyPose(const ModelCloud& model, const Pose& cameraFromModel,
                        const std::optional<DepthView>& view, const OrientedPoints& scene,
                        const PointGrid& grid, const VerifyOptions& options, ClaimMask* claims,
                        bool claimNow) {
  Verification v;
  const Eigen::Matrix3f r = cameraFromModel.linear().cast<float>();
  const Eigen::Vector3f t = cameraFromModel.translation().cast<float>();
  for (std::size_t i = 0; i < model.points.size(); ++i) {
    const Eigen::Vector3f p = r * model.points[i] + t;
    const Eigen::Vector3f n = r * model.normals[i];
    if (!options.sensorAtOrigin) {
      // No single viewpoint: any model point may have been measured, from either side.
      ++v.facing;
      const auto j = grid.nearest(p, static_cast<float>(options.inlierDistance));
      if (j >= 0 && std::abs(scene.normals[static_cast<std::size_t>(j)].dot(n)) >= options.normalCos)
        ++v.supported;
      else
        ++v.unknown;
      continue;
    }
    if (p.z() <= 0) continue;
    // Facing the camera, with some margin: grazing points are rarely measured.
    const float facing = n.dot(p);
    if (facing >= 0 || facing * facing <= 0.0289f * p.squaredNorm()) continue;
    if (view) {
      const auto& k = view->intrinsics();
      const float iz = 1.0f / p.z();
      const int u = nearestPixel(k.fx * p.x() * iz + k.cx);
      const int w = nearestPixel(k.fy * p.y() * iz + k.cy);
      if (u < 0 || w < 0 || u >= static_cast<int>(k.width) || w >= static_cast<int>(k.height))
        continue;
      ++v.facing;
      // A rendered view (an unorganized cloud's nearest point per pixel) is too coarse to measure
      // support: a scene point near the model point is, and the pixel tells free space only.
      const bool nearPoint =
          view->pointSupport() && [&] {
            const auto j = grid.nearest(p, static_cast<float>(options.inlierDistance));
            return j >= 0 && scene.normals[static_cast<std::size_t>(j)].dot(n) >= options.normalCos;
          }();
      const float d = view->depth(u, w);
      if (d <= 0 && !nearPoint) {
        ++v.unknown;
        ++v.missing;
        continue;
      }
      // Compare along the viewing ray: depth difference scaled to distance.
      const float diff = (d - p.z()) * p.norm() / p.z();
      const bool inlier =
          view->pointSupport() ? nearPoint : std::abs(diff) <= options.inlierDistance;
      if (inlier) {
        if (claims && !claimNow && claims->claimed(u, w)) {
          ++v.occluded;
        } else {
          ++v.supported;
          if (claims && claimNow) claims->claim(u, w);
        }
      }
      else if (diff > options.freeSpaceDistance)
        ++v.violations;
      else if (diff < -options.inlierDistance)
        ++v.occluded;
      else
        ++v.unknown;  // between the inlier and free-space tolerances
    } else {
      ++v.facing;
      const auto j = grid.nearest(p, static_cast<float>(options.inlierDistance));
      if (j >= 0 && scene.normals[static_cast<std::size_t>(j)].dot(n) >= options.normalCos)
        ++v.supported;
      else
        ++v.unknown;
    }
  }
  return v;
}

Pose slideToBestSupport(const ModelCloud& model, const Pose& cameraFromModel,
                        const Eigen::Vector3d& axis, double range, double step,
                        const std::optional<DepthView>& view, const OrientedPoints& scene,
                        const PointGrid& grid, const VerifyOptions& options) {
  auto score = [&](double offset) {
    Pose p = cameraFromModel;
    p.translation() += offset * axis;
    const auto v = verifyPose(model, p, view, scene, grid, options);
    return v.supported - 2 * v.violations;
  };
  double best = 0;
  int bestScore = score(0.0);
  const int steps = static_cast<int>(range / step);
  for (int i = -steps; i <= steps; ++i) {
    if (i == 0) continue;
    const int s = score(i * step);
    if (s > bestScore || (s == bestScore && std::abs(i * step) < std::abs(best))) {
      bestScore = s;
      best = i * step;
    }
  }
  const double centre = best;
  for (int i = -3; i <= 3; ++i) {
    const double offset = centre + i * step / 4;
    const int s = score(offset);
    if (s > bestScore) {
      bestScore = s;
      best = offset;
    }
  }
  Pose out = cameraFromModel;
  out.translation() += best * axis;
  return out;
}

Pose refineBySupport(const ModelCloud& model, const Pose& cameraFromModel,
                     const std::optional<DepthView>& view, const OrientedPoints& scene,
                     const PointGrid& grid, const VerifyOptions& options, double translationStep,
                     double angleStep, int rounds) {
  auto score = [&](const Pose& p) {
    const auto v = verifyPose(model, p, view, scene, grid, options);
    return v.supported - 2 * v.violations;
  };
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : model.points) centroid += p.cast<double>();
  if (!model.points.empty()) centroid /= static_cast<double>(model.points.size());
  Pose best = cameraFromModel;
  int bestScore = score(best);
  double t = translationStep, a = angleStep;
  for (int round = 0; round <= rounds;) {
    bool improved = false;
    for (int axis = 0; axis < 6; ++axis)
      for (int sign : {-1, 1}) {
        Pose step = Pose::Identity();  // in the model frame
        if (axis < 3) {
          step.translation()[axis] = sign * t;
        } else {
          step.linear() =
              Eigen::AngleAxisd(sign * a, Eigen::Vector3d::Unit(axis - 3)).toRotationMatrix();
          step.translation() = centroid - step.linear() * centroid;
        }
        const Pose candidate = best * step;
        const int s = score(candidate);
        if (s > bestScore) {
          bestScore = s;
          best = candidate;
          improved = true;
        }
      }
    if (!improved) {
      t *= 0.5;
      a *= 0.5;
      ++round;
    }
  }
  return best;
}

}  // namespace pdk::plugins::localization_common
