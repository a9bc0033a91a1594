#pragma once
// Candidate TCP poses for a grasp point on a localized part: tilted towards the vertical within
// the point's tilt tolerance, leaned towards the bin centre, turned about the approach within
// its rotation tolerance, and repeated for the part's symmetric poses. Shared by the Grasping
// implementations; they add their own tool checks.

#include <string>
#include <variant>
#include <vector>

#include "engine/cell/cell.hpp"
#include "engine/core/pose.hpp"

namespace pdk::grasping {

/// The grasp point's pose on the part turned towards the bin's downward axis as far as its tilt
/// tolerance (and `maxCorrection`, rad) allows; the remaining tilt from the vertical goes to
/// `tilt`. A message when that remainder exceeds `maxApproachTilt` (rad).
std::variant<Pose, std::string> uprightGraspPose(const Pose& worldFromGraspPoint,
                                                 const cell::GraspPoint& point,
                                                 const cell::Bin& bin, double maxApproachTilt,
                                                 double& tilt, double maxCorrection = 1e9);

/// The corrections (rad, towards the vertical) worth trying for a grasp point: the whole tilt
/// tolerance first (the most upright approach), then the least that brings the approach within
/// `maxApproachTilt`, where that is smaller. Tools that must sit flat on the surface (a vacuum
/// cup seals only a few degrees off the normal) need the second.
std::vector<double> tiltCorrections(const Pose& worldFromGraspPoint, const cell::GraspPoint& point,
                                    const cell::Bin& bin, double maxApproachTilt);

/// A TCP pose with how far its approach tilts from the bin's downward axis.
struct LeanedPose {
  Pose tcp;
  double tilt = 0;  ///< rad from the vertical
};

/// `upright` itself, then the tool body leaned towards the bin centre by each of `leanAngles`
/// (rad) where the grasp point's tilt tolerance and `maxApproachTilt` allow: choices near walls;
/// last the approach along the grasp point's own normal when it differs from `upright` and
/// stays within `maxApproachTilt` (it fits recesses of the part itself).
std::vector<LeanedPose> leanedVariants(const Pose& upright, const Pose& worldFromGraspPoint,
                                       const cell::GraspPoint& point, const cell::Bin& bin,
                                       double maxApproachTilt,
                                       const std::vector<double>& leanAngles = {0.0, 0.2, 0.4});

/// Turns of `tcp` about its approach axis: first the turn within the rotation tolerance that
/// aligns the TCP x axis with the bin's x axis (a calm wrist), then that plus each of
/// `extraTurns` (rad) that stays within the tolerance.
std::vector<Pose> wristTurnVariants(const Pose& tcp, const cell::GraspPoint& point,
                                    const cell::Bin& bin,
                                    const std::vector<double>& extraTurns = {1.5707963267948966,
                                                                             -1.5707963267948966,
                                                                             3.141592653589793});

/// The part poses that look the same as `worldFromPart` under its symmetry about model z:
/// `discreteOrder` turns, or `continuousSteps` turns for a body of revolution. The pose itself
/// comes first.
std::vector<Pose> symmetricPartPoses(const Pose& worldFromPart, const cell::Symmetry& symmetry,
                                     int continuousSteps = 8);

}  // namespace pdk::grasping
