#include "monitor/twin_controller.hpp"

#include <algorithm>

#include "engine/sim/simulated_cell.hpp"

namespace pdk::monitor {

using pipeline::EventType;

TwinController::TwinController(gui::CellScene& scene, QObject* parent)
    : QObject(parent), scene_(scene) {
  timer_.setInterval(33);
  connect(&timer_, &QTimer::timeout, this, &TwinController::sample);
}

void TwinController::setSimulation(std::shared_ptr<sim::SimulatedCell> simulation) {
  simulation_ = std::move(simulation);
  if (simulation_ && live_)
    timer_.start();
  else
    timer_.stop();
  sample();
}

void TwinController::setLive(bool live) {
  if (live_ == live) return;
  live_ = live;
  if (live_ && simulation_)
    timer_.start();
  else
    timer_.stop();
  if (!live_) scene_.setParts({});
  lastJoints_.clear();
  partsShown_ = false;
  sample();
}

void TwinController::sample() {
  if (!simulation_ || !live_) return;
  auto joints = simulation_->joints();
  if (!joints.empty() && joints != lastJoints_) {
    scene_.setJointPositions(joints);
    lastJoints_ = std::move(joints);
    ++robotUpdates_;
  }
  std::vector<gui::PartMarker> parts;
  for (const auto& p : simulation_->parts())
    if (p.state != sim::PartState::Removed)
      parts.push_back({p.id, p.pose, p.state == sim::PartState::Attached});
  // Sampled 30 times a second: only a change is worth a repaint of the twin.
  const auto same = [](const gui::PartMarker& a, const gui::PartMarker& b) {
    return a.id == b.id && a.attached == b.attached && a.pose.matrix() == b.pose.matrix();
  };
  if (partsShown_ &&
      std::equal(parts.begin(), parts.end(), lastParts_.begin(), lastParts_.end(), same))
    return;
  scene_.setParts(parts);
  lastParts_ = std::move(parts);
  partsShown_ = true;
}

void TwinController::onEvent(const pipeline::Event& e) {
  if (!live_) setLive(true);  // the live cell runs again: back from the replay view
  switch (e.type) {
    case EventType::CycleStarted:
      planned_.clear();
      scene_.setGrasp(std::nullopt);
      scene_.clearPath();
      break;
    case EventType::FrameCaptured:
      if (e.frame)
        cloudPoints_ =
            scene_.setCloud(e.frame->cloud, e.frame->worldFromCamera, coloring_, maxCloudPoints_);
      break;
    case EventType::PosesFound:
      scene_.setPoses(e.poses);
      break;
    case EventType::GraspChosen:
      scene_.setGrasp(e.grasp);
      scene_.clearPath();
      break;
    case EventType::TrajectoryPlanned:
      if (e.trajectory) {
        planned_[e.step] = e.trajectory;
        scene_.addTrajectoryPath(*e.trajectory);
      }
      break;
    case EventType::StepExecuted:
      // A real robot publishes no simulated joints: show where the step ended.
      if (!simulation_ || simulation_->joints().empty())
        if (auto it = planned_.find(e.step); it != planned_.end() && !it->second->empty())
          scene_.setJointPositions(it->second->points.back().positions);
      sample();
      break;
    case EventType::CycleFinished:
      sample();
      break;
    default:
      break;
  }
}

}  // namespace pdk::monitor
