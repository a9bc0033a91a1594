#pragma once
// Shared state of a virtual cell. Virtual services of different plugins meet here without
// depending on each other: the virtual camera owns the pile, the virtual robot moves the TCP,
// the virtual gripper attaches and releases parts. Real services never touch it.

#include <cstdint>
#include <mutex>
#include <optional>
#include <vector>

#include "engine/core/pose.hpp"

namespace pdk::sim {

/// Where a simulated part is.
enum class PartState { InBin, Attached, Removed };

/// One simulated part.
struct PartInstance {
  std::int64_t id = -1;
  Pose pose = Pose::Identity();  ///< world pose (follows the TCP while attached)
  PartState state = PartState::InBin;
};

/// Thread-safe shared world of the virtual services of one pipeline run.
class SimulatedCell {
 public:
  /// Replaces all parts (the virtual camera calls this after it fills and settles the bin).
  void setParts(std::vector<PartInstance> parts);
  /// Copy of all parts.
  std::vector<PartInstance> parts() const;
  /// Parts still in the bin.
  std::size_t partsInBin() const;
  /// Updates the resting poses of parts in the bin after physics (ids not found are ignored).
  void updateBinPoses(const std::vector<PartInstance>& settled);
  /// Increases whenever a part enters or leaves the bin, so the camera knows to re-settle.
  std::uint64_t pileVersion() const;
  /// Shakes the bin (a bin vibrator ran): the parts are kicked with speeds up to `speed` m/s
  /// and the pile re-settles at the next capture. Pulses before that capture merge (the
  /// strongest counts).
  void agitate(double speed);
  /// The agitation not yet applied to the physics, cleared by the call (the virtual camera).
  std::optional<double> takeAgitation();

  /// The robot's joints and TCP pose, set by the virtual robot as it moves.
  void setRobot(const std::vector<double>& joints, const Pose& worldFromTcp);
  std::optional<Pose> tcpPose() const;
  std::vector<double> joints() const;

  /// Attaches a part to the TCP with the given offset; false when it is not in the bin.
  bool attach(std::int64_t id, const Pose& tcpFromPart);
  /// The attached part, if any.
  std::optional<std::int64_t> attachedPart() const;
  /// Drops the attached part (without releasing it on purpose): it falls back into the bin.
  std::optional<std::int64_t> loseAttachedPart();
  /// Releases the attached part at its current pose; it leaves the bin when `outsideBin`.
  std::optional<std::int64_t> release(bool outsideBin);

  /// Simulated clock, seconds since the run started.
  double now() const;
  void advanceClock(double seconds);

 private:
  mutable std::mutex mutex_;
  std::vector<PartInstance> parts_;
  std::uint64_t pileVersion_ = 0;
  std::optional<double> agitation_;
  std::vector<double> joints_;
  std::optional<Pose> tcp_;
  std::optional<std::int64_t> attached_;
  Pose tcpFromAttached_ = Pose::Identity();
  double clock_ = 0;
};

}  // namespace pdk::sim
