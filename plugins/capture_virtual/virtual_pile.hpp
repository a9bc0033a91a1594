#pragma once
// The pile the virtual camera looks at: fills the bin, keeps the physics in step with the shared
// SimulatedCell (parts picked, carried or lost by other virtual services) and re-settles it.

#include <cstdint>
#include <memory>
#include <random>
#include <stop_token>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/sim/simulated_cell.hpp"
#include "plugins/capture_virtual/bin_physics.hpp"
#include "plugins/capture_virtual/pile_generator.hpp"
#include "plugins/capture_virtual/structured_light_renderer.hpp"

namespace pdk::capture_virtual {

/// What the camera draws after an update.
struct PileView {
  std::vector<RenderedPart> inBin;     ///< parts lying in the bin, settled poses
  std::vector<RenderedPart> attached;  ///< parts carried by the gripper, at the TCP
};

/// How the pile is made and kept.
struct PileSettings {
  DropSettings drop;
  PhysicsSettings physics;
  std::uint64_t seed = 1;
  bool refillWhenEmpty = false;
};

/// Owns the physics of the parts. With a SimulatedCell it publishes the pile there and follows
/// the states other services set; without one it keeps the pile to itself.
class VirtualPile {
 public:
  VirtualPile(const cell::Bin& bin, const PartCollisionModel& part,
              const std::vector<TriangleMesh>& staticWorldMeshes, PileSettings settings,
              std::shared_ptr<sim::SimulatedCell> simulation);

  /// Fills and settles the bin, or adopts the pile already in the SimulatedCell (another
  /// instance of the camera made it). Aborted when `stop` is requested.
  Status initialize(std::stop_token stop);
  /// Applies what changed in the SimulatedCell since the last call (removed, attached, lost
  /// parts), refills an empty bin when enabled, re-settles and publishes the resting poses.
  Result<PileView> update(std::stop_token stop);

  /// The last fill (what connect or a refill did).
  const FillReport& lastFill() const { return lastFill_; }
  /// The last settle after a change (steps 0 when nothing changed).
  const SettleReport& lastSettle() const { return lastSettle_; }
  const BinPhysics& physics() const { return physics_; }

 private:
  Status fill(std::stop_token stop);
  std::vector<sim::PartInstance> settledParts() const;

  BinPhysics physics_;
  PileSettings settings_;
  std::shared_ptr<sim::SimulatedCell> simulation_;
  std::mt19937_64 rng_;
  std::int64_t nextId_ = 0;
  std::uint64_t seenVersion_ = 0;
  FillReport lastFill_;
  SettleReport lastSettle_;
};

}  // namespace pdk::capture_virtual
