#pragma once
// VirtualGripper: a simulated vacuum cup, magnet or parallel-jaw gripper.
//
// With a simulated cell that knows both the TCP (a virtual robot moves it) and the pile (a virtual
// camera fills it), a grip is decided physically: vacuum and magnet grip the part whose surface is
// within the contact tolerance of the TCP point with its normal within the tilt limit of the TCP's
// z axis; parallel jaws grip a part that lies between the open fingers across the TCP's y axis
// (the closing axis) and close on it. The gripped part is attached to the TCP in the simulated
// cell; release drops it where it is, out of the bin when the TCP is outside the bin's footprint.
//
// Without that (a real robot or a real camera with this gripper) there is nothing to touch: a grip
// then always succeeds after its grip time and reports holding = true. Use it only to dry-run a
// cell without a tool.
//
// Faults: grip failures and losses during carry by probability, and a supply fault. halt() keeps
// vacuum, magnet and jaws holding, which is the safe state of all three.

#include <condition_variable>
#include <mutex>
#include <optional>
#include <random>

#include "engine/cell/cell.hpp"
#include "engine/params/schema.hpp"
#include "engine/services/gripper_control.hpp"
#include "engine/sim/simulated_cell.hpp"
#include "engine/geometry/part_surface.hpp"

namespace pdk::plugins {

class VirtualGripper : public GripperControl {
 public:
  static params::Schema schema();
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Status connect(std::stop_token stop) override;
  void disconnect() override;

  Result<ToolResult> command(const ToolCommand& command, std::stop_token stop) override;
  Result<ToolState> state() override;
  void halt() override;

  /// Which kind of tool it simulates.
  cell::ToolKind mode() const { return mode_; }
  /// Whether halt() was called since connect (the tool kept holding).
  bool halted() const { return halted_; }

 private:
  struct Contact {
    std::int64_t id = -1;
    double distance = 0;  ///< m (vacuum/magnet); jaw: distance of the part from the TCP
    double tilt = 0;      ///< rad between the TCP z axis and the surface normal
    double opening = 0;   ///< jaw opening when closed on the part, m
    Pose worldFromPart = Pose::Identity();
  };
  Result<ToolResult> grip(const ToolCommand& command, std::stop_token stop);
  Result<ToolResult> release(std::stop_token stop);
  /// Lets `seconds` pass on the simulated clock (and the wall clock times real_time_factor).
  Status wait(double seconds, const std::stop_token& stop);
  /// Nearest surface contact of any part in the bin; sets `why` to a description of the nearest
  /// part when none is in contact.
  std::optional<Contact> surfaceContact(const Pose& tcp, std::string& why) const;
  std::optional<Contact> jawContact(const Pose& tcp, double targetOpening, std::string& why) const;
  bool simulatesContact() const;
  ToolState currentState() const;
  std::string toolName() const;

  cell::Cell cell_;
  std::shared_ptr<sim::SimulatedCell> simulation_;
  std::optional<geometry::PartSurface> surface_;
  std::function<void(LogLevel, const std::string&)> log_;
  cell::ToolKind mode_ = cell::ToolKind::Vacuum;
  double contactTolerance_ = 0.003;
  double tiltLimit_ = 0.5236;
  double gripTime_ = 0.3;
  double releaseTime_ = 0.2;
  double vacuumLevel_ = -60;
  double fingerLength_ = 0.04;
  double fingerWidth_ = 0.02;
  double realTimeFactor_ = 0;
  double gripFailureProbability_ = 0;
  double lossProbability_ = 0;
  double lossAfterDistance_ = 0.05;
  bool supplyFault_ = false;
  std::mt19937_64 rng_{1};

  mutable std::mutex mutex_;
  bool connected_ = false;
  bool holding_ = false;
  std::int64_t heldId_ = -1;
  double opening_ = 0;
  bool lossPending_ = false;
  std::optional<Pose> gripTcp_;
  std::atomic<bool> halted_{false};
  std::mutex waitMutex_;
  std::condition_variable wake_;
};

}  // namespace pdk::plugins
