#pragma once
// One editor of a SchemaForm: the widgets of one schema descriptor and their JSON value.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <nlohmann/json.hpp>

#include "engine/params/schema.hpp"

class QFormLayout;
class QLabel;
class QWidget;

namespace pdk::gui {

/// Builds the widget of one descriptor (recursively for groups), reads and writes its value.
class FieldEditor : public QObject {
  Q_OBJECT

 public:
  /// `path` is the dotted path of the value; `edited` is called on every user edit.
  FieldEditor(params::Descriptor descriptor, std::string path, std::function<void()> edited);
  ~FieldEditor() override;

  /// Adds this editor's row (label, editor, message line) to `layout`.
  void addTo(QFormLayout* layout);
  /// Puts a value in (null: the default, or empty).
  void setValue(const nlohmann::json& value);
  /// The value, or nothing when it is unset and has no default (the key is then left out).
  std::optional<nlohmann::json> value() const;
  /// Problems the widgets can see before the engine does (text that does not parse).
  std::vector<params::Issue> parseIssues() const;
  /// Shows `messages` under the editor, or hides the message line when empty.
  void showMessages(const std::vector<std::string>& messages);
  /// Shows or hides the row (advanced descriptors); groups pass it to their fields.
  void setAdvancedVisible(bool show);

  const params::Descriptor& descriptor() const { return descriptor_; }
  const std::string& path() const { return path_; }
  /// The widget that edits the value (a group box for groups).
  QWidget* widget() const { return editor_; }
  /// Nested editors (groups only).
  const std::vector<std::unique_ptr<FieldEditor>>& children() const { return children_; }

 private:
  void build();
  void markEdited();

  params::Descriptor descriptor_;
  std::string path_;
  std::function<void()> edited_;
  bool explicit_ = false;  ///< given in setValue or edited: always part of value()
  /// A number without a default that may stay unset: its spin box's lowest step reads "not
  /// set" and leaves it out of value() (the device or plugin keeps its own).
  bool unsetAllowed_ = false;
  bool loading_ = false;
  QWidget* editor_ = nullptr;
  QWidget* container_ = nullptr;
  QLabel* label_ = nullptr;
  QLabel* message_ = nullptr;
  QFormLayout* layout_ = nullptr;
  std::vector<QWidget*> parts_;  ///< the input widgets, in value order
  std::vector<std::unique_ptr<FieldEditor>> children_;
};

}  // namespace pdk::gui
