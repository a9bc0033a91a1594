// Broken on purpose: new implementation names, but the plugin id of the good plugin
// (test_services). A second library of the same name must not load.

#include "engine/plugin/plugin_api.hpp"
#include "tests/plugins/broken/unused_localization.hpp"

PDK_REGISTER_PLUGIN(test_services, "9.9.9", registrar) {
  registrar.add<pdk::Localization, pdk::test_plugins::UnusedLocalization>("ClashLocalization");
}
