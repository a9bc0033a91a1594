#pragma once
// A parameter form generated from any plugin's schema (engine/params/schema.hpp): one editor per
// descriptor, units as suffixes, ranges on spin boxes, groups as group boxes, an "advanced"
// toggle and inline validation messages from the engine's params::validate().

#include <memory>
#include <string>
#include <vector>

#include <QWidget>
#include <nlohmann/json.hpp>

#include "engine/params/schema.hpp"

class QCheckBox;
class QLabel;

namespace pdk::gui {

class FieldEditor;

/// Renders a params::Schema as a form and returns the edited values as JSON. Knows nothing of
/// the plugin: every widget comes from the descriptors' types.
class SchemaForm : public QWidget {
  Q_OBJECT

 public:
  explicit SchemaForm(QWidget* parent = nullptr);
  ~SchemaForm() override;

  /// Rebuilds the form for `schema`, filled with `values` (missing keys take the defaults).
  /// `pathPrefix` starts the dotted paths of validation messages, e.g. "localization".
  void setSchema(params::Schema schema, const nlohmann::json& values = nlohmann::json::object(),
                 const std::string& pathPrefix = {});
  /// The schema the form shows.
  const params::Schema& schema() const { return schema_; }

  /// Puts `values` into the editors (missing keys take the defaults) without emitting
  /// valuesChanged.
  void setValues(const nlohmann::json& values);
  /// The parameters as JSON: every value that has a default, was given or was edited.
  nlohmann::json values() const;

  /// Problems of values() against the schema, as the engine reports them (dotted paths) plus
  /// entries that cannot be parsed (a list typed as text that is not valid).
  std::vector<params::Issue> issues() const;
  /// True when issues() is empty.
  bool isValid() const { return issues().empty(); }

  /// Shows or hides the descriptors flagged advanced (hidden by default).
  void setShowAdvanced(bool show);
  bool showAdvanced() const { return showAdvanced_; }

  /// Number of editors built for schema entries, nested group fields included (a group counts
  /// as one entry and each of its fields as one more).
  int fieldCount() const;
  /// The editor widget of the entry at `dottedPath` ("group.key"), or null.
  QWidget* editorWidget(const std::string& dottedPath) const;

 signals:
  /// Any value was edited by the user.
  void valuesChanged();
  /// isValid() changed.
  void validityChanged(bool valid);

 private:
  void rebuild();
  void onEdited();
  void showIssues();

  params::Schema schema_;
  std::string prefix_;
  bool showAdvanced_ = false;
  bool lastValid_ = true;
  std::vector<std::unique_ptr<FieldEditor>> editors_;
  QWidget* body_ = nullptr;
  QCheckBox* advancedToggle_ = nullptr;
  QLabel* summary_ = nullptr;
};

}  // namespace pdk::gui
