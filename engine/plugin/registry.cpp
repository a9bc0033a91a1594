#include "engine/plugin/registry.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "engine/plugin/plugin_paths.hpp"

namespace pdk::plugin {

namespace detail {
int runRegistration(void* registrar, char* error, std::uint32_t error_size,
                    void (*body)(Registrar&)) {
  auto write = [&](const char* message) {
    if (error && error_size > 0) {
      std::strncpy(error, message, error_size - 1);
      error[error_size - 1] = '\0';
    }
  };
  try {
    body(*static_cast<Registrar*>(registrar));
    return 0;
  } catch (const std::exception& e) {
    write(e.what());
  } catch (...) {
    write("unknown exception");
  }
  return 1;
}
}  // namespace detail

namespace {

std::string implementationKey(const Implementation& impl) {
  return std::string(toKey(impl.service)) + "/" + impl.name;
}

bool isSharedLibrary(const std::filesystem::path& p) {
#if defined(_WIN32)
  return p.extension() == ".dll";
#elif defined(__APPLE__)
  return p.extension() == ".dylib" || p.extension() == ".so";
#else
  return p.extension() == ".so";
#endif
}

}  // namespace

Status Registry::loadLibrary(const std::filesystem::path& path) {
  const std::string where = path.string();
  if (!std::filesystem::exists(path))
    return fail(ErrorCode::NotFound, "plugin library '" + where + "' does not exist");

  // RTLD_LOCAL keeps each plugin's own dependencies from clashing with another plugin's.
  void* handle = dlopen(where.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* reason = dlerror();
    return fail(ErrorCode::PluginError, "cannot load plugin library '" + where +
                                            "': " + (reason ? reason : "unknown reason"));
  }
  dlerror();
  void* symbol = dlsym(handle, PDK_PLUGIN_ENTRY_SYMBOL);
  if (!symbol) {
    dlclose(handle);
    return fail(ErrorCode::PluginError, "'" + where + "' is not a PickingDK plugin: it exports no " +
                                            PDK_PLUGIN_ENTRY_SYMBOL +
                                            "() (did it use PDK_REGISTER_PLUGIN?)");
  }
  auto entry = reinterpret_cast<pdk_plugin_entry_fn>(symbol);
  auto status = registerFrom(entry(), where);
  // A rejected library registered nothing, so nothing refers to its code and it can go.
  // Accepted libraries stay loaded for the life of the process.
  if (!status) dlclose(handle);
  return status;
}

Status Registry::addStatic(pdk_plugin_entry_fn entry) { return registerFrom(entry(), ""); }

Status Registry::registerFrom(const pdk_plugin_info* info, const std::string& libraryPath) {
  const std::string where = libraryPath.empty() ? "statically linked plugin" : "'" + libraryPath + "'";
  if (!info) return fail(ErrorCode::PluginError, where + " returned no plugin information");
  // Check the C fields in order of trust: ABI version first, then the struct's size.
  if (info->abi_version != PDK_PLUGIN_ABI_VERSION) {
    return fail(ErrorCode::AbiMismatch,
                where + " was built for plugin ABI " + std::to_string(info->abi_version) +
                    " but this engine has ABI " + std::to_string(PDK_PLUGIN_ABI_VERSION) +
                    "; rebuild the plugin against PickingDK " PDK_VERSION_STRING);
  }
  if (info->struct_size != sizeof(pdk_plugin_info)) {
    return fail(ErrorCode::AbiMismatch,
                where + " has a plugin info of " + std::to_string(info->struct_size) +
                    " bytes, this engine expects " + std::to_string(sizeof(pdk_plugin_info)) +
                    "; rebuild the plugin against PickingDK " PDK_VERSION_STRING);
  }
  if (!info->name || !info->version || !info->register_implementations)
    return fail(ErrorCode::PluginError, where + " has an incomplete plugin information block");

  Registrar registrar;
  char message[512] = {0};
  if (info->register_implementations(&registrar, message, sizeof(message)) != 0) {
    return fail(ErrorCode::PluginError, "plugin '" + std::string(info->name) + "' (" + where +
                                            ") failed while registering: " + message);
  }

  std::lock_guard lock(mutex_);
  // All or nothing: check every name before adding any.
  for (std::size_t i = 0; i < registrar.pending().size(); ++i) {
    const auto& impl = registrar.pending()[i];
    if (impl.name.empty())
      return fail(ErrorCode::PluginError, "plugin '" + std::string(info->name) + "' (" + where +
                                              ") registered an implementation without a name");
    const auto existing = implementations_.find({impl.service, impl.name});
    if (existing != implementations_.end()) {
      return fail(ErrorCode::DuplicateName,
                  "plugin '" + std::string(info->name) + "' (" + where + ") registers " +
                      implementationKey(impl) + ", already registered by plugin '" +
                      existing->second.pluginName + "'; rename one of them");
    }
    for (std::size_t j = 0; j < i; ++j) {
      const auto& other = registrar.pending()[j];
      if (other.service == impl.service && other.name == impl.name)
        return fail(ErrorCode::DuplicateName, "plugin '" + std::string(info->name) + "' (" +
                                                  where + ") registers " +
                                                  implementationKey(impl) + " twice");
    }
  }
  for (const auto& p : plugins_) {
    if (p.name == info->name)
      return fail(ErrorCode::DuplicateName, "a plugin named '" + std::string(info->name) +
                                                "' is already loaded from '" + p.libraryPath +
                                                "'; " + where + " was not loaded");
  }

  PluginInfo plugin{info->name, info->version, libraryPath, {}};
  for (auto& impl : registrar.pending()) {
    impl.pluginName = info->name;
    impl.pluginVersion = info->version;
    impl.libraryPath = libraryPath;
    plugin.implementations.push_back(implementationKey(impl));
    auto key = std::make_pair(impl.service, impl.name);
    implementations_.emplace(std::move(key), std::move(impl));
  }
  plugins_.push_back(std::move(plugin));
  return {};
}

std::vector<Error> Registry::loadDirectory(const std::filesystem::path& dir) {
  std::vector<Error> errors;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    errors.push_back({ErrorCode::NotFound, "plugin directory '" + dir.string() + "' does not exist"});
    return errors;
  }
  std::vector<std::filesystem::path> libraries;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.is_regular_file() && isSharedLibrary(entry.path())) libraries.push_back(entry.path());
  std::sort(libraries.begin(), libraries.end());  // a stable load order gives stable errors
  for (const auto& library : libraries)
    if (auto status = loadLibrary(library); !status) errors.push_back(status.error());
  return errors;
}

const Implementation* Registry::find(ServiceType service, const std::string& name) const {
  std::lock_guard lock(mutex_);
  const auto it = implementations_.find({service, name});
  return it == implementations_.end() ? nullptr : &it->second;
}

Result<std::shared_ptr<Service>> Registry::create(ServiceType service, const std::string& name) const {
  const Implementation* impl = find(service, name);
  if (!impl) {
    std::string known;
    for (const auto* other : implementations(service)) known += (known.empty() ? "" : ", ") + other->name;
    return fail(ErrorCode::NotFound, "no " + std::string(toKey(service)) + " implementation named '" +
                                         name + "' is loaded (available: " +
                                         (known.empty() ? "none" : known) + ")");
  }
  try {
    auto instance = impl->create();
    if (!instance) return fail(ErrorCode::PluginError, "factory of '" + name + "' returned null");
    return instance;
  } catch (const std::exception& e) {
    return fail(ErrorCode::PluginError, "constructor of '" + name + "' threw: " + e.what());
  }
}

std::vector<const Implementation*> Registry::implementations() const {
  std::lock_guard lock(mutex_);
  std::vector<const Implementation*> out;
  for (const auto& [key, impl] : implementations_) out.push_back(&impl);
  return out;
}

std::vector<const Implementation*> Registry::implementations(ServiceType service) const {
  std::vector<const Implementation*> out;
  for (const auto* impl : implementations())
    if (impl->service == service) out.push_back(impl);
  return out;
}

std::vector<PluginInfo> Registry::plugins() const {
  std::lock_guard lock(mutex_);
  return plugins_;
}

std::vector<std::filesystem::path> Registry::defaultPluginDirs() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("PDK_PLUGIN_PATH")) {
    std::stringstream list(env);
    std::string item;
    while (std::getline(list, item, ':'))
      if (!item.empty()) dirs.emplace_back(item);
  }
  for (const auto& dir : builtinPluginDirs())
    if (std::filesystem::is_directory(dir)) dirs.push_back(dir);
  return dirs;
}

}  // namespace pdk::plugin
