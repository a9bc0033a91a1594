#pragma once
// The wizard's 3D view: the document's cell drawn by app/view, kept up to date with the document.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <QString>
#include <QWidget>

#include "engine/cell/cell.hpp"

class QLabel;

namespace pdk::gui {
class SceneView;
class CellScene;
class TcpHandle;
struct ReachMarker;
}

namespace pdk::wizard {

class Document;

/// A SceneView with the document's cell. Pages choose what it shows (the whole cell with the
/// robot at some joints, or the part alone with its grasp points); clicks on the part are
/// reported as pointPicked in the part frame.
class ScenePanel : public QWidget {
  Q_OBJECT

 public:
  explicit ScenePanel(Document& doc, QWidget* parent = nullptr);
  ~ScenePanel() override;

  /// The whole cell, robot at the home joints (or zero when there are none).
  void showCell();
  /// The whole cell with the robot at `q`.
  void showJoints(const std::vector<double>& q);
  /// The part alone at the origin with markers for its grasp points (`selected` highlighted).
  void showPart(int selected = -1);
  /// Draws a reach map over the bin (green reachable, red not) until the cell changes.
  void showReach(const std::vector<gui::ReachMarker>& markers);
  /// True while showPart() is in effect.
  bool showingPart() const { return partMode_; }

  gui::SceneView* view() const { return view_; }
  /// The scene's actors (for checks of what is drawn).
  gui::CellScene* cellScene() const { return scene_; }
  /// The draggable TCP frame of the home/drop step; hidden by showCell() and showPart().
  gui::TcpHandle* tcpHandle() const { return handle_; }
  /// What the view could not load (missing meshes, a bad URDF), empty when all is shown.
  QString loadProblems() const { return problems_; }
  /// How often the cell was loaded into the view (for the tests: a name edit loads nothing).
  int sceneLoads() const { return sceneLoads_; }

 signals:
  /// A click on a mesh: point and outward surface normal (part frame in showPart mode).
  void pointPicked(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);

 private:
  void onDocumentChanged();
  void applyMode();

  Document& doc_;
  gui::SceneView* view_ = nullptr;
  gui::CellScene* scene_ = nullptr;
  gui::TcpHandle* handle_ = nullptr;
  QLabel* status_ = nullptr;
  std::string loadedKey_;
  QString problems_;
  bool partMode_ = false;
  int selected_ = -1;
  std::vector<double> joints_;
  bool customJoints_ = false;
  bool framedOnce_ = false;
  int sceneLoads_ = 0;
};

}  // namespace pdk::wizard
