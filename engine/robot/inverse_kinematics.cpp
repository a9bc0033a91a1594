// Numerical inverse kinematics of the planning chain: KDL's Levenberg-Marquardt solver from the
// caller's seed, then from deterministic random seeds, keeping solutions inside the joint limits.

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <kdl/chain.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include "engine/core/text.hpp"
#include "engine/robot/robot_model.hpp"

namespace pdk::robot {

namespace {

/// printf-style formatting (g++ 12 has no <format>).
constexpr double kTwoPi = 2 * std::numbers::pi;

KDL::Vector toKdl(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

KDL::Frame toKdl(const Pose& pose) {
  const auto& m = pose.linear();
  return KDL::Frame(KDL::Rotation(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0),
                                  m(2, 1), m(2, 2)),
                    toKdl(pose.translation()));
}

/// Moves revolute values by whole turns to lie within their limits and as close to the seed as
/// possible; false when a value cannot be brought within its limits.
bool normalise(std::vector<double>& q, const std::vector<double>& seed,
               const std::vector<JointLimits>& limits, const std::vector<bool>& rotational) {
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q[i])) return false;
    const auto& l = limits[i];
    if (rotational[i]) {
      // The turn count that brings q nearest the seed, then the nearest one inside the limits.
      double best = q[i] + kTwoPi * std::round((seed[i] - q[i]) / kTwoPi);
      if (l.hasPositionLimits && (best < l.lower - 1e-12 || best > l.upper + 1e-12)) {
        bool found = false;
        double bestDistance = std::numeric_limits<double>::infinity();
        for (int k = -3; k <= 3; ++k) {
          const double candidate = best + k * kTwoPi;
          if (candidate < l.lower - 1e-12 || candidate > l.upper + 1e-12) continue;
          if (std::abs(candidate - seed[i]) < bestDistance) {
            bestDistance = std::abs(candidate - seed[i]);
            q[i] = candidate;
            found = true;
          }
        }
        if (!found) return false;
      } else {
        q[i] = best;
      }
      if (l.hasPositionLimits) q[i] = std::clamp(q[i], l.lower, l.upper);
    } else if (l.hasPositionLimits) {
      if (q[i] < l.lower - 1e-12 || q[i] > l.upper + 1e-12) return false;
      q[i] = std::clamp(q[i], l.lower, l.upper);
    }
  }
  return true;
}

double squaredDistance(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return sum;
}

}  // namespace

Result<std::vector<double>> RobotModel::inverseKinematics(const Pose& worldFromTcp,
                                                          const std::vector<double>& seed,
                                                          const IkOptions& options) const {
  if (seed.size() != dof())
    return fail(ErrorCode::InvalidInput, formatText("IK seed has %zu values, robot '%s' has %zu joints",
                                              seed.size(), name().c_str(), dof()));
  for (double v : seed)
    if (!std::isfinite(v)) return fail(ErrorCode::InvalidInput, "IK seed is not finite");
  if (!worldFromTcp.matrix().allFinite())
    return fail(ErrorCode::InvalidInput, "IK target pose is not finite");

  KDL::Chain chain;
  std::vector<bool> rotational;
  for (int j : chain_) {
    const auto& joint = description_.joints[j];
    const KDL::Frame origin = toKdl(joint.origin);
    KDL::Joint kdlJoint(joint.name, KDL::Joint::Fixed);
    if (joint.type == JointType::Revolute || joint.type == JointType::Continuous) {
      kdlJoint =
          KDL::Joint(joint.name, origin.p, origin.M * toKdl(joint.axis), KDL::Joint::RotAxis);
      rotational.push_back(true);
    } else if (joint.type == JointType::Prismatic) {
      kdlJoint =
          KDL::Joint(joint.name, origin.p, origin.M * toKdl(joint.axis), KDL::Joint::TransAxis);
      rotational.push_back(false);
    }
    chain.addSegment(KDL::Segment(joint.child, kdlJoint, origin));
  }

  const Pose targetBaseFromTip = worldFromBase_.inverse() * worldFromTcp * flangeFromTcp_.inverse();
  const KDL::Frame target = toKdl(targetBaseFromTip);
  Eigen::Matrix<double, 6, 1> weights;
  weights << 1, 1, 1, 1, 1, 1;
  KDL::ChainIkSolverPos_LMA solver(chain, weights, 1e-11, options.maxIterations, 1e-15);

  const std::size_t n = dof();
  double bestResidual = std::numeric_limits<double>::infinity();
  auto solveFrom = [&](const std::vector<double>& start) -> std::optional<std::vector<double>> {
    KDL::JntArray in(static_cast<unsigned>(n)), out(static_cast<unsigned>(n));
    for (std::size_t i = 0; i < n; ++i) in(static_cast<unsigned>(i)) = start[i];
    solver.CartToJnt(in, target, out);
    std::vector<double> q(n);
    for (std::size_t i = 0; i < n; ++i) q[i] = out(static_cast<unsigned>(i));
    const Pose reached = baseFromTip(q);
    const double positionError = (reached.translation() - targetBaseFromTip.translation()).norm();
    const double angleError = rotationAngleBetween(reached, targetBaseFromTip);
    bestResidual = std::min(bestResidual, positionError + angleError);
    if (!(positionError <= options.positionTolerance && angleError <= options.orientationTolerance))
      return std::nullopt;
    if (!normalise(q, seed, limits_, rotational)) return std::nullopt;
    return q;
  };

  std::optional<std::vector<double>> best;
  auto consider = [&](std::optional<std::vector<double>> q) {
    if (q && (!best || squaredDistance(*q, seed) < squaredDistance(*best, seed))) best = q;
  };
  consider(solveFrom(seed));
  if (best && !options.exhaustive) return *best;

  std::mt19937_64 rng(options.restartSeed);
  for (int r = 0; r < options.randomRestarts; ++r) {
    std::vector<double> start(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& l = limits_[i];
      double lo = l.hasPositionLimits ? l.lower : seed[i] - std::numbers::pi;
      double hi = l.hasPositionLimits ? l.upper : seed[i] + std::numbers::pi;
      if (!std::isfinite(lo) || !std::isfinite(hi)) {
        lo = seed[i] - 1.0;
        hi = seed[i] + 1.0;
      }
      start[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    consider(solveFrom(start));
  }
  if (best) return *best;
  const auto& t = worldFromTcp.translation();
  return fail(ErrorCode::Unreachable,
              formatText("no inverse-kinematics solution within the joint limits of robot '%s' for the "
                   "TCP at (%.4f, %.4f, %.4f) m (best residual %.3g after %d seeds): move the "
                   "target within reach or change the tool orientation",
                   name().c_str(), t.x(), t.y(), t.z(), bestResidual, options.randomRestarts + 1));
}

}  // namespace pdk::robot
