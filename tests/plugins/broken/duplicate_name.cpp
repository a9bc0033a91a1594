// Broken on purpose: registers a fresh name, then TestLocalization, which the good plugin
// test_services already registers. Neither may be registered.

#include "engine/plugin/plugin_api.hpp"
#include "tests/plugins/broken/unused_localization.hpp"

PDK_REGISTER_PLUGIN(test_broken_duplicate, "1.0.0", registrar) {
  using pdk::test_plugins::UnusedLocalization;
  registrar.add<pdk::Localization, UnusedLocalization>("DuplicateFreshLocalization");
  registrar.add<pdk::Localization, UnusedLocalization>("TestLocalization");
}
