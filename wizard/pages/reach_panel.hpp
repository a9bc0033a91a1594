#pragma once
// The bin page's reach check: a map of where the robot can pick from above (engine/checks/
// bin_reach), drawn in the 3D view, so that a bin out of reach is found while the cell is laid
// out, not at the first run.

#include <QWidget>

class QLabel;
class QPushButton;

namespace pdk::wizard {

class Document;
class ScenePanel;

class ReachPanel : public QWidget {
  Q_OBJECT

 public:
  ReachPanel(Document& doc, ScenePanel& scene, QWidget* parent = nullptr);

  /// Samples grid x grid pick positions and draws them; returns how many are reachable, or -1
  /// when the cell has no robot or its files are missing (the summary then says so).
  int check(int grid = 10);
  QString summary() const;

 private:
  Document& doc_;
  ScenePanel& scene_;
  QPushButton* button_ = nullptr;
  QLabel* summary_ = nullptr;
};

}  // namespace pdk::wizard
