#pragma once
// TwinController: keeps the 3D digital twin (app/view CellScene) in step with the engine: the
// live cloud, localized poses, the chosen grasp and the planned path from the events, and the
// robot and the parts from the simulated cell (sampled on a timer, so the robot moves along the
// trajectory it executes as the simulated clock advances).

#include <map>
#include <memory>
#include <string>

#include <QObject>
#include <QTimer>

#include "app/view/cell_scene.hpp"
#include "engine/pipeline/events.hpp"

namespace pdk::sim {
class SimulatedCell;
}

namespace pdk::monitor {

/// Drives a CellScene from engine events and the simulated cell.
class TwinController : public QObject {
  Q_OBJECT

 public:
  TwinController(gui::CellScene& scene, QObject* parent = nullptr);

  /// The simulated cell to sample (null for a real cell: the robot then jumps to the end of each
  /// executed step).
  void setSimulation(std::shared_ptr<sim::SimulatedCell> simulation);
  /// Samples the simulated cell now (the timer does it every `periodMs`).
  void sample();
  void setSamplePeriod(int periodMs) { timer_.setInterval(periodMs); }
  /// Whether the twin follows the live cell (off while the replay view uses the scene).
  void setLive(bool live);
  bool live() const { return live_; }
  void setCloudColoring(gui::CloudColoring coloring) { coloring_ = coloring; }
  /// Cloud points shown at most (the view thins larger clouds evenly).
  void setMaxCloudPoints(std::size_t points) { maxCloudPoints_ = points; }
  /// Valid cloud points shown for the last frame.
  std::size_t cloudPointsShown() const { return cloudPoints_; }
  /// Samples taken in which the robot's joints had changed.
  long robotUpdates() const { return robotUpdates_; }

 public slots:
  void onEvent(const pdk::pipeline::Event& event);

 private:
  gui::CellScene& scene_;
  std::shared_ptr<sim::SimulatedCell> simulation_;
  QTimer timer_;
  gui::CloudColoring coloring_ = gui::CloudColoring::Height;
  std::size_t maxCloudPoints_ = 400000;
  std::size_t cloudPoints_ = 0;
  long robotUpdates_ = 0;
  bool live_ = true;
  std::map<std::string, std::shared_ptr<const JointTrajectory>> planned_;
  std::vector<double> lastJoints_;
  std::vector<gui::PartMarker> lastParts_;  ///< shown; an unchanged sample costs no repaint
  bool partsShown_ = false;
};

}  // namespace pdk::monitor
