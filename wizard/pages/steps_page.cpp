#include "wizard/pages/steps_page.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "app/widgets/schema_form.hpp"
#include "engine/pipeline/validation.hpp"

namespace pdk::wizard {
namespace {

using nlohmann::json;

const std::vector<std::string> kTargets = {"home", "above_pick", "pre_pick", "pick", "post_pick", "drop"};
const std::vector<std::string> kMotions = {"free", "linear"};
const std::vector<std::string> kTools = {"none", "grip", "release"};

params::Schema cycleSchema() {
  using namespace params;
  return {
      integer("max_grasp_attempts")
          .withLabel(QObject::tr("Grasps tried per cycle").toStdString())
          .range(1, 1000)
          .defaults(24),
      integer("max_consecutive_failures")
          .withLabel(QObject::tr("Failed cycles before a fault").toStdString())
          .range(1, 1000)
          .defaults(4),
      real("speed_override").withLabel(QObject::tr("Speed").toStdString()).withUnit("%").range(1, 100).defaults(100.0),
      integer("planning_budget_ms")
          .withLabel(QObject::tr("Planning time per motion").toStdString())
          .withUnit("ms")
          .range(10, 600000)
          .defaults(2000),
      real("bin_clearance")
          .withLabel(QObject::tr("Clearance above the bin rim").toStdString())
          .withUnit("m")
          .range(0, 2)
          .stepBy(0.01)
          .defaults(0.15),
      boolean("capture_ahead")
          .withLabel(QObject::tr("Capture the next frame during the drop").toStdString())
          .defaults(false)
          .withDoc(QObject::tr("Capture and localize while the robot is out of the camera's view "
                               "(from the step marked view_clear): perception hides behind "
                               "motion.").toStdString()),
      integer("seed").withLabel(QObject::tr("Random seed").toStdString()).atLeast(0).defaults(1).isAdvanced(),
  };
}

/// The recovery settings as the form shows them (recovery.agitate_bin and
/// recovery.unrecognised_parts of pipeline.json, flattened).
params::Schema recoverySchema() {
  using namespace params;
  return {
      boolean("shake_bin")
          .withLabel(QObject::tr("Shake the bin when nothing can be picked").toStdString())
          .defaults(true)
          .withDoc(QObject::tr("A vibrator on a robot controller output shakes the pile when "
                               "parts are found but none has a grasp left, or parts lie in the "
                               "bin that the localizer does not find.").toStdString()),
      text("vibrator_output")
          .withLabel(QObject::tr("Vibrator output").toStdString())
          .defaults("bin_vibrator")
          .withDoc(QObject::tr("The robot controller output wired to the vibrator.").toStdString()),
      real("pulse_seconds")
          .withLabel(QObject::tr("Shake duration").toStdString())
          .withUnit("s")
          .range(0.1, 60)
          .defaults(1.5),
      integer("max_shakes")
          .withLabel(QObject::tr("Shakes without a pick before the run ends").toStdString())
          .range(1, 100)
          .defaults(3),
      choice("unrecognised", {"shake", "capture_again", "stop"})
          .withLabel(QObject::tr("When parts lie in the bin but none is found").toStdString())
          .defaults("shake"),
      integer("unrecognised_attempts")
          .withLabel(QObject::tr("Such cycles in a row before the run stops").toStdString())
          .range(1, 100)
          .defaults(2),
      real("min_raised_area")
          .withLabel(QObject::tr("Raised area that means the bin is not empty").toStdString())
          .withUnit("cm2")
          .range(0.1, 10000)
          .defaults(4.0)
          .isAdvanced(),
  };
}

json recoveryValues(const pipeline::PipelineSpec& spec) {
  const pipeline::BinAgitation agitation = spec.agitation.value_or(pipeline::BinAgitation{});
  return {{"shake_bin", spec.agitation.has_value()},
          {"vibrator_output", agitation.output},
          {"pulse_seconds", agitation.pulseSeconds},
          {"max_shakes", agitation.maxAttempts},
          {"unrecognised", std::string(pipeline::toString(spec.unrecognised.action))},
          {"unrecognised_attempts", spec.unrecognised.maxAttempts},
          {"min_raised_area", spec.unrecognised.minAreaCm2}};
}

/// pipeline.json's "recovery" from the form's values.
json recoveryJson(const json& values) {
  json recovery = json::object();
  if (values.value("shake_bin", false))
    recovery["agitate_bin"] = {{"output", values.at("vibrator_output")},
                               {"pulse_seconds", values.at("pulse_seconds")},
                               {"max_attempts", values.at("max_shakes")}};
  recovery["unrecognised_parts"] = {{"action", values.at("unrecognised")},
                                    {"max_attempts", values.at("unrecognised_attempts")},
                                    {"min_area_cm2", values.at("min_raised_area")}};
  return recovery;
}

QComboBox* comboOf(const std::vector<std::string>& items, const std::string& current) {
  auto* box = new QComboBox;
  for (const auto& i : items) box->addItem(QString::fromStdString(i));
  box->setCurrentText(QString::fromStdString(current));
  return box;
}

}  // namespace

StepsPage::StepsPage(Document& doc, ScenePanel& scene, const plugin::Registry& registry,
                     QWidget* parent)
    : Page(doc, scene, parent), registry_(registry) {
  setObjectName("page_steps");
  auto* layout = new QVBoxLayout(this);
  auto* top = new QFormLayout;
  name_ = new QLineEdit;
  name_->setObjectName("pipelineName");
  top->addRow(tr("Pipeline name:"), name_);
  layout->addLayout(top);
  table_ = new QTableWidget(0, 4);
  table_->setObjectName("stepsTable");
  table_->setHorizontalHeaderLabels({tr("Step"), tr("Target"), tr("Motion"), tr("Tool")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  layout->addWidget(table_, 1);
  auto* buttons = new QHBoxLayout;
  auto* add = new QPushButton(tr("Add step"));
  auto* remove = new QPushButton(tr("Remove"));
  auto* up = new QPushButton(tr("Up"));
  auto* down = new QPushButton(tr("Down"));
  auto* standard = new QPushButton(tr("Standard cycle"));
  standard->setObjectName("standardSteps");
  for (auto* b : {add, remove, up, down, standard}) buttons->addWidget(b);
  buttons->addStretch(1);
  layout->addLayout(buttons);
  layout->addWidget(new QLabel(tr("Cycle settings:")));
  cycle_ = new gui::SchemaForm;
  cycle_->setObjectName("cycleForm");
  cycle_->setSchema(cycleSchema(), json::object(), "cycle");
  layout->addWidget(cycle_);
  layout->addWidget(new QLabel(tr("Recovery:")));
  recovery_ = new gui::SchemaForm;
  recovery_->setObjectName("recoveryForm");
  recovery_->setSchema(recoverySchema(), json::object(), "recovery");
  layout->addWidget(recovery_);
  connect(name_, &QLineEdit::textEdited, this, [this](const QString& text) {
    apply(tr("Rename the pipeline"), [&](DocumentState& s) { s.pipeline.name = text.toStdString(); },
          mergeKey(1));
  });
  connect(table_, &QTableWidget::cellChanged, this, [this] { onTableEdited(); });
  connect(add, &QPushButton::clicked, this, [this] {
    apply(tr("Add a step"), [](DocumentState& s) { s.pipeline.steps.push_back({"home", pipeline::StepTarget::Home}); });
    refresh();
  });
  connect(remove, &QPushButton::clicked, this, [this] {
    const int row = table_->currentRow();
    if (row < 0) return;
    apply(tr("Remove a step"), [&](DocumentState& s) { s.pipeline.steps.erase(s.pipeline.steps.begin() + row); });
    refresh();
  });
  connect(up, &QPushButton::clicked, this, [this] { move(-1); });
  connect(down, &QPushButton::clicked, this, [this] { move(+1); });
  connect(standard, &QPushButton::clicked, this, &StepsPage::useStandardSteps);
  connect(cycle_, &gui::SchemaForm::valuesChanged, this, [this] {
    if (!cycle_->isValid()) return;
    json spec = pipeline::toJson(doc_.pipeline());
    const json values = cycle_->values();
    for (const auto& [k, v] : values.items()) spec["cycle"][k] = v;
    auto parsed = pipeline::pipelineFromJson(spec);
    if (!parsed) return;
    apply(tr("Edit the cycle settings"), [&](DocumentState& s) { s.pipeline.cycle = parsed->cycle; },
          mergeKey(2));
  });
  connect(recovery_, &gui::SchemaForm::valuesChanged, this, [this] {
    if (!recovery_->isValid() || filling_) return;
    json spec = pipeline::toJson(doc_.pipeline());
    spec["recovery"] = recoveryJson(recovery_->values());
    auto parsed = pipeline::pipelineFromJson(spec);
    if (!parsed) return;
    apply(tr("Edit the recovery settings"), [&](DocumentState& s) {
      s.pipeline.agitation = parsed->agitation;
      s.pipeline.unrecognised = parsed->unrecognised;
    }, mergeKey(4));
  });
  refresh();
}

QString StepsPage::title() const { return tr("Action steps"); }

QString StepsPage::help() const {
  return tr("The motions of one picking cycle, in order: where the robot goes, how it moves and "
            "what the tool does there.");
}

void StepsPage::refresh() {
  filling_ = true;
  name_->setText(QString::fromStdString(doc_.pipeline().name));
  const auto& steps = doc_.pipeline().steps;
  table_->setRowCount(static_cast<int>(steps.size()));
  for (int r = 0; r < static_cast<int>(steps.size()); ++r) {
    const auto& st = steps[r];
    auto* name = table_->item(r, 0);
    if (!name) table_->setItem(r, 0, name = new QTableWidgetItem);
    name->setText(QString::fromStdString(st.name));
    const std::pair<int, std::pair<const std::vector<std::string>*, std::string>> cols[] = {
        {1, {&kTargets, std::string(pipeline::toString(st.target))}},
        {2, {&kMotions, std::string(pipeline::toString(st.motion))}},
        {3, {&kTools, std::string(pipeline::toString(st.tool))}}};
    for (const auto& [col, what] : cols) {
      auto* box = qobject_cast<QComboBox*>(table_->cellWidget(r, col));
      if (!box) {
        box = comboOf(*what.first, what.second);
        table_->setCellWidget(r, col, box);
        connect(box, &QComboBox::currentIndexChanged, this, [this] { onTableEdited(); });
      }
      box->setCurrentText(QString::fromStdString(what.second));
    }
  }
  cycle_->setValues(pipeline::toJson(doc_.pipeline())["cycle"]);
  recovery_->setValues(recoveryValues(doc_.pipeline()));
  filling_ = false;
}

void StepsPage::onTableEdited() {
  if (filling_) return;
  json spec = pipeline::toJson(doc_.pipeline());
  json steps = json::array();
  for (int r = 0; r < table_->rowCount(); ++r) {
    auto text = [&](int c) {
      return qobject_cast<QComboBox*>(table_->cellWidget(r, c))->currentText().toStdString();
    };
    json step = {{"name", table_->item(r, 0) ? table_->item(r, 0)->text().toStdString() : ""},
                 {"target", text(1)},
                 {"motion", text(2)}};
    if (text(3) != "none") step["tool"] = text(3);
    steps.push_back(step);
  }
  spec["steps"] = steps;
  auto parsed = pipeline::pipelineFromJson(spec);
  if (!parsed) return;
  apply(tr("Edit the action steps"), [&](DocumentState& s) { s.pipeline.steps = parsed->steps; },
        mergeKey(3));
}

void StepsPage::move(int delta) {
  const int row = table_->currentRow();
  const int to = row + delta;
  if (row < 0 || to < 0 || to >= table_->rowCount()) return;
  apply(tr("Reorder the steps"),
        [&](DocumentState& s) { std::swap(s.pipeline.steps[row], s.pipeline.steps[to]); });
  refresh();
  table_->selectRow(to);
}

void StepsPage::useStandardSteps() {
  apply(tr("Use the standard cycle"),
        [](DocumentState& s) { s.pipeline.steps = pipeline::standardSteps(); });
  refresh();
}

QStringList StepsPage::problems() const {
  QStringList out;
  for (const auto& issue : cycle_->issues()) out << QString::fromStdString(issue.describe());
  for (const auto& issue : recovery_->issues()) out << QString::fromStdString(issue.describe());
  for (const auto& issue : pipeline::validatePipeline(doc_.pipeline(), registry_, doc_.cell()))
    out << QString::fromStdString(issue.describe());
  return out;
}

}  // namespace pdk::wizard
