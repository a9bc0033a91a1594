#pragma once
// Plugin folders known at build time.

#include <filesystem>
#include <vector>

namespace pdk::plugin {

/// The build tree's plugin folder (when running from the build tree) and the installed one,
/// found relative to the engine library itself.
std::vector<std::filesystem::path> builtinPluginDirs();

}  // namespace pdk::plugin
