// Broken on purpose: an entry point that claims the next plugin ABI. The engine must refuse it
// before it calls anything in the library.

#include "engine/plugin/plugin_api.hpp"
#include "tests/plugins/broken/unused_localization.hpp"

namespace {
int registerAll(void* registrar, char* error, std::uint32_t size) {
  return pdk::plugin::detail::runRegistration(
      registrar, error, size, [](pdk::plugin::Registrar& r) {
        r.add<pdk::Localization, pdk::test_plugins::UnusedLocalization>("AbiLocalization");
      });
}
}  // namespace

extern "C" PDK_PLUGIN_EXPORT const pdk_plugin_info* pdk_plugin_entry(void) {
  static const pdk_plugin_info info{PDK_PLUGIN_ABI_VERSION + 1,
                                    sizeof(pdk_plugin_info),
                                    PDK_VERSION_STRING,
                                    "test_broken_abi",
                                    "1.0.0",
                                    &registerAll};
  return &info;
}
