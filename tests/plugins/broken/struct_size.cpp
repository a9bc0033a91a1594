// Broken on purpose: the right ABI number but a plugin info block of another size, as a plugin
// built against a header with a field more or less would have.

#include "engine/plugin/plugin_api.hpp"
#include "tests/plugins/broken/unused_localization.hpp"

namespace {
int registerAll(void* registrar, char* error, std::uint32_t size) {
  return pdk::plugin::detail::runRegistration(
      registrar, error, size, [](pdk::plugin::Registrar& r) {
        r.add<pdk::Localization, pdk::test_plugins::UnusedLocalization>("StructSizeLocalization");
      });
}
}  // namespace

extern "C" PDK_PLUGIN_EXPORT const pdk_plugin_info* pdk_plugin_entry(void) {
  static const pdk_plugin_info info{PDK_PLUGIN_ABI_VERSION,
                                    static_cast<std::uint32_t>(sizeof(pdk_plugin_info) - 8),
                                    PDK_VERSION_STRING,
                                    "test_broken_struct_size",
                                    "1.0.0",
                                    &registerAll};
  return &info;
}
