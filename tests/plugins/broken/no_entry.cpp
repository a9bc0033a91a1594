// Broken on purpose: a shared library that links the engine but never uses PDK_REGISTER_PLUGIN,
// so it exports no pdk_plugin_entry.

#include "engine/plugin/plugin_api.hpp"

extern "C" PDK_PLUGIN_EXPORT int pdk_test_not_a_plugin(void) { return 42; }
