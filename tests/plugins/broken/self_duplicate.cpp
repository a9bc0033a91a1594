// Broken on purpose: registers the same service and name twice.

#include "engine/plugin/plugin_api.hpp"
#include "tests/plugins/broken/unused_localization.hpp"

PDK_REGISTER_PLUGIN(test_broken_self_duplicate, "1.0.0", registrar) {
  using pdk::test_plugins::UnusedLocalization;
  registrar.add<pdk::Localization, UnusedLocalization>("SelfDuplicateLocalization", "first");
  registrar.add<pdk::Localization, UnusedLocalization>("SelfDuplicateLocalization", "second");
}
