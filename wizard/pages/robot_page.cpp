#include "wizard/pages/robot_page.hpp"

#include <set>

#include <QComboBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "app/widgets/schema_form.hpp"
#include "engine/cell/cell_json.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "wizard/bundled_models.hpp"

namespace pdk::wizard {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

params::Schema robotSchema() {
  using namespace params;
  return {
      choice("mounting", {"custom", "floor", "ceiling", "wall"})
          .withLabel(QObject::tr("Mounting").toStdString())
          .defaults("custom"),
      pose("base_pose").withLabel(QObject::tr("Base pose in the cell").toStdString()),
      text("base_link").withLabel(QObject::tr("Base link").toStdString()),
      text("tip_link").withLabel(QObject::tr("Flange link").toStdString()).isRequired(),
  };
}

/// Root link and the only leaf of a URDF tree (empty when there are several leaves).
std::pair<std::string, std::string> chainEnds(const robot::RobotDescription& d) {
  std::set<std::string> children, parents;
  for (const auto& j : d.joints) {
    children.insert(j.child);
    parents.insert(j.parent);
  }
  std::string root, leaf;
  int leaves = 0;
  for (const auto& l : d.links) {
    if (!children.contains(l.name)) root = l.name;
    if (!parents.contains(l.name)) {
      leaf = l.name;
      ++leaves;
    }
  }
  return {root, leaves == 1 ? leaf : std::string()};
}

}  // namespace

RobotPage::RobotPage(Document& doc, ScenePanel& scene, QWidget* parent)
    : Page(doc, scene, parent) {
  setObjectName("page_robot");
  auto* layout = new QVBoxLayout(this);
  auto* row = new QHBoxLayout;
  models_ = new QComboBox;
  models_->setObjectName("robotModels");
  models_->addItem(tr("(no robot)"), QString());
  for (const auto& urdf : bundledModels("robot"))
    models_->addItem(QString::fromStdString(urdf.stem().string()),
                     QString::fromStdString(urdf.string()));
  auto* browse = new QPushButton(tr("Load URDF from disk…"));
  browse->setObjectName("loadUrdf");
  row->addWidget(new QLabel(tr("Robot model:")));
  row->addWidget(models_, 1);
  row->addWidget(browse);
  layout->addLayout(row);
  info_ = new QLabel;
  info_->setObjectName("robotInfo");
  info_->setWordWrap(true);
  layout->addWidget(info_);
  form_ = new gui::SchemaForm;
  form_->setObjectName("form");
  form_->setSchema(robotSchema(), json::object(), "cell.robot");
  layout->addWidget(form_);
  layout->addStretch(1);
  connect(models_, &QComboBox::activated, this, &RobotPage::onModelChosen);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Robot description"), {},
                                                      tr("URDF (*.urdf *.xml)"));
    if (!file.isEmpty()) loadUrdf(file.toStdString());
  });
  connect(form_, &gui::SchemaForm::valuesChanged, this, &RobotPage::onFormEdited);
  refresh();
}

QString RobotPage::title() const { return tr("Robot"); }

QString RobotPage::help() const {
  return tr("Choose a bundled robot or load a URDF, then place its base in the cell.");
}

void RobotPage::refresh() {
  const auto j = cell::toJson(doc_.cell());
  form_->setValues(j.value("robot", json::object()));
  form_->setEnabled(!doc_.cell().robot.urdf.empty());
  showInfo();
}

void RobotPage::onModelChosen(int index) {
  const QString file = models_->itemData(index).toString();
  if (file.isEmpty()) {
    apply(tr("Remove the robot"), [](DocumentState& s) {
      s.cell.robot = {};
      s.cell.homeJoints.clear();
      s.cell.dropJoints.clear();
    });
    refresh();
    return;
  }
  loadUrdf(file.toStdString());
}

bool RobotPage::loadUrdf(const fs::path& file) {
  error_.clear();
  auto description = robot::readUrdf(file);
  if (!description) {
    error_ = tr("This URDF cannot be used: %1").arg(QString::fromStdString(description.error().message));
    showInfo();
    return false;
  }
  auto imported = doc_.importModel(file, "models/robot");
  if (!imported) {
    error_ = QString::fromStdString(imported.error().message);
    showInfo();
    return false;
  }
  const auto [root, leaf] = chainEnds(*description);
  apply(tr("Choose the robot"), [&](DocumentState& s) {
    s.cell.robot.urdf = *imported;
    s.cell.robot.baseLink = root;
    s.cell.robot.tipLink = leaf;
    s.cell.homeJoints.clear();
    s.cell.dropJoints.clear();
  });
  if (auto model = doc_.robotModel()) {
    apply(tr("Choose the robot"), [&](DocumentState& s) {
      s.cell.homeJoints.assign(model->dof(), 0.0);
      s.cell.dropJoints.assign(model->dof(), 0.0);
    });
  }
  const int index = models_->findData(QString::fromStdString(file.string()));
  models_->setCurrentIndex(index >= 0 ? index : 0);
  if (index < 0) {
    models_->addItem(QString::fromStdString(file.stem().string()),
                     QString::fromStdString(file.string()));
    models_->setCurrentIndex(models_->count() - 1);
  }
  refresh();
  return true;
}

void RobotPage::onFormEdited() {
  error_.clear();
  if (form_->isValid() && !doc_.cell().robot.urdf.empty()) {
    json c = cell::toJson(doc_.cell());
    const json values = form_->values();
    for (const auto& [key, value] : values.items()) c["robot"][key] = value;
    auto parsed = cell::cellFromJson(c);
    if (!parsed) {
      error_ = QString::fromStdString(parsed.error().message);
    } else {
      apply(tr("Place the robot"), [&](DocumentState& s) { s.cell.robot = parsed->robot; },
            mergeKey(1));
    }
  }
  showInfo();
}

void RobotPage::showInfo() {
  QString text;
  if (!error_.isEmpty()) {
    text = error_;
  } else if (doc_.cell().robot.urdf.empty()) {
    text = tr("No robot chosen yet.");
  } else if (auto model = doc_.robotModel()) {
    text = tr("%1: %2 moving joints, chain %3 → %4")
               .arg(QString::fromStdString(model->name()))
               .arg(model->dof())
               .arg(QString::fromStdString(model->baseLink()),
                    QString::fromStdString(model->tipLink()));
  } else {
    text = tr("The robot does not load: %1").arg(doc_.robotError());
  }
  const bool bad = !error_.isEmpty() || (!doc_.cell().robot.urdf.empty() && !doc_.robotModel());
  info_->setStyleSheet(bad ? "color: #c0392b;" : "");
  info_->setText(text);
}

QStringList RobotPage::problems() const {
  QStringList out;
  if (doc_.cell().robot.urdf.empty()) out << tr("Choose a robot model.");
  else if (!doc_.robotModel()) out << tr("The robot does not load: %1").arg(doc_.robotError());
  for (const auto& issue : form_->issues()) out << QString::fromStdString(issue.describe());
  if (!error_.isEmpty()) out << error_;
  return out;
}

}  // namespace pdk::wizard
