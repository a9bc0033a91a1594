#pragma once
// Scene step: the robot (bundled model or a URDF from disk) and its base pose.

#include <filesystem>

#include "wizard/pages/page.hpp"

class QComboBox;
class QLabel;

namespace pdk::gui {
class SchemaForm;
}

namespace pdk::wizard {

/// Chooses the robot and places its base.
class RobotPage : public Page {
  Q_OBJECT

 public:
  RobotPage(Document& doc, ScenePanel& scene, QWidget* parent = nullptr);

  QString title() const override;
  QString help() const override;
  void refresh() override;
  QStringList problems() const override;

  /// Uses the URDF at `file` (copied into the document with its meshes); false with the reason
  /// shown on the page when it cannot be used.
  bool loadUrdf(const std::filesystem::path& file);
  gui::SchemaForm* form() const { return form_; }
  QComboBox* modelBox() const { return models_; }

 private:
  void onFormEdited();
  void onModelChosen(int index);
  void showInfo();

  QComboBox* models_ = nullptr;
  gui::SchemaForm* form_ = nullptr;
  QLabel* info_ = nullptr;
  QString error_;
};

}  // namespace pdk::wizard
