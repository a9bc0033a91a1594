// Broken on purpose: registers one implementation, then throws. Nothing may be registered.

#include <stdexcept>

#include "engine/plugin/plugin_api.hpp"
#include "tests/plugins/broken/unused_localization.hpp"

PDK_REGISTER_PLUGIN(test_broken_throws, "1.0.0", registrar) {
  registrar.add<pdk::Localization, pdk::test_plugins::UnusedLocalization>("ThrowsLocalization");
  throw std::runtime_error("license file test.lic not found");
}
