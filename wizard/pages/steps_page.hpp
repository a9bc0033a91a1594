#pragma once
// Plugins step: the action steps of one cycle and the cycle settings.

#include "wizard/pages/page.hpp"

class QLabel;
class QLineEdit;
class QTableWidget;

namespace pdk::plugin {
class Registry;
}
namespace pdk::gui {
class SchemaForm;
}

namespace pdk::wizard {

/// Edits the sequence of action steps (target, motion, tool command) and the cycle settings;
/// its problems are the engine's whole-pipeline validation, so the last Next saves a pipeline
/// that runs.
class StepsPage : public Page {
  Q_OBJECT

 public:
  StepsPage(Document& doc, ScenePanel& scene, const plugin::Registry& registry,
            QWidget* parent = nullptr);

  QString title() const override;
  QString help() const override;
  void refresh() override;
  QStringList problems() const override;

  QTableWidget* table() const { return table_; }
  gui::SchemaForm* cycleForm() const { return cycle_; }
  gui::SchemaForm* recoveryForm() const { return recovery_; }
  /// Replaces the steps with the standard cycle.
  void useStandardSteps();

 private:
  void onTableEdited();
  void move(int delta);

  const plugin::Registry& registry_;
  QLineEdit* name_ = nullptr;
  QTableWidget* table_ = nullptr;
  gui::SchemaForm* cycle_ = nullptr;
  gui::SchemaForm* recovery_ = nullptr;
  bool filling_ = false;
};

}  // namespace pdk::wizard
