#pragma once
// Dense collision checking of joint-space segments: every state at most `step` rad (per joint)
// from the next one is checked, in bisection order so that a blocked segment is found early.

#include <optional>
#include <set>
#include <vector>

#include "engine/collision/collision_world.hpp"

namespace pdk::plugins {

/// What a query carries and may touch.
struct CheckContext {
  std::optional<Pose> tcpFromPart;          ///< the carried part, if any
  std::set<collision::CollisionPair> allowed;  ///< pairs that may touch (a part at rest)
};

/// Checks states and segments against one collision world.
class MotionChecker {
 public:
  MotionChecker(const collision::CollisionWorld& world, double step) : world_(world), step_(step) {}

  /// The state is within limits and free.
  bool stateValid(const std::vector<double>& q, const CheckContext& context) const;
  /// The first colliding pair at q (nullopt when free or only out of limits).
  collision::StateValidity check(const std::vector<double>& q, const CheckContext& context) const;
  /// Every state of a-b every `step` rad is free (a itself is not checked).
  bool segmentValid(const std::vector<double>& a, const std::vector<double>& b,
                    const CheckContext& context) const;
  /// Number of sub-steps of a-b.
  int substeps(const std::vector<double>& a, const std::vector<double>& b) const;
  /// States checked so far (for benchmarks).
  std::size_t checks() const { return checks_; }
  double step() const { return step_; }

 private:
  const collision::CollisionWorld& world_;
  double step_;
  mutable std::size_t checks_ = 0;
};

}  // namespace pdk::plugins
