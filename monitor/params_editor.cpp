#include "monitor/params_editor.hpp"

#include <QPlainTextEdit>
#include <QVBoxLayout>

#ifdef PDK_HAVE_SCHEMA_FORM
#include "app/widgets/schema_form.hpp"
#endif

namespace pdk::monitor {

ParamsEditor::ParamsEditor(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
#ifdef PDK_HAVE_SCHEMA_FORM
  editor_ = new gui::SchemaForm(this);
#else
  auto* text = new QPlainTextEdit(this);
  text->setToolTip(tr("Parameters as JSON; checked against the implementation's schema on Run"));
  editor_ = text;
#endif
  layout->addWidget(editor_);
}

bool ParamsEditor::usesGeneratedForm() {
#ifdef PDK_HAVE_SCHEMA_FORM
  return true;
#else
  return false;
#endif
}

void ParamsEditor::setSchema(const params::Schema& schema, const nlohmann::json& values,
                             const std::string& prefix) {
  schema_ = schema;
  prefix_ = prefix;
#ifdef PDK_HAVE_SCHEMA_FORM
  static_cast<gui::SchemaForm*>(editor_)->setSchema(schema, values, prefix);
#else
  static_cast<QPlainTextEdit*>(editor_)->setPlainText(
      QString::fromStdString(params::withDefaults(schema, values).dump(2)));
#endif
}

nlohmann::json ParamsEditor::values() const {
#ifdef PDK_HAVE_SCHEMA_FORM
  return static_cast<gui::SchemaForm*>(editor_)->values();
#else
  auto parsed = nlohmann::json::parse(
      static_cast<QPlainTextEdit*>(editor_)->toPlainText().toStdString(), nullptr, false);
  return parsed.is_discarded() ? nlohmann::json() : parsed;
#endif
}

std::vector<params::Issue> ParamsEditor::issues() const {
#ifdef PDK_HAVE_SCHEMA_FORM
  return static_cast<gui::SchemaForm*>(editor_)->issues();
#else
  const auto v = values();
  if (!v.is_object()) {
    params::Issue issue;
    issue.path = prefix_;
    issue.message = "the parameters are not a JSON object; write them as {\"key\": value, ...}";
    return {issue};
  }
  return params::validate(schema_, v, prefix_);
#endif
}

}  // namespace pdk::monitor
