#pragma once
// Fills a bin with a random pile: parts dropped in batches with random poses from above the
// current pile, each batch settled by the physics before the next falls.

#include <cstdint>
#include <random>
#include <stop_token>

#include "engine/core/error.hpp"
#include "plugins/capture_virtual/bin_physics.hpp"

namespace pdk::capture_virtual {

/// How the bin is filled.
struct DropSettings {
  int count = 13;            ///< parts to add
  double dropHeight = 0.05;  ///< m between the pile top and the lowest point a part can have
  int batchSize = 8;         ///< parts released together (in layers when more than the spawn cells)
  int maxRedrops = 3;        ///< rounds of re-dropping parts that came to rest outside the bin
  /// A batch has landed, and the next may fall, when its mean speeds are below the rest
  /// thresholds times this; the whole pile then settles to rest at the end.
  double landingTolerance = 10;
};

/// What a fill did.
struct FillReport {
  int batches = 0;
  int steps = 0;
  double simulatedSeconds = 0;
  bool atRest = false;  ///< the last settle ended at rest, not at its time limit
  int redropped = 0;    ///< parts dropped again because they left the bin
  int outside = 0;      ///< parts still outside the inner volume at the end
};

/// Uniform double in [0, 1) from 53 bits of the generator (same on every standard library).
double uniform01(std::mt19937_64& rng);

/// A uniformly random rotation (Shoemake's method).
Eigen::Matrix3d randomRotation(std::mt19937_64& rng);

/// Adds parts with ids firstId, firstId + 1, ... to `physics` and settles them.
Result<FillReport> fillBin(BinPhysics& physics, std::int64_t firstId, const DropSettings& drop,
                           std::mt19937_64& rng, std::stop_token stop);

}  // namespace pdk::capture_virtual
