#include "app/widgets/schema_form.hpp"

#include <map>

#include <QCheckBox>
#include <QFormLayout>
#include <QLabel>
#include <QVBoxLayout>

#include "app/widgets/field_editor.hpp"

namespace pdk::gui {
namespace {

/// True when `issuePath` is `editorPath` or lies inside it ("a.b", "a.b.c", "a.b[0]").
bool within(const std::string& issuePath, const std::string& editorPath) {
  if (issuePath.size() < editorPath.size() || issuePath.compare(0, editorPath.size(), editorPath))
    return false;
  if (issuePath.size() == editorPath.size()) return true;
  const char next = issuePath[editorPath.size()];
  return next == '.' || next == '[';
}

/// The innermost editor an issue belongs to, or null.
FieldEditor* ownerOf(const std::string& issuePath,
                     const std::vector<std::unique_ptr<FieldEditor>>& editors) {
  for (const auto& e : editors) {
    if (!within(issuePath, e->path())) continue;
    if (auto* inner = ownerOf(issuePath, e->children())) return inner;
    return e.get();
  }
  return nullptr;
}

void collect(const std::vector<std::unique_ptr<FieldEditor>>& editors,
             std::vector<FieldEditor*>& out) {
  for (const auto& e : editors) {
    out.push_back(e.get());
    collect(e->children(), out);
  }
}

}  // namespace

SchemaForm::SchemaForm(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  advancedToggle_ = new QCheckBox(tr("Show advanced parameters"));
  advancedToggle_->setObjectName("advancedToggle");
  connect(advancedToggle_, &QCheckBox::toggled, this, &SchemaForm::setShowAdvanced);
  summary_ = new QLabel;
  summary_->setObjectName("summary");
  summary_->setWordWrap(true);
  summary_->setStyleSheet("color: #c0392b;");
  summary_->hide();
  layout->addWidget(advancedToggle_);
  layout->addWidget(summary_);
  rebuild();
}

SchemaForm::~SchemaForm() = default;

void SchemaForm::setSchema(params::Schema schema, const nlohmann::json& values,
                           const std::string& pathPrefix) {
  schema_ = std::move(schema);
  prefix_ = pathPrefix;
  rebuild();
  setValues(values);
}

void SchemaForm::rebuild() {
  editors_.clear();
  if (body_) {
    layout()->removeWidget(body_);
    delete body_;
  }
  body_ = new QWidget;
  auto* form = new QFormLayout(body_);
  form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
  bool anyAdvanced = false;
  for (const auto& d : schema_) {
    const std::string path = prefix_.empty() ? d.key : prefix_ + "." + d.key;
    editors_.push_back(std::make_unique<FieldEditor>(d, path, [this] { onEdited(); }));
    editors_.back()->addTo(form);
    anyAdvanced = anyAdvanced || d.advanced;
    for (const auto& c : d.children) anyAdvanced = anyAdvanced || c.advanced;
  }
  if (schema_.empty()) form->addRow(new QLabel(tr("This implementation has no parameters.")));
  static_cast<QVBoxLayout*>(layout())->insertWidget(0, body_);
  advancedToggle_->setVisible(anyAdvanced);
  for (auto& e : editors_) e->setAdvancedVisible(showAdvanced_);
}

void SchemaForm::setValues(const nlohmann::json& values) {
  for (auto& e : editors_)
    e->setValue(values.is_object() ? values.value(e->descriptor().key, nlohmann::json())
                                   : nlohmann::json());
  showIssues();
}

nlohmann::json SchemaForm::values() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& e : editors_)
    if (auto v = e->value()) out[e->descriptor().key] = *v;
  return out;
}

std::vector<params::Issue> SchemaForm::issues() const {
  std::vector<params::Issue> out;
  for (const auto& e : editors_) {
    auto parse = e->parseIssues();
    out.insert(out.end(), parse.begin(), parse.end());
  }
  auto engine = params::validate(schema_, values(), prefix_);
  out.insert(out.end(), engine.begin(), engine.end());
  return out;
}

void SchemaForm::setShowAdvanced(bool show) {
  showAdvanced_ = show;
  if (advancedToggle_->isChecked() != show) advancedToggle_->setChecked(show);
  for (auto& e : editors_) e->setAdvancedVisible(show);
}

int SchemaForm::fieldCount() const {
  std::vector<FieldEditor*> all;
  collect(editors_, all);
  return static_cast<int>(all.size());
}

QWidget* SchemaForm::editorWidget(const std::string& dottedPath) const {
  std::vector<FieldEditor*> all;
  collect(editors_, all);
  const std::string full = prefix_.empty() ? dottedPath : prefix_ + "." + dottedPath;
  for (auto* e : all)
    if (e->path() == full || e->path() == dottedPath) return e->widget();
  return nullptr;
}

void SchemaForm::onEdited() {
  showIssues();
  emit valuesChanged();
}

void SchemaForm::showIssues() {
  std::vector<FieldEditor*> all;
  collect(editors_, all);
  std::map<FieldEditor*, std::vector<std::string>> messages;
  QStringList loose;
  const auto found = issues();
  for (const auto& issue : found) {
    if (auto* owner = ownerOf(issue.path, editors_)) {
      messages[owner].push_back(issue.describe());
      // An advanced field with a problem must not stay hidden.
      if (owner->descriptor().advanced && !showAdvanced_) setShowAdvanced(true);
    } else {
      loose << QString::fromStdString(issue.describe());
    }
  }
  for (auto* e : all) e->showMessages(messages[e]);
  summary_->setText(loose.join('\n'));
  summary_->setVisible(!loose.isEmpty());
  const bool valid = found.empty();
  if (valid != lastValid_) {
    lastValid_ = valid;
    emit validityChanged(valid);
  }
}

}  // namespace pdk::gui
