#pragma once
// Parameter editor of the replay panel: the generated form of app/widgets (SchemaForm) when it is
// built, else a JSON text editor checked with the engine's schema validation.

#include <vector>

#include <QWidget>
#include <nlohmann/json.hpp>

#include "engine/params/schema.hpp"

namespace pdk::monitor {

/// Edits one implementation's parameters.
class ParamsEditor : public QWidget {
  Q_OBJECT

 public:
  explicit ParamsEditor(QWidget* parent = nullptr);
  /// Shows `schema` filled with `values` (missing keys: defaults).
  void setSchema(const params::Schema& schema, const nlohmann::json& values,
                 const std::string& prefix);
  /// The edited parameters; a JSON text that does not parse gives an issue in issues().
  nlohmann::json values() const;
  /// Problems of values() against the schema (dotted paths), empty when valid.
  std::vector<params::Issue> issues() const;
  /// True when the generated form (app/widgets) is used.
  static bool usesGeneratedForm();

 private:
  params::Schema schema_;
  std::string prefix_;
  QWidget* editor_ = nullptr;
};

}  // namespace pdk::monitor
