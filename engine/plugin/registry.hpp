#pragma once
// The plugin registry: loads plugin libraries and creates service implementations by name.

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/plugin/plugin_api.hpp"
#include "engine/plugin/registrar.hpp"

namespace pdk::plugin {

/// A loaded plugin library.
struct PluginInfo {
  std::string name;
  std::string version;
  std::string libraryPath;
  std::vector<std::string> implementations;  ///< "service/name" entries it registered
};

/// Holds every registered implementation. Libraries stay loaded for the life of the process.
/// Thread-safe: loading and lookups may happen from any thread.
class Registry {
 public:
  Registry() = default;
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  /// Loads one plugin library. On any error (not a library, missing entry point, ABI mismatch,
  /// registration that throws, duplicate name) nothing of it is registered and the registry
  /// stays as it was.
  Status loadLibrary(const std::filesystem::path& path);

  /// Loads every shared library in `dir` (not recursive); returns one error per library that
  /// failed, and keeps going after a failure.
  std::vector<Error> loadDirectory(const std::filesystem::path& dir);

  /// Registers a plugin linked into the executable (its entry point called directly).
  Status addStatic(pdk_plugin_entry_fn entry);

  /// The implementation registered under `name` for `service`, or null.
  const Implementation* find(ServiceType service, const std::string& name) const;

  /// Creates a new instance of an implementation; NotFound names the registered alternatives.
  Result<std::shared_ptr<Service>> create(ServiceType service, const std::string& name) const;

  /// All implementations, sorted by service then name.
  std::vector<const Implementation*> implementations() const;
  /// All implementations of one service type, sorted by name.
  std::vector<const Implementation*> implementations(ServiceType service) const;
  /// Plugins loaded so far.
  std::vector<PluginInfo> plugins() const;

  /// The plugin directories to search: $PDK_PLUGIN_PATH (':'-separated) first, then the build
  /// tree's and the install tree's plugin folders.
  static std::vector<std::filesystem::path> defaultPluginDirs();

 private:
  Status registerFrom(const pdk_plugin_info* info, const std::string& libraryPath);

  mutable std::mutex mutex_;
  std::map<std::pair<ServiceType, std::string>, Implementation> implementations_;
  std::vector<PluginInfo> plugins_;
};

/// Typed creation: an instance of `Interface` from the registry.
template <class Interface>
Result<std::shared_ptr<Interface>> createAs(const Registry& registry, const std::string& name) {
  auto service = registry.create(Interface::kType, name);
  if (!service) return std::unexpected(service.error());
  auto typed = std::dynamic_pointer_cast<Interface>(*service);
  if (!typed)
    return fail(ErrorCode::PluginError,
                "implementation '" + name + "' does not implement " +
                    std::string(toKey(Interface::kType)));
  return typed;
}

}  // namespace pdk::plugin
