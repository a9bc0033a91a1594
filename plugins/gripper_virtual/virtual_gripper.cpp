#include "plugins/gripper_virtual/virtual_gripper.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/core/text.hpp"

namespace pdk::plugins {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

}  // namespace

params::Schema VirtualGripper::schema() {
  using namespace params;
  return {
      choice("mode", {"from_cell", "vacuum", "magnet", "parallel_jaw"})
          .withLabel("Tool type")
          .defaults("from_cell")
          .withDoc("Which tool to simulate; from_cell uses the kind of the cell's tool."),
      real("contact_tolerance")
          .withLabel("Contact tolerance")
          .withUnit("mm")
          .range(0, 50)
          .defaults(3.0)
          .withDoc("Largest gap between the TCP point and the part surface that still grips."),
      real("tilt_limit")
          .withLabel("Tilt limit")
          .withUnit("deg")
          .range(0, 90)
          .defaults(30.0)
          .withDoc("Vacuum and magnet: largest angle between the TCP z axis and the surface "
                   "normal that still seals."),
      real("grip_time")
          .withLabel("Grip time")
          .withUnit("s")
          .range(0, 10)
          .defaults(0.3)
          .withDoc("Simulated time a grip takes (vacuum build-up, magnet on, jaws closing)."),
      real("release_time").withLabel("Release time").withUnit("s").range(0, 10).defaults(0.2),
      real("vacuum_level")
          .withLabel("Vacuum when holding")
          .withUnit("kPa")
          .range(-100, 0)
          .defaults(-60.0)
          .isAdvanced(),
      real("finger_length")
          .withLabel("Finger length")
          .withUnit("mm")
          .range(1, 500)
          .defaults(40.0)
          .inGroup("Parallel jaw")
          .withDoc("How far the fingers reach back from the TCP."),
      real("finger_width")
          .withLabel("Finger width")
          .withUnit("mm")
          .range(1, 500)
          .defaults(20.0)
          .inGroup("Parallel jaw")
          .withDoc("Width of the finger pads across the closing axis."),
      real("real_time_factor")
          .withLabel("Real-time factor")
          .range(0, 10)
          .defaults(0.0)
          .isAdvanced()
          .withDoc("Wall-clock seconds per simulated second (0: no waiting)."),
      real("grip_failure_probability")
          .withLabel("Grip failure probability")
          .range(0, 1)
          .defaults(0.0)
          .inGroup("Fault injection")
          .withDoc("Chance that a grip on a part in contact still fails (LostPart)."),
      real("loss_probability")
          .withLabel("Loss probability")
          .range(0, 1)
          .defaults(0.0)
          .inGroup("Fault injection")
          .withDoc("Chance that a gripped part falls off during the carry."),
      real("loss_after_distance")
          .withLabel("Loss after")
          .withUnit("mm")
          .range(0, 5000)
          .defaults(50.0)
          .inGroup("Fault injection")
          .isAdvanced()
          .withDoc("A part that is to be lost falls once the TCP moved this far from the grip."),
      boolean("supply_fault")
          .withLabel("Supply fault")
          .defaults(false)
          .inGroup("Fault injection")
          .withDoc("Simulates a lost air or power supply: every command fails (HardwareFault)."),
  };
}

Status VirtualGripper::configure(const nlohmann::json& p, const ServiceContext& context) {
  if (!context.cell)
    return fail(ErrorCode::InvalidInput, "VirtualGripper needs the cell (tool, part, bin)");
  cell_ = *context.cell;
  simulation_ = context.simulation;
  log_ = context.log;
  const auto mode = p.at("mode").get<std::string>();
  mode_ = mode == "vacuum"         ? cell::ToolKind::Vacuum
          : mode == "magnet"       ? cell::ToolKind::Magnet
          : mode == "parallel_jaw" ? cell::ToolKind::ParallelJaw
                                   : cell_.tool.kind;
  contactTolerance_ = p.at("contact_tolerance").get<double>() * 1e-3;
  tiltLimit_ = p.at("tilt_limit").get<double>() * kDeg;
  gripTime_ = p.at("grip_time").get<double>();
  releaseTime_ = p.at("release_time").get<double>();
  vacuumLevel_ = p.at("vacuum_level").get<double>();
  fingerLength_ = p.at("finger_length").get<double>() * 1e-3;
  fingerWidth_ = p.at("finger_width").get<double>() * 1e-3;
  realTimeFactor_ = p.at("real_time_factor").get<double>();
  gripFailureProbability_ = p.at("grip_failure_probability").get<double>();
  lossProbability_ = p.at("loss_probability").get<double>();
  lossAfterDistance_ = p.at("loss_after_distance").get<double>() * 1e-3;
  supplyFault_ = p.at("supply_fault").get<bool>();
  rng_.seed(context.seed * 0x9E3779B97F4A7C15ull + 0x67726970ull);

  surface_.reset();
  if (!cell_.part.mesh.empty()) {
    auto surface =
        geometry::PartSurface::load(context.resolve(cell_.part.mesh), cell_.part.meshScale, "cell.part.mesh");
    if (!surface) return std::unexpected(surface.error());
    surface_ = std::move(*surface);
  } else if (log_) {
    log_(LogLevel::Warning,
         "VirtualGripper: the cell has no part mesh, grips succeed by timing only");
  }
  return {};
}

Status VirtualGripper::connect(std::stop_token stop) {
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "connect cancelled");
  std::lock_guard lock(mutex_);
  connected_ = true;
  holding_ = false;
  heldId_ = -1;
  lossPending_ = false;
  opening_ = mode_ == cell::ToolKind::ParallelJaw ? cell_.tool.maxOpening : 0.0;
  halted_ = false;
  return {};
}

void VirtualGripper::disconnect() {
  std::lock_guard lock(mutex_);
  connected_ = false;
}

void VirtualGripper::halt() {
  {
    std::lock_guard lock(waitMutex_);
    halted_ = true;
  }
  wake_.notify_all();
  if (log_) {
    std::lock_guard lock(mutex_);
    log_(LogLevel::Warning,
         toolName() + " halted: it keeps " +
             (holding_ ? "holding part " + std::to_string(heldId_) : "its state") +
             " (the safe state)");
  }
}

std::string VirtualGripper::toolName() const {
  switch (mode_) {
    case cell::ToolKind::Vacuum:
      return "vacuum gripper";
    case cell::ToolKind::Magnet:
      return "magnet gripper";
    case cell::ToolKind::ParallelJaw:
      return "parallel-jaw gripper";
  }
  return "gripper";
}

bool VirtualGripper::simulatesContact() const {
  // A pile that was set (even to empty) is simulated; one never set means no virtual camera.
  return simulation_ && surface_ && simulation_->tcpPose() && simulation_->pileVersion() > 0;
}

ToolState VirtualGripper::currentState() const {
  ToolState s;
  s.holding = holding_;
  s.heldObjectId = holding_ ? heldId_ : -1;
  s.vacuumKpa = mode_ == cell::ToolKind::Vacuum && holding_ ? vacuumLevel_ : 0.0;
  s.opening = mode_ == cell::ToolKind::ParallelJaw ? opening_ : 0.0;
  return s;
}

Status VirtualGripper::wait(double seconds, const std::stop_token& stop) {
  if (realTimeFactor_ > 0 && seconds > 0) {
    // Registered before the lock: a token already stopped runs the callback right here.
    std::stop_callback onStop(stop, [this] {
      std::lock_guard inner(waitMutex_);
      wake_.notify_all();
    });
    std::unique_lock lock(waitMutex_);
    wake_.wait_for(lock, std::chrono::duration<double>(seconds * realTimeFactor_),
                   [&] { return halted_.load() || stop.stop_requested(); });
  }
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, toolName() + " command cancelled");
  if (halted_) return fail(ErrorCode::Aborted, toolName() + " halted during the command");
  if (simulation_) simulation_->advanceClock(seconds);
  return {};
}

Result<ToolResult> VirtualGripper::command(const ToolCommand& command, std::stop_token stop) {
  {
    std::lock_guard lock(mutex_);
    if (!connected_)
      return fail(ErrorCode::NotConnected, "the virtual " + toolName() + " is not connected");
  }
  halted_ = false;
  if (supplyFault_)
    return fail(ErrorCode::HardwareFault,
                mode_ == cell::ToolKind::Vacuum
                    ? "vacuum gripper: compressed-air supply pressure too low (injected supply "
                      "fault); check the air supply"
                    : toolName() + ": power supply lost (injected supply fault); check the supply");
  return command.action == ToolAction::Grip ? grip(command, stop) : release(stop);
}

std::optional<VirtualGripper::Contact> VirtualGripper::surfaceContact(const Pose& tcp,
                                                                      std::string& why) const {
  std::optional<Contact> best;
  std::optional<Contact> nearest;
  const Eigen::Vector3d point = tcp.translation();
  const Eigen::Vector3d axis = tcp.linear().col(2);
  for (const auto& part : simulation_->parts()) {
    if (part.state != sim::PartState::InBin) continue;
    const Eigen::Vector3d local = part.pose.inverse() * point;
    if (nearest && surface_->distanceBound(local) > nearest->distance) continue;
    const geometry::SurfaceHit hit = surface_->closest(local);
    const Eigen::Vector3d normal = part.pose.linear() * hit.normal;
    Contact c{part.id, hit.distance, std::acos(std::clamp(-normal.dot(axis), -1.0, 1.0)), 0,
              part.pose};
    if (!nearest || c.distance < nearest->distance) nearest = c;
    if (c.distance <= contactTolerance_ && c.tilt <= tiltLimit_ &&
        (!best || c.distance < best->distance))
      best = c;
  }
  if (!best) {
    why = nearest ? formatText(
                        "nearest part %lld is %.1f mm away, its surface tilted %.0f deg from the "
                        "tool axis; contact needs %.1f mm and %.0f deg",
                        static_cast<long long>(nearest->id), nearest->distance * 1e3,
                        nearest->tilt / kDeg, contactTolerance_ * 1e3, tiltLimit_ / kDeg)
                  : std::string("no part is left in the bin");
  }
  return best;
}

std::optional<VirtualGripper::Contact> VirtualGripper::jawContact(const Pose& tcp,
                                                                  double targetOpening,
                                                                  std::string& why) const {
  const double open = cell_.tool.maxOpening;
  std::optional<Contact> best;
  const Pose tcpInverse = tcp.inverse();
  why = "no part between the fingers";
  for (const auto& part : simulation_->parts()) {
    if (part.state != sim::PartState::InBin) continue;
    const Pose tcpFromPart = tcpInverse * part.pose;
    if (surface_->distanceBound(part.pose.inverse() * tcp.translation()) > open + fingerLength_)
      continue;
    double yMin = std::numeric_limits<double>::infinity(), yMax = -yMin;
    std::size_t inside = 0;
    for (const auto& s : surface_->samples()) {
      const Eigen::Vector3d p = tcpFromPart * s;
      if (std::abs(p.x()) > 0.5 * fingerWidth_ || p.z() < -fingerLength_ ||
          p.z() > contactTolerance_)
        continue;
      ++inside;
      yMin = std::min(yMin, p.y());
      yMax = std::max(yMax, p.y());
    }
    if (inside == 0) continue;
    if (!(yMin < 0 && yMax > 0)) {
      why = formatText("part %lld is beside the closing axis, not between the fingers",
                 static_cast<long long>(part.id));
      continue;
    }
    if (yMax > 0.5 * open || yMin < -0.5 * open) {
      why = formatText("part %lld is wider than the jaw opening %.1f mm where the fingers close",
                 static_cast<long long>(part.id), open * 1e3);
      continue;
    }
    const double width = yMax - yMin;
    if (width < targetOpening) {
      why = formatText(
          "part %lld is %.1f mm wide between the fingers, narrower than the target "
          "opening %.1f mm",
          static_cast<long long>(part.id), width * 1e3, targetOpening * 1e3);
      continue;
    }
    const double offCentre = std::abs(yMax + yMin) * 0.5;
    if (!best || offCentre < best->distance)
      best = Contact{part.id, offCentre, 0, width, part.pose};
  }
  return best;
}

Result<ToolResult> VirtualGripper::grip(const ToolCommand& command, std::stop_token stop) {
  {
    std::lock_guard lock(mutex_);
    if (holding_)
      return fail(ErrorCode::InvalidInput, "the " + toolName() + " already holds part " +
                                               std::to_string(heldId_) +
                                               "; release it before the next grip");
  }
  if (auto waited = wait(gripTime_, stop); !waited) return std::unexpected(waited.error());
  const bool failNow = gripFailureProbability_ > 0 &&
                       std::uniform_real_distribution<double>(0, 1)(rng_) < gripFailureProbability_;
  const bool loseLater =
      lossProbability_ > 0 && std::uniform_real_distribution<double>(0, 1)(rng_) < lossProbability_;

  std::lock_guard lock(mutex_);
  if (!simulatesContact()) {
    // No simulated TCP or pile to touch: succeed by timing only (documented in the header).
    if (failNow)
      return fail(ErrorCode::LostPart,
                  toolName() + " did not hold the part (injected grip failure)");
    holding_ = true;
    heldId_ = -1;
    lossPending_ = loseLater;
    gripTcp_.reset();
    if (mode_ == cell::ToolKind::ParallelJaw) opening_ = command.opening;
    return ToolResult{currentState(), gripTime_};
  }
  const Pose tcp = *simulation_->tcpPose();
  std::string why;
  const auto contact = mode_ == cell::ToolKind::ParallelJaw ? jawContact(tcp, command.opening, why)
                                                            : surfaceContact(tcp, why);
  if (!contact) {
    if (mode_ == cell::ToolKind::ParallelJaw) opening_ = command.opening;
    switch (mode_) {
      case cell::ToolKind::Vacuum:
        return fail(ErrorCode::LostPart,
                    "vacuum did not build up: no part under the cup (" + why + ")");
      case cell::ToolKind::Magnet:
        return fail(ErrorCode::LostPart,
                    "magnet picked up nothing: no part at the magnet face (" + why + ")");
      case cell::ToolKind::ParallelJaw:
        return fail(ErrorCode::LostPart, formatText("jaws closed to %.1f mm without a part: %s",
                                              command.opening * 1e3, why.c_str()));
    }
  }
  if (failNow)
    return fail(ErrorCode::LostPart,
                formatText("%s did not hold part %lld although it touched it (injected grip failure)",
                     toolName().c_str(), static_cast<long long>(contact->id)));
  if (!simulation_->attach(contact->id, tcp.inverse() * contact->worldFromPart))
    return fail(ErrorCode::LostPart,
                formatText("part %lld could not be attached: it is no longer in the bin",
                     static_cast<long long>(contact->id)));
  holding_ = true;
  heldId_ = contact->id;
  gripTcp_ = tcp;
  lossPending_ = loseLater;
  if (mode_ == cell::ToolKind::ParallelJaw) opening_ = contact->opening;
  return ToolResult{currentState(), gripTime_};
}

Result<ToolResult> VirtualGripper::release(std::stop_token stop) {
  if (auto waited = wait(releaseTime_, stop); !waited) return std::unexpected(waited.error());
  std::lock_guard lock(mutex_);
  if (simulation_ && simulation_->attachedPart()) {
    bool outside = true;
    if (auto tcp = simulation_->tcpPose()) {
      const Eigen::Vector3d inBin = cell_.bin.pose.inverse() * tcp->translation();
      outside = std::abs(inBin.x()) > 0.5 * cell_.bin.innerSize.x() ||
                std::abs(inBin.y()) > 0.5 * cell_.bin.innerSize.y();
    }
    simulation_->release(outside);
  }
  holding_ = false;
  heldId_ = -1;
  lossPending_ = false;
  gripTcp_.reset();
  if (mode_ == cell::ToolKind::ParallelJaw) opening_ = cell_.tool.maxOpening;
  return ToolResult{currentState(), releaseTime_};
}

Result<ToolState> VirtualGripper::state() {
  std::lock_guard lock(mutex_);
  if (!connected_)
    return fail(ErrorCode::NotConnected, "the virtual " + toolName() + " is not connected");
  if (holding_ && lossPending_) {
    // The part that is to be lost falls once the robot carried it far enough (at the first poll
    // when nothing tells where the TCP is).
    const bool simulated = heldId_ >= 0 && simulation_;
    const auto tcp = simulated ? simulation_->tcpPose() : std::nullopt;
    const bool carried =
        !tcp || !gripTcp_ ||
        (tcp->translation() - gripTcp_->translation()).norm() >= lossAfterDistance_;
    if (carried) {
      if (simulated) simulation_->loseAttachedPart();
      if (log_)
        log_(LogLevel::Warning,
             toolName() + " lost " +
                 (heldId_ >= 0 ? "part " + std::to_string(heldId_) : "the part") +
                 " during the carry (injected loss)");
      holding_ = false;
      heldId_ = -1;
      lossPending_ = false;
    }
  }
  if (holding_ && heldId_ >= 0 && simulation_ && simulation_->attachedPart() != heldId_) {
    holding_ = false;  // the simulation took the part away (e.g. the pile was refilled)
    heldId_ = -1;
  }
  return currentState();
}

}  // namespace pdk::plugins
