#pragma once
// Scene step: the home and drop poses, set by jogging the robot's joints.

#include <vector>

#include "wizard/pages/page.hpp"

class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QRadioButton;
class QSlider;

namespace pdk::wizard {

/// Jogs the joints (slider and spin box per joint, degrees) for the home and the drop pose; the
/// 3D view shows the robot there.
class PosesPage : public Page {
  Q_OBJECT

 public:
  /// Which pose is being jogged.
  enum class Target { Home, Drop };

  PosesPage(Document& doc, ScenePanel& scene, QWidget* parent = nullptr);

  QString title() const override;
  QString help() const override;
  void refresh() override;
  QStringList problems() const override;
  void activate() override;

  /// Chooses the pose the joint controls edit.
  void setTarget(Target target);
  /// Sets one joint of the current pose (radians), as the controls do.
  void setJoint(int index, double radians);

 private:
  std::vector<double> currentJoints() const;
  void rebuildControls();
  void showTcp();

  Target target_ = Target::Home;
  QRadioButton* home_ = nullptr;
  QRadioButton* drop_ = nullptr;
  QGridLayout* grid_ = nullptr;
  QWidget* gridHost_ = nullptr;
  QLabel* tcp_ = nullptr;
  std::vector<QSlider*> sliders_;
  std::vector<QDoubleSpinBox*> spins_;
  std::size_t builtDof_ = 0;
  std::string builtFor_;
};

}  // namespace pdk::wizard
