#pragma once
// Rigid transforms. Every pose in PickingDK is in metres and radians (SI, like URDF).

#include <Eigen/Geometry>

namespace pdk {

/// A rigid transform; `a_T_b` maps coordinates in frame b to frame a.
using Pose = Eigen::Isometry3d;

/// Pose from a translation and roll-pitch-yaw angles (fixed axes X, then Y, then Z, as URDF).
Pose poseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

/// Roll-pitch-yaw angles of a rotation, inverse of poseFromXyzRpy.
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& rotation);

/// Angle in radians of the rotation between two poses.
double rotationAngleBetween(const Pose& a, const Pose& b);

}  // namespace pdk
