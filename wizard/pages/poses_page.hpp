#pragma once
// Scene step: the home and drop poses, set by jogging the robot's joints or dragging the TCP.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "engine/core/pose.hpp"

#include "wizard/pages/page.hpp"

class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QRadioButton;
class QSlider;

namespace pdk::wizard {

/// Jogs the joints (slider and spin box per joint, degrees) for the home and the drop pose, or
/// drags the TCP frame in the 3D view (inverse kinematics seeded with the current joints, the
/// orientation kept); the 3D view shows the robot there. Every change is one undo step.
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
  /// Moves the TCP of the current pose to `target` by inverse kinematics, as a drag of the TCP
  /// frame does. Unreachable: the joints stay, the reason is shown, returns false.
  bool moveTcpTo(const Pose& target);
  /// The TCP of the current pose (forward kinematics with the cell's tool); nullopt without robot.
  std::optional<Pose> currentTcp() const;
  /// The plain-words line under the joints about the last drag (empty when it was reachable).
  QString dragMessage() const;

 private:
  std::vector<double> currentJoints() const;
  void rebuildControls();
  void showTcp();
  void placeHandle();
  void setJoints(const std::vector<double>& q, const QString& text, int key);

  Target target_ = Target::Home;
  QRadioButton* home_ = nullptr;
  QRadioButton* drop_ = nullptr;
  QGridLayout* grid_ = nullptr;
  QWidget* gridHost_ = nullptr;
  QLabel* tcp_ = nullptr;
  QLabel* drag_ = nullptr;
  int dragCount_ = 0;
  std::vector<QSlider*> sliders_;
  std::vector<QDoubleSpinBox*> spins_;
  std::size_t builtDof_ = 0;
  std::string builtFor_;
};

}  // namespace pdk::wizard
