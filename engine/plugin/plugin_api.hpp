#pragma once
// The plugin SDK: what a plugin library includes to register its implementations.
//
//   #include "engine/plugin/plugin_api.hpp"
//   PDK_REGISTER_PLUGIN(my_plugin, "1.2.0", registrar) {
//     registrar.add<pdk::Localization, MyLocalization>("MyLocalization", "What it does");
//   }
//
// Each implementation class provides `static pdk::params::Schema schema();`.

#include <cstdint>

#include "engine/plugin/registrar.hpp"
#include "engine/version.hpp"

/// Bumped whenever a change to the service interfaces or core types breaks binary compatibility.
#define PDK_PLUGIN_ABI_VERSION 1u

extern "C" {
/// What a plugin library's entry point returns. Only C types: the engine reads the ABI fields
/// before it trusts anything C++ in the library.
struct pdk_plugin_info {
  std::uint32_t abi_version;  ///< PDK_PLUGIN_ABI_VERSION the plugin was built with
  std::uint32_t struct_size;  ///< sizeof(pdk_plugin_info) the plugin was built with
  const char* sdk_version;    ///< PDK_VERSION_STRING the plugin was built with
  const char* name;           ///< plugin (library) name
  const char* version;        ///< plugin version
  /// Registers the plugin's implementations; returns 0 on success, else writes a message into
  /// `error` (at most `error_size` bytes) and returns non-zero. Never throws.
  int (*register_implementations)(void* registrar, char* error, std::uint32_t error_size);
};
/// Signature of the entry point every plugin library exports.
typedef const pdk_plugin_info* (*pdk_plugin_entry_fn)(void);
}

/// Name of the exported entry point symbol.
#define PDK_PLUGIN_ENTRY_SYMBOL "pdk_plugin_entry"

namespace pdk::plugin::detail {
/// Calls `body` with a Registrar, turning any exception into an error message.
int runRegistration(void* registrar, char* error, std::uint32_t error_size,
                    void (*body)(Registrar&));
}  // namespace pdk::plugin::detail

#if defined(_WIN32)
#define PDK_PLUGIN_EXPORT __declspec(dllexport)
#else
#define PDK_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

// With PDK_STATIC_PLUGIN defined (tests that link a plugin statically) the entry point is named
// pdk_plugin_entry_<id> and is not exported, so several plugins can live in one binary.
#if defined(PDK_STATIC_PLUGIN)
#define PDK_PLUGIN_ENTRY_NAME(id) pdk_plugin_entry_##id
#define PDK_PLUGIN_ENTRY_VISIBILITY
#else
#define PDK_PLUGIN_ENTRY_NAME(id) pdk_plugin_entry
#define PDK_PLUGIN_ENTRY_VISIBILITY PDK_PLUGIN_EXPORT
#endif

/// Declares a plugin library `id` of the given version; the block that follows registers its
/// implementations through the Registrar named `registrar`.
#define PDK_REGISTER_PLUGIN(id, version_string, registrar)                                  \
  static void pdk_register_##id(::pdk::plugin::Registrar& registrar);                      \
  static int pdk_register_trampoline_##id(void* r, char* e, std::uint32_t n) {             \
    return ::pdk::plugin::detail::runRegistration(r, e, n, &pdk_register_##id);            \
  }                                                                                        \
  extern "C" PDK_PLUGIN_ENTRY_VISIBILITY const pdk_plugin_info* PDK_PLUGIN_ENTRY_NAME(id)( \
      void) {                                                                              \
    static const pdk_plugin_info info{PDK_PLUGIN_ABI_VERSION, sizeof(pdk_plugin_info),     \
                                      PDK_VERSION_STRING,     #id,                         \
                                      version_string,         &pdk_register_trampoline_##id}; \
    return &info;                                                                          \
  }                                                                                        \
  static void pdk_register_##id(::pdk::plugin::Registrar& registrar)
