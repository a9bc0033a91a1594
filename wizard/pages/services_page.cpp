#include "wizard/pages/services_page.hpp"

#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>

#include "app/widgets/schema_form.hpp"
#include "engine/plugin/device_info.hpp"
#include "engine/plugin/registry.hpp"
#include "wizard/pages/device_test_panel.hpp"

namespace pdk::wizard {
namespace {
using nlohmann::json;

std::string prefixOf(ServiceType s) { return "services." + std::string(toKey(s)) + ".params"; }
}  // namespace

QString ServicesPage::serviceName(ServiceType service) {
  switch (service) {
    case ServiceType::Capture2D: return tr("2D capture");
    case ServiceType::Capture3D: return tr("3D capture");
    case ServiceType::Localization: return tr("Localization");
    case ServiceType::Grasping: return tr("Grasping");
    case ServiceType::PathPlanning: return tr("Path planning");
    case ServiceType::RobotControl: return tr("Robot control");
    case ServiceType::GripperControl: return tr("Gripper control");
  }
  return {};
}

ServicesPage::ServicesPage(Document& doc, ScenePanel& scene, const plugin::Registry& registry,
                           QWidget* parent)
    : Page(doc, scene, parent), registry_(registry) {
  setObjectName("page_services");
  auto* outer = new QVBoxLayout(this);
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  for (ServiceType s : allServiceTypes()) {
    auto* box = new QGroupBox(serviceName(s));
    auto* column = new QVBoxLayout(box);
    Row row;
    row.combo = new QComboBox;
    row.combo->setObjectName(QString::fromStdString("impl_" + std::string(toKey(s))));
    row.combo->addItem(s == ServiceType::Capture2D ? tr("(none)") : tr("(choose a plugin)"),
                       QString());
    for (const auto* impl : registry_.implementations(s))
      row.combo->addItem(QString::fromStdString(impl->name), QString::fromStdString(impl->name));
    row.description = new QLabel;
    row.description->setWordWrap(true);
    row.description->setStyleSheet("color: #555;");
    row.form = new gui::SchemaForm;
    row.form->setObjectName(QString::fromStdString("form_" + std::string(toKey(s))));
    column->addWidget(row.combo);
    column->addWidget(row.description);
    row.test = new DeviceTestPanel(registry_, [this, s] {
      const Row& r = rows_.at(s);
      return DeviceTestPanel::Request{s, r.combo->currentData().toString().toStdString(),
                                      r.form->values(), doc_.cell(), doc_.dataDir()};
    });
    row.test->setObjectName(QString::fromStdString("device_test_" + std::string(toKey(s))));
    column->addWidget(row.form);
    column->addWidget(row.test);
    layout->addWidget(box);
    rows_[s] = row;
    connect(row.combo, &QComboBox::activated, this, [this, s] { onChosen(s); });
    connect(row.form, &gui::SchemaForm::valuesChanged, this, [this, s] { onParamsEdited(s); });
  }
  layout->addStretch(1);
  scroll->setWidget(body);
  outer->addWidget(scroll);
  refresh();
}

QString ServicesPage::title() const { return tr("Services"); }

QString ServicesPage::help() const {
  return tr("Choose who serves each step of the cycle: a real device or algorithm, or a virtual "
            "one that simulates it. The parameters below come from the plugin.");
}

void ServicesPage::refresh() {
  for (ServiceType s : allServiceTypes()) showBinding(s);
}

void ServicesPage::showBinding(ServiceType s) {
  Row& row = rows_.at(s);
  const auto& services = doc_.pipeline().services;
  const auto it = services.find(s);
  const QString name = it == services.end() ? QString() : QString::fromStdString(it->second.plugin);
  int index = row.combo->findData(name);
  if (index < 0 && !name.isEmpty()) {  // not loaded: keep it visible so the problem is clear
    row.combo->addItem(tr("%1 (not installed)").arg(name), name);
    index = row.combo->count() - 1;
  }
  row.combo->setCurrentIndex(index);
  const auto* impl = name.isEmpty() ? nullptr : registry_.find(s, name.toStdString());
  row.description->setText(impl ? QString::fromStdString(impl->description)
                                : (name.isEmpty() ? (s == ServiceType::Capture2D ? tr("Not used.") : QString())
                                                  : tr("This plugin is not loaded.")));
  row.form->setVisible(impl != nullptr);
  const bool device = impl != nullptr && plugin::isDevice(*impl);
  if (row.test->property("implementation").toString() != name) {
    row.test->clear();
    row.test->setProperty("implementation", name);
  }
  row.test->setVisible(device);
  if (impl) {
    const json params = it->second.params;
    if (row.form->property("implementation").toString() != name) {
      row.form->setSchema(impl->schema, params, prefixOf(s));
      row.form->setProperty("implementation", name);
    } else {
      row.form->setValues(params);
    }
  }
}

bool ServicesPage::choose(ServiceType s, const QString& implementation) {
  Row& row = rows_.at(s);
  const int index = row.combo->findData(implementation);
  if (index < 0) return false;
  row.combo->setCurrentIndex(index);
  onChosen(s);
  return true;
}

void ServicesPage::onChosen(ServiceType s) {
  const QString name = rows_.at(s).combo->currentData().toString();
  apply(tr("Choose the %1 plugin").arg(serviceName(s)), [&](DocumentState& st) {
    if (name.isEmpty()) {
      st.pipeline.services.erase(s);
      return;
    }
    auto& binding = st.pipeline.services[s];
    if (binding.plugin != name.toStdString()) binding.params = json::object();
    binding.plugin = name.toStdString();
  });
  showBinding(s);
  // The form fills in defaults: store them so the archive says what runs.
  if (!name.isEmpty()) onParamsEdited(s);
}

void ServicesPage::onParamsEdited(ServiceType s) {
  const json values = rows_.at(s).form->values();
  apply(tr("Edit the %1 parameters").arg(serviceName(s)), [&](DocumentState& st) {
    auto it = st.pipeline.services.find(s);
    if (it != st.pipeline.services.end()) it->second.params = values;
  }, mergeKey(static_cast<int>(s)));
}

QStringList ServicesPage::problems() const {
  QStringList out;
  for (ServiceType s : allServiceTypes()) {
    const auto& services = doc_.pipeline().services;
    const auto it = services.find(s);
    if (it == services.end()) {
      if (s != ServiceType::Capture2D) out << tr("Choose a plugin for %1.").arg(serviceName(s));
      continue;
    }
    if (!registry_.find(s, it->second.plugin)) {
      out << tr("%1: the plugin %2 is not installed.").arg(serviceName(s), QString::fromStdString(it->second.plugin));
      continue;
    }
    for (const auto& issue : rows_.at(s).form->issues())
      out << QString::fromStdString(issue.describe());
  }
  return out;
}

}  // namespace pdk::wizard
