#pragma once
// Plugins step: an implementation and its parameters for each of the seven services.

#include <map>

#include "engine/services/service.hpp"
#include "wizard/pages/page.hpp"

class QComboBox;
class QLabel;

namespace pdk::plugin {
class Registry;
}
namespace pdk::gui {
class SchemaForm;
}

namespace pdk::wizard {

class DeviceTestPanel;

/// For each service a choice among the loaded implementations (virtual or real) and its
/// parameters in a form generated from the implementation's schema.
class ServicesPage : public Page {
  Q_OBJECT

 public:
  ServicesPage(Document& doc, ScenePanel& scene, const plugin::Registry& registry,
               QWidget* parent = nullptr);

  QString title() const override;
  QString help() const override;
  void refresh() override;
  QStringList problems() const override;

  /// Chooses the implementation of a service by name ("" for none, capture 2D only).
  bool choose(ServiceType service, const QString& implementation);
  QComboBox* implementationBox(ServiceType service) const { return rows_.at(service).combo; }
  gui::SchemaForm* form(ServiceType service) const { return rows_.at(service).form; }
  /// The "Test connection" button and its result, shown for devices only (plugin::isDevice).
  DeviceTestPanel* deviceTest(ServiceType service) const { return rows_.at(service).test; }

  /// Translated name of a service ("3D capture", ...).
  static QString serviceName(ServiceType service);

 private:
  struct Row {
    QComboBox* combo = nullptr;
    QLabel* description = nullptr;
    gui::SchemaForm* form = nullptr;
    DeviceTestPanel* test = nullptr;
  };
  void onChosen(ServiceType service);
  void onParamsEdited(ServiceType service);
  void showBinding(ServiceType service);

  const plugin::Registry& registry_;
  std::map<ServiceType, Row> rows_;
};

}  // namespace pdk::wizard
