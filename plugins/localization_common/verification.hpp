#pragma once
// Hypothesis verification: does the scene really show the part at this pose? Counts the model's
// camera-facing points that the sensor measured (support) and those the sensor saw through
// (free-space violations: the measured surface lies behind the model point, so the model would
// have hidden it), as in Drost et al. and Buch et al.

#include <optional>

#include "engine/core/pose.hpp"
#include "plugins/localization_common/model_cloud.hpp"
#include "plugins/localization_common/point_grid.hpp"
#include "plugins/localization_common/scene_cloud.hpp"

namespace pdk::plugins::localization_common {

/// Verification tolerances.
struct VerifyOptions {
  double inlierDistance = 0.002;    ///< m: a measurement this close supports a model point
  double freeSpaceDistance = 0.004; ///< m: a measurement this far behind the model violates it
  double normalCos = 0.5;           ///< supporting scene normals must agree this much
  /// True: the scene was seen by one sensor at the camera frame's origin, and only the model's
  /// surface facing it can be measured. False (a cloud merged from several views): every model
  /// point counts, support is a scene point within inlierDistance whose normal agrees either way,
  /// and there is no free-space test.
  bool sensorAtOrigin = true;
};

/// What verification counted over the model's camera-facing points.
struct Verification {
  int facing = 0;      ///< model points facing the camera inside the image
  int supported = 0;   ///< measured at the model point
  int violations = 0;  ///< measured behind the model point (free space)
  int occluded = 0;    ///< measured in front of the model point (something covers it)
  int unknown = 0;     ///< no measurement at the pixel, or one between the tolerances
  int missing = 0;     ///< of the unknown: no measurement at all at the pixel (shadow, hole)

  /// supported / facing: the share of the part's visible side the scene confirms.
  double support() const { return facing > 0 ? double(supported) / facing : 0.0; }
  /// supported / the facing points that nothing covers and the sensor measured: of what the
  /// sensor saw where this part should be, the share that agrees with it. A part in a pile,
  /// partly under others or in a shadow, keeps a high share; a pose whose surface lies off the
  /// measured one (between the tolerances) or in front of it (seen through) gets a lower one.
  /// Pixels without a measurement count neither way: a real sensor misses dark, shiny and
  /// shadowed surface.
  double visibleSupport() const {
    const int seen = facing - occluded - missing;
    return seen > 0 ? double(supported) / seen : 0.0;
  }
  /// violations / (supported + violations): how much of the part the sensor saw through.
  double violation() const {
    return supported + violations > 0 ? double(violations) / (supported + violations) : 1.0;
  }
};

/// Image cells already explained by accepted poses, so one patch of scene does not confirm two
/// parts: a grid of `cellPixels` x `cellPixels` pixel cells over the depth view.
class ClaimMask {
 public:
  ClaimMask() = default;
  ClaimMask(const CameraIntrinsics& intrinsics, int cellPixels = 4);
  bool claimed(int u, int v) const;
  void claim(int u, int v);
  bool empty() const { return cells_.empty(); }

 private:
  int cell_ = 4, w_ = 0, h_ = 0;
  std::vector<std::uint8_t> cells_;
};

/// Verifies `cameraFromModel`. With a depth view, points are projected into it; without one,
/// support is a scene point within inlierDistance (no free-space test). Supported points that
/// fall in a claimed cell of `claims` count as occluded; with `claimNow` set, the supported
/// points' cells are claimed (call it for a pose you accept).
Verification verifyPose(const ModelCloud& model, const Pose& cameraFromModel,
                        const std::optional<DepthView>& view, const OrientedPoints& scene,
                        const PointGrid& grid, const VerifyOptions& options = {},
                        ClaimMask* claims = nullptr, bool claimNow = false);

/// Slides `cameraFromModel` along `axis` (camera frame, unit) within +-`range` m to the offset
/// where the scene supports the most model points (violations count twice against), first in
/// `step` m steps, then in quarter steps around the best. For directions ICP cannot fix, such as
/// along an extruded profile, where only the part's ends tell where it is.
Pose slideToBestSupport(const ModelCloud& model, const Pose& cameraFromModel,
                        const Eigen::Vector3d& axis, double range, double step,
                        const std::optional<DepthView>& view, const OrientedPoints& scene,
                        const PointGrid& grid, const VerifyOptions& options = {});

/// Local search that maximises the same score (supported - 2 x violations) over all six degrees
/// of freedom: coordinate steps along and about the model axes (about the model points'
/// centroid), halving the steps `rounds` times. Fixes what ICP leaves where only the part's
/// outline tells (yaw and position of a flat part, position along an extrusion).
Pose refineBySupport(const ModelCloud& model, const Pose& cameraFromModel,
                     const std::optional<DepthView>& view, const OrientedPoints& scene,
                     const PointGrid& grid, const VerifyOptions& options = {},
                     double translationStep = 0.001, double angleStep = 0.01, int rounds = 3);

}  // namespace pdk::plugins::localization_common
