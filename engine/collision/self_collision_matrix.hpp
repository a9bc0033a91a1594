#pragma once
// The allowed self-collision matrix of a robot: body pairs that need no check because they are
// adjacent in the kinematic chain, never collide over random states, or always collide (or do at
// home, where the model's meshes overlap by design).

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "engine/collision/collision_world.hpp"

namespace pdk::collision {

/// What the matrix is computed from.
struct SelfCollisionInput {
  /// Per body: its rigid group (bodies of one group never move against each other).
  std::vector<int> group;
  /// Groups joined by one moving joint (unordered pairs, smaller first).
  std::vector<std::pair<int, int>> adjacentGroups;
  /// Body pairs (a < b) worth sampling: different groups, not adjacent.
  std::vector<std::pair<std::size_t, std::size_t>> candidates;
  /// Which of `candidates` (by index) collide at the given joints.
  std::function<std::vector<std::size_t>(const std::vector<double>&)> collidingCandidates;
  std::vector<double> home;  ///< empty: no home check
  std::vector<std::pair<double, double>> jointRanges;  ///< sampling box
  int samples = 2000;
  std::uint64_t seed = 1;
};

/// The allowed pairs: same or adjacent groups (Adjacent) and the candidates that collided in no
/// sample (Never), in every sample (Always) or at home (AtHome).
std::vector<AllowedPair> computeAllowedPairs(const SelfCollisionInput& input);

}  // namespace pdk::collision
