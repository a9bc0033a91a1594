#include "engine/grasping/grasp_candidates.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pdk::grasping {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Signed angle from a to b about axis n (all unit vectors, a and b orthogonal to n).
double signedAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& n) {
  return std::atan2(n.dot(a.cross(b)), a.dot(b));
}

double wrapPi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

}  // namespace

std::variant<Pose, std::string> uprightGraspPose(const Pose& onPart, const cell::GraspPoint& point,
                                                 const cell::Bin& bin, double maxApproachTilt,
                                                 double& tilt, double maxCorrection) {
  const Eigen::Vector3d normal = onPart.linear().col(2);
  const Eigen::Vector3d down = -bin.pose.linear().col(2);
  Pose base = onPart;
  const double fromDown = angleBetween(normal, down);
  const double correction = std::min({fromDown, point.tiltTolerance, maxCorrection});
  if (correction > 1e-9) {
    const Eigen::Vector3d axis = normal.cross(down);
    if (axis.norm() > 1e-9)
      base.linear() = Eigen::AngleAxisd(correction, axis.normalized()) * base.linear();
  }
  tilt = fromDown - correction;
  if (tilt > maxApproachTilt)
    return "approach " + std::to_string(static_cast<int>(tilt / kDeg)) +
           " deg from the vertical exceeds the maximum";
  return base;
}

std::vector<double> tiltCorrections(const Pose& onPart, const cell::GraspPoint& point,
                                    const cell::Bin& bin, double maxApproachTilt) {
  const double fromDown = angleBetween(onPart.linear().col(2), -bin.pose.linear().col(2));
  const double full = std::min(fromDown, point.tiltTolerance);
  // A degree more than the least needed keeps the remainder clear of the limit.
  const double least = std::clamp(fromDown - maxApproachTilt + kDeg, 0.0, full);
  std::vector<double> out{full};
  if (full - least > kDeg) out.push_back(least);
  return out;
}

std::vector<LeanedPose> leanedVariants(const Pose& upright, const Pose& onPart,
                                       const cell::GraspPoint& point, const cell::Bin& bin,
                                       double maxApproachTilt,
                                       const std::vector<double>& leanAngles) {
  const Eigen::Vector3d normal = onPart.linear().col(2);
  const Eigen::Vector3d down = -bin.pose.linear().col(2);
  Eigen::Vector3d towardCentre = bin.pose.translation() - upright.translation();
  towardCentre -= down * down.dot(towardCentre);
  std::vector<LeanedPose> out;
  for (std::size_t lean = 0; lean < leanAngles.size(); ++lean) {
    Pose tcp = upright;
    if (leanAngles[lean] > 0) {
      if (towardCentre.norm() < 1e-3) break;
      // Leaning the approach away from the centre leans the tool body towards it.
      const Eigen::Vector3d axis = tcp.linear().col(2).cross(-towardCentre.normalized());
      if (axis.norm() < 1e-9) break;
      tcp.linear() = Eigen::AngleAxisd(leanAngles[lean], axis.normalized()) * tcp.linear();
    }
    const Eigen::Vector3d approach = tcp.linear().col(2);
    const double fromNormal = angleBetween(approach, normal);
    const double fromVertical = angleBetween(approach, down);
    if (leanAngles[lean] > 0 &&
        (fromNormal > point.tiltTolerance + 1e-9 || fromVertical > maxApproachTilt))
      continue;
    out.push_back({tcp, fromVertical});
  }
  // Last, the grasp point's own approach, untilted: the tool along the surface normal is the one
  // that fits a recess of the part itself (the inside of an upside-down hat's crown), where the
  // uprighted tool would clip the recess's walls.
  const double ownTilt = angleBetween(normal, down);
  if (ownTilt <= maxApproachTilt && angleBetween(upright.linear().col(2), normal) > 1e-6) {
    Pose own = upright;
    own.linear() = Eigen::Quaterniond::FromTwoVectors(upright.linear().col(2), normal)
                       .toRotationMatrix() *
                   upright.linear();
    out.push_back({own, ownTilt});
  }
  return out;
}

std::vector<Pose> wristTurnVariants(const Pose& tcp, const cell::GraspPoint& point,
                                    const cell::Bin& bin, const std::vector<double>& extraTurns) {
  const Eigen::Vector3d z = tcp.linear().col(2);
  Eigen::Vector3d preferred = bin.pose.linear().col(0);
  preferred -= z * z.dot(preferred);
  double calm = 0;
  if (preferred.norm() > 1e-6 && point.rotationTolerance > 0)
    calm = std::clamp(wrapPi(signedAngle(tcp.linear().col(0), preferred.normalized(), z)),
                      -point.rotationTolerance, point.rotationTolerance);
  std::vector<Pose> out;
  auto add = [&](double angle) {
    Pose turned = tcp;
    turned.linear() = Eigen::AngleAxisd(angle, z) * tcp.linear();
    out.push_back(turned);
  };
  add(calm);
  for (double extra : extraTurns) {
    const double angle = wrapPi(calm + extra);
    if (std::abs(angle) <= point.rotationTolerance + 1e-9) add(angle);
  }
  return out;
}

std::vector<Pose> symmetricPartPoses(const Pose& worldFromPart, const cell::Symmetry& symmetry,
                                     int continuousSteps) {
  const int n =
      symmetry.continuous ? std::max(continuousSteps, 1) : std::max(symmetry.discreteOrder, 1);
  std::vector<Pose> out;
  for (int k = 0; k < n; ++k) {
    Pose p = worldFromPart;
    p.linear() = worldFromPart.linear() *
                 Eigen::AngleAxisd(2.0 * std::numbers::pi * k / n, Eigen::Vector3d::UnitZ())
                     .toRotationMatrix();
    out.push_back(p);
  }
  return out;
}

}  // namespace pdk::grasping
