#pragma once
// Scene step: environment CAD models (tables, fences, conveyors) placed in the cell.

#include <filesystem>

#include "wizard/pages/page.hpp"

class QLabel;
class QListWidget;

namespace pdk::gui {
class SchemaForm;
}

namespace pdk::wizard {

/// A list of environment meshes with a form for the selected one.
class EnvironmentPage : public Page {
  Q_OBJECT

 public:
  EnvironmentPage(Document& doc, ScenePanel& scene, QWidget* parent = nullptr);

  QString title() const override;
  QString help() const override;
  void refresh() override;
  QStringList problems() const override;

  /// Adds a CAD file from disk (copied into the document); false with the reason shown.
  bool addMesh(const std::filesystem::path& file);
  /// Removes the selected mesh.
  void removeSelected();

 private:
  void onFormEdited();
  void showSelected();

  QListWidget* list_ = nullptr;
  gui::SchemaForm* form_ = nullptr;
  QLabel* error_ = nullptr;
};

}  // namespace pdk::wizard
