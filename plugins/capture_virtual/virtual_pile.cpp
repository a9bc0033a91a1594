#include "plugins/capture_virtual/virtual_pile.hpp"

#include <algorithm>
#include <set>

namespace pdk::capture_virtual {
namespace {

bool samePose(const Pose& a, const Pose& b) {
  return (a.translation() - b.translation()).norm() < 1e-6 && rotationAngleBetween(a, b) < 1e-6;
}

}  // namespace

VirtualPile::VirtualPile(const cell::Bin& bin, const PartCollisionModel& part,
                         const std::vector<TriangleMesh>& staticWorldMeshes, PileSettings settings,
                         std::shared_ptr<sim::SimulatedCell> simulation)
    : physics_(bin, part, settings.physics),
      settings_(settings),
      simulation_(std::move(simulation)),
      rng_(settings.seed) {
  for (const auto& mesh : staticWorldMeshes) physics_.addStaticMesh(mesh);
}

std::vector<sim::PartInstance> VirtualPile::settledParts() const {
  std::vector<sim::PartInstance> parts;
  for (const auto id : physics_.partIds())
    parts.push_back({id, *physics_.partPose(id), sim::PartState::InBin});
  return parts;
}

Status VirtualPile::fill(std::stop_token stop) {
  DropSettings drop = settings_.drop;
  auto report = fillBin(physics_, nextId_, drop, rng_, stop);
  if (!report) return std::unexpected(report.error());
  lastFill_ = *report;
  nextId_ += drop.count;
  if (simulation_) simulation_->setParts(settledParts());
  return {};
}

Status VirtualPile::initialize(std::stop_token stop) {
  if (simulation_) {
    const auto existing = simulation_->parts();
    if (!existing.empty()) {
      for (const auto& p : existing) {
        nextId_ = std::max(nextId_, p.id + 1);
        if (p.state == sim::PartState::InBin) physics_.addPart(p.id, p.pose);
      }
      seenVersion_ = simulation_->pileVersion();
      return {};
    }
  }
  if (auto status = fill(stop); !status) return status;
  if (simulation_) seenVersion_ = simulation_->pileVersion();
  return {};
}

Result<PileView> VirtualPile::update(std::stop_token stop) {
  PileView view;
  lastSettle_ = SettleReport{};
  if (!simulation_) {
    for (const auto& p : settledParts()) view.inBin.push_back({p.id, p.pose});
    return view;
  }

  auto parts = simulation_->parts();
  bool changed = simulation_->pileVersion() != seenVersion_;
  const bool empty = std::none_of(parts.begin(), parts.end(),
                                  [](const auto& p) { return p.state != sim::PartState::Removed; });
  if (settings_.refillWhenEmpty && empty) {
    for (const auto id : physics_.partIds()) physics_.removePart(id);
    if (auto status = fill(stop); !status) return std::unexpected(status.error());
    parts = simulation_->parts();
    changed = false;  // a fresh fill is settled already
  }

  std::set<std::int64_t> known;
  for (const auto& p : parts) {
    known.insert(p.id);
    switch (p.state) {
      case sim::PartState::Removed:
      case sim::PartState::Attached:
        if (physics_.hasPart(p.id)) {
          physics_.removePart(p.id);  // picked or carried: no longer part of the pile
          changed = true;
        }
        break;
      case sim::PartState::InBin: {
        const auto pose = physics_.partPose(p.id);
        if (!pose) {
          physics_.addPart(p.id, p.pose);  // released or lost above the bin: it falls back
          changed = true;
        } else if (!samePose(*pose, p.pose)) {
          physics_.resetPart(p.id, p.pose);
          changed = true;
        }
        break;
      }
    }
  }
  for (const auto id : physics_.partIds())
    if (!known.contains(id)) {
      physics_.removePart(id);  // someone replaced the pile
      changed = true;
    }

  if (const auto speed = simulation_->takeAgitation()) {
    // A vibrating floor throws every part up and about, again and again: up to `speed` upwards,
    // half of it sideways, a tumble of the same order at the part's size, kShakes times a tenth
    // of a second apart; parts that lean on or lie in each other come apart that way.
    constexpr int kShakes = 5;
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int shake = 0; shake < kShakes; ++shake) {
      for (const auto id : physics_.partIds()) {
        const Eigen::Vector3d linear(0.5 * *speed * unit(rng_), 0.5 * *speed * unit(rng_),
                                     *speed * (0.75 + 0.25 * unit(rng_)));
        const Eigen::Vector3d angular =
            Eigen::Vector3d(unit(rng_), unit(rng_), unit(rng_)) * (*speed / 0.05);
        physics_.kickPart(id, linear, angular);
      }
      physics_.step(static_cast<int>(physics_.settings().rateHz / 10));
    }
    changed = true;
  }

  if (changed) {
    auto settled = physics_.settle(stop);
    if (!settled) return std::unexpected(settled.error());
    lastSettle_ = *settled;
    simulation_->updateBinPoses(settledParts());
  }
  seenVersion_ = simulation_->pileVersion();

  for (const auto& p : simulation_->parts()) {
    if (p.state == sim::PartState::InBin) view.inBin.push_back({p.id, p.pose});
    if (p.state == sim::PartState::Attached) view.attached.push_back({p.id, p.pose});
  }
  return view;
}

}  // namespace pdk::capture_virtual
