#pragma once
// Grasp points step: click on the part to place grasp points, edit them in a table.

#include <Eigen/Core>

#include "wizard/pages/page.hpp"

class QCheckBox;
class QLabel;
class QSpinBox;
class QTableWidget;

namespace pdk::wizard {

/// Places grasp points on the part: a click on its surface in the 3D view adds one there with
/// the approach against the surface normal; the table edits position, approach direction,
/// approach distance, tolerances and priority; the part's symmetry is set below.
class GraspPage : public Page {
  Q_OBJECT

 public:
  GraspPage(Document& doc, ScenePanel& scene, QWidget* parent = nullptr);

  QString title() const override;
  QString help() const override;
  void refresh() override;
  QStringList problems() const override;
  void activate() override;

  /// Adds a grasp point at `point` (part frame, m) approaching against `normal` (outward).
  void addGraspAt(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
  /// Removes the selected grasp point.
  void removeSelected();
  QTableWidget* table() const { return table_; }

  /// Table columns.
  enum Column { Name, X, Y, Z, Ax, Ay, Az, Distance, Tilt, Rotation, Priority, ColumnCount };

 private:
  void onCellEdited(int row, int column);
  void onSymmetryEdited();

  QTableWidget* table_ = nullptr;
  QSpinBox* order_ = nullptr;
  QCheckBox* continuous_ = nullptr;
  QLabel* error_ = nullptr;
  bool filling_ = false;
};

}  // namespace pdk::wizard
