#include "engine/plugin/plugin_paths.hpp"

#include <dlfcn.h>

#include "engine/plugin/plugin_dirs_config.hpp"

namespace pdk::plugin {

std::vector<std::filesystem::path> builtinPluginDirs() {
  // Find the engine library itself: in the build tree its plugins are the build tree's, once
  // installed they are <libdir>/pickingdk/plugins beside it. Never both, or every plugin of an
  // installed tree would clash with its build-tree twin.
  Dl_info info{};
  if (!dladdr(reinterpret_cast<void*>(&builtinPluginDirs), &info) || !info.dli_fname)
    return {PDK_BUILD_PLUGIN_DIR_STRING};
  std::error_code ec;
  const auto libDir = std::filesystem::weakly_canonical(
      std::filesystem::path(info.dli_fname).parent_path(), ec);
  const auto buildLibDir = std::filesystem::weakly_canonical(PDK_BUILD_LIB_DIR_STRING, ec);
  if (libDir == buildLibDir) return {PDK_BUILD_PLUGIN_DIR_STRING};
  return {libDir / "pickingdk" / "plugins"};
}

}  // namespace pdk::plugin
