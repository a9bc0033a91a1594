#pragma once
// Point-to-plane ICP of the model's camera-facing points onto the scene.

#include <vector>

#include "engine/core/pose.hpp"
#include "plugins/localization_common/model_cloud.hpp"
#include "plugins/localization_common/point_grid.hpp"
#include "plugins/localization_common/scene_cloud.hpp"

namespace pdk::plugins::localization_common {

/// ICP settings. The correspondence distance shrinks from `maxDistance` to `minDistance`.
struct IcpOptions {
  int iterations = 15;
  double maxDistance = 0.006;  ///< m
  double minDistance = 0.0015; ///< m
  double normalCos = 0.6;      ///< model and scene normals must agree this much
  /// Squared weight of point-to-point rows beside the point-to-plane ones: they pin what
  /// parallel planes leave free (a flat part's position and yaw) through the part's edges.
  double pointWeight = 0.3;
};

/// Outcome of a refinement.
struct IcpResult {
  Pose pose = Pose::Identity();  ///< camera from model
  double rms = 0;                ///< m, over the last iteration's correspondences
  int correspondences = 0;       ///< in the last iteration
  double fitness = 0;            ///< correspondences / camera-facing model points
  /// Translation direction (camera frame, unit) the fit constrains least, and its constraint
  /// relative to the best-constrained one (near 0: the surface slides, e.g. along an extrusion).
  Eigen::Vector3d weakAxis = Eigen::Vector3d::UnitX();
  double weakRatio = 1;
};

/// Refines `cameraFromModel` on `scene` (indexed by `grid`). Model points whose normal faces
/// away from the camera (at the origin) are left out at each iteration.
IcpResult refineIcp(const ModelCloud& model, const Pose& cameraFromModel, const OrientedPoints& scene,
                    const PointGrid& grid, const IcpOptions& options = {});

}  // namespace pdk::plugins::localization_common
