#include "engine/sim/simulated_cell.hpp"

#include <algorithm>
#include <utility>

namespace pdk::sim {

void SimulatedCell::setParts(std::vector<PartInstance> parts) {
  std::lock_guard lock(mutex_);
  parts_ = std::move(parts);
  attached_.reset();
  ++pileVersion_;
}

std::vector<PartInstance> SimulatedCell::parts() const {
  std::lock_guard lock(mutex_);
  return parts_;
}

std::size_t SimulatedCell::partsInBin() const {
  std::lock_guard lock(mutex_);
  return static_cast<std::size_t>(std::count_if(
      parts_.begin(), parts_.end(), [](const auto& p) { return p.state == PartState::InBin; }));
}

void SimulatedCell::updateBinPoses(const std::vector<PartInstance>& settled) {
  std::lock_guard lock(mutex_);
  for (const auto& s : settled)
    for (auto& p : parts_)
      if (p.id == s.id && p.state == PartState::InBin) p.pose = s.pose;
}

std::uint64_t SimulatedCell::pileVersion() const {
  std::lock_guard lock(mutex_);
  return pileVersion_;
}

void SimulatedCell::agitate(double speed) {
  std::lock_guard lock(mutex_);
  agitation_ = std::max(agitation_.value_or(0.0), speed);
  ++pileVersion_;
}

std::optional<double> SimulatedCell::takeAgitation() {
  std::lock_guard lock(mutex_);
  return std::exchange(agitation_, std::nullopt);
}

void SimulatedCell::setRobot(const std::vector<double>& joints, const Pose& worldFromTcp) {
  std::lock_guard lock(mutex_);
  joints_ = joints;
  tcp_ = worldFromTcp;
  if (attached_)
    for (auto& p : parts_)
      if (p.id == *attached_) p.pose = worldFromTcp * tcpFromAttached_;
}

std::optional<Pose> SimulatedCell::tcpPose() const {
  std::lock_guard lock(mutex_);
  return tcp_;
}

std::vector<double> SimulatedCell::joints() const {
  std::lock_guard lock(mutex_);
  return joints_;
}

bool SimulatedCell::attach(std::int64_t id, const Pose& tcpFromPart) {
  std::lock_guard lock(mutex_);
  if (attached_) return false;
  for (auto& p : parts_) {
    if (p.id != id || p.state != PartState::InBin) continue;
    p.state = PartState::Attached;
    attached_ = id;
    tcpFromAttached_ = tcpFromPart;
    ++pileVersion_;
    return true;
  }
  return false;
}

std::optional<std::int64_t> SimulatedCell::attachedPart() const {
  std::lock_guard lock(mutex_);
  return attached_;
}

std::optional<std::int64_t> SimulatedCell::loseAttachedPart() { return release(false); }

std::optional<std::int64_t> SimulatedCell::release(bool outsideBin) {
  std::lock_guard lock(mutex_);
  if (!attached_) return std::nullopt;
  const auto id = *attached_;
  for (auto& p : parts_)
    if (p.id == id) p.state = outsideBin ? PartState::Removed : PartState::InBin;
  attached_.reset();
  ++pileVersion_;
  return id;
}

double SimulatedCell::now() const {
  std::lock_guard lock(mutex_);
  return clock_;
}

void SimulatedCell::advanceClock(double seconds) {
  std::lock_guard lock(mutex_);
  clock_ += seconds;
}

}  // namespace pdk::sim
