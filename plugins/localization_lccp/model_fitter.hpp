#pragma once
// Fits the part model onto a piece of scene: initial guesses from the piece's principal axes
// (with the flips a symmetric or partly seen part needs), then point-to-plane ICP of the scene
// points onto the model surface.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "engine/core/pose.hpp"
#include "plugins/localization_common/model_cloud.hpp"

namespace pdk::plugins::localization_lccp {

/// How well a pose explains a set of scene points (all poses here: scene frame from model).
struct Fit {
  Pose worldFromModel = Pose::Identity();  ///< scene frame (the camera's, in the localizer)
  double rms = 1e9;           ///< RMS point-to-model distance of the inliers, m
  double inlierFraction = 0;  ///< share of the points within the inlier distance
};

/// The model with a search structure over its samples, built once per configure().
class ModelFitter {
 public:
  explicit ModelFitter(localization_common::ModelCloud model);
  ~ModelFitter();
  ModelFitter(const ModelFitter&) = delete;
  ModelFitter& operator=(const ModelFitter&) = delete;

  const localization_common::ModelCloud& model() const { return model_; }
  /// Centroid of the model points, model frame.
  const Eigen::Vector3d& centroid() const { return centroid_; }

  /// Fits of the model onto `points`/`normals` (camera frame: +z points away from the camera,
  /// whose side of the part the guesses face) from the PCA guesses, each refined
  /// by `iterations` ICP steps, best first, at most `maxFits` distinct ones. Several survive
  /// because a partial view often fits two ways (a plate's top face also fits its underside
  /// turned over): the scene decides between them.
  std::vector<Fit> fitSegment(const std::vector<Eigen::Vector3f>& points,
                              const std::vector<Eigen::Vector3f>& normals, int iterations,
                              double inlierDistance, std::size_t maxFits = 4) const;
  /// ICP from `start`, correspondences limited to `startDistance` shrinking to `inlierDistance`.
  Fit refine(const std::vector<Eigen::Vector3f>& points,
             const std::vector<Eigen::Vector3f>& normals, const Pose& start, int iterations,
             double startDistance, double inlierDistance) const;
  /// RMS and inlier share of `points` under `worldFromModel`, without moving it.
  Fit score(const std::vector<Eigen::Vector3f>& points, const Pose& worldFromModel,
            double inlierDistance) const;
  /// Per point: 1 when it lies within `inlierDistance` of the model at `worldFromModel`.
  std::vector<char> inlierMask(const std::vector<Eigen::Vector3f>& points,
                               const Pose& worldFromModel, double inlierDistance) const;

 private:
  struct Index;
  localization_common::ModelCloud model_;
  Eigen::Vector3d centroid_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes_ = Eigen::Matrix3d::Identity();  ///< principal axes, largest first
  std::unique_ptr<Index> index_;
};

}  // namespace pdk::plugins::localization_lccp
