#include "wizard/pages/environment_page.hpp"

#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "app/widgets/schema_form.hpp"
#include "engine/cell/cell_json.hpp"
#include "wizard/model_import.hpp"
#include "wizard/pages/section_page.hpp"

namespace pdk::wizard {
namespace {

using nlohmann::json;

params::Schema placementSchema() {
  using namespace params;
  return {
      text("name").withLabel(QObject::tr("Name").toStdString()),
      pose("pose").withLabel(QObject::tr("Pose in the cell").toStdString()),
      meshUnitsDescriptor("units"),
  };
}

}  // namespace

EnvironmentPage::EnvironmentPage(Document& doc, ScenePanel& scene, QWidget* parent)
    : Page(doc, scene, parent) {
  setObjectName("page_environment");
  auto* layout = new QVBoxLayout(this);
  list_ = new QListWidget;
  list_->setObjectName("environmentList");
  list_->setMaximumHeight(140);
  auto* buttons = new QHBoxLayout;
  auto* add = new QPushButton(tr("Add CAD model…"));
  auto* remove = new QPushButton(tr("Remove"));
  buttons->addWidget(add);
  buttons->addWidget(remove);
  buttons->addStretch(1);
  form_ = new gui::SchemaForm;
  form_->setObjectName("form");
  form_->setSchema(placementSchema(), json::object(), "cell.environment");
  error_ = new QLabel;
  error_->setWordWrap(true);
  error_->setStyleSheet("color: #c0392b;");
  error_->hide();
  layout->addWidget(new QLabel(tr("Environment models (optional):")));
  layout->addWidget(list_);
  layout->addLayout(buttons);
  layout->addWidget(form_);
  layout->addWidget(error_);
  layout->addStretch(1);
  connect(add, &QPushButton::clicked, this, [this] {
    const QString file =
        QFileDialog::getOpenFileName(this, tr("Environment CAD model"), {}, tr(kCadFilter));
    if (!file.isEmpty()) addMesh(file.toStdString());
  });
  connect(remove, &QPushButton::clicked, this, &EnvironmentPage::removeSelected);
  connect(list_, &QListWidget::currentRowChanged, this, &EnvironmentPage::showSelected);
  connect(form_, &gui::SchemaForm::valuesChanged, this, &EnvironmentPage::onFormEdited);
  refresh();
}

QString EnvironmentPage::title() const { return tr("Environment"); }

QString EnvironmentPage::help() const {
  return tr("Add the fixed surroundings of the robot (STL, OBJ, DAE or PLY): tables, fences, "
            "conveyors. The planner avoids them.");
}

void EnvironmentPage::refresh() {
  const int row = list_->currentRow();
  list_->clear();
  for (const auto& m : doc_.cell().environment)
    list_->addItem(QString::fromStdString(m.name.empty() ? m.mesh : m.name));
  const int count = list_->count();
  list_->setCurrentRow(count == 0 ? -1 : std::clamp(row, 0, count - 1));
  showSelected();
}

void EnvironmentPage::showSelected() {
  const int row = list_->currentRow();
  const auto& env = doc_.cell().environment;
  form_->setEnabled(row >= 0 && row < static_cast<int>(env.size()));
  if (!form_->isEnabled()) return;
  const auto j = cell::toJson(doc_.cell())["environment"][row];
  form_->setValues({{"name", j["name"]}, {"pose", j["pose"]}, {"units", unitsOfScale(j["scale"])}});
}

bool EnvironmentPage::addMesh(const std::filesystem::path& file) {
  error_->hide();
  auto imported = doc_.importModel(file, "models/environment");
  if (!imported) {
    error_->setText(QString::fromStdString(imported.error().message));
    error_->show();
    return false;
  }
  cell::MeshPlacement m;
  m.name = file.stem().string();
  m.mesh = *imported;
  m.scale = 0.001;
  apply(tr("Add an environment model"), [&](DocumentState& s) { s.cell.environment.push_back(m); });
  refresh();
  list_->setCurrentRow(list_->count() - 1);
  return true;
}

void EnvironmentPage::removeSelected() {
  const int row = list_->currentRow();
  if (row < 0 || row >= static_cast<int>(doc_.cell().environment.size())) return;
  apply(tr("Remove an environment model"),
        [&](DocumentState& s) { s.cell.environment.erase(s.cell.environment.begin() + row); });
  refresh();
}

void EnvironmentPage::onFormEdited() {
  const int row = list_->currentRow();
  if (row < 0 || !form_->isValid()) return;
  json c = cell::toJson(doc_.cell());
  const json v = form_->values();
  c["environment"][row]["name"] = v.value("name", "");
  c["environment"][row]["pose"] = v["pose"];
  c["environment"][row]["scale"] = scaleOfUnits(v.value("units", "mm"));
  auto parsed = cell::cellFromJson(c);
  if (!parsed) {
    error_->setText(QString::fromStdString(parsed.error().message));
    error_->show();
    return;
  }
  error_->hide();
  apply(tr("Place an environment model"),
        [&](DocumentState& s) { s.cell.environment = parsed->environment; }, mergeKey(row));
  if (auto* item = list_->item(row)) item->setText(QString::fromStdString(v.value("name", "")));
}

QStringList EnvironmentPage::problems() const {
  QStringList out;
  for (const auto& m : doc_.cell().environment)
    if (!doc_.hasFile(m.mesh))
      out << tr("The environment model %1 is missing; add it again.").arg(QString::fromStdString(m.mesh));
  return out;
}

}  // namespace pdk::wizard
