#include "app/cli/cli_common.hpp"

#include <iostream>

namespace pdk::cli {

std::shared_ptr<plugin::Registry> loadPlugins(const CommonOptions& options, bool strict) {
  auto registry = std::make_shared<plugin::Registry>();
  std::vector<std::filesystem::path> dirs(options.pluginDirs.begin(), options.pluginDirs.end());
  if (dirs.empty()) dirs = plugin::Registry::defaultPluginDirs();
  for (const auto& dir : dirs) {
    for (const auto& error : registry->loadDirectory(dir)) {
      if (strict) throw CommandError{error};
      if (!options.quiet) std::cerr << "pdk: warning: " << error.describe() << "\n";
    }
  }
  return registry;
}

void printError(const Error& error) {
  std::string line = error.describe();
  // One line: multi-line messages (validation lists) stay readable with "; " between issues.
  for (auto& c : line)
    if (c == '\n') c = ';';
  std::cerr << "pdk: " << line << "\n";
}

}  // namespace pdk::cli
