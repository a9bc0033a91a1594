// `pdk plugins [--json]`: every registered implementation with its service, version and schema.

#include <iostream>

#include "app/cli/cli_common.hpp"
#include "engine/version.hpp"

namespace pdk::cli {

namespace {

nlohmann::json manifest(const plugin::Registry& registry) {
  nlohmann::json implementations = nlohmann::json::array();
  for (const auto* impl : registry.implementations())
    implementations.push_back({{"name", impl->name},
                               {"service", std::string(toKey(impl->service))},
                               {"description", impl->description},
                               {"plugin", impl->pluginName},
                               {"version", impl->pluginVersion},
                               {"library", impl->libraryPath},
                               {"parameters", params::toJson(impl->schema)}});
  nlohmann::json plugins = nlohmann::json::array();
  for (const auto& p : registry.plugins())
    plugins.push_back({{"name", p.name}, {"version", p.version}, {"library", p.libraryPath}});
  return {{"sdk_version", PDK_VERSION_STRING},
          {"abi_version", PDK_PLUGIN_ABI_VERSION},
          {"plugins", plugins},
          {"implementations", implementations}};
}

}  // namespace

void addPluginsCommand(CLI::App& app, CommonOptions& options) {
  auto* cmd = app.add_subcommand("plugins", "List every registered implementation");
  auto json = std::make_shared<bool>(false);
  auto strict = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print the manifest as JSON (what the wizard and Python read)");
  cmd->add_flag("--strict", *strict, "Fail when any plugin library cannot be loaded");
  cmd->callback([&options, json, strict] {
    auto registry = loadPlugins(options, *strict);
    if (*json) {
      std::cout << manifest(*registry).dump(2) << "\n";
      return;
    }
    for (const auto type : allServiceTypes()) {
      const auto impls = registry->implementations(type);
      if (impls.empty()) continue;
      std::cout << toKey(type) << ":\n";
      for (const auto* impl : impls)
        std::cout << "  " << impl->name << "  (" << impl->pluginName << " " << impl->pluginVersion
                  << ", " << impl->schema.size() << " parameters)"
                  << (impl->description.empty() ? "" : "  " + impl->description) << "\n";
    }
    if (registry->implementations().empty()) std::cout << "no plugins loaded\n";
  });
}

}  // namespace pdk::cli
