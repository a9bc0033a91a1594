#include "engine/archive/requirements.hpp"

#include <algorithm>

namespace pdk::archive {

Result<std::vector<RequiredPlugin>> requiredPlugins(const pipeline::PipelineSpec& spec,
                                                    const plugin::Registry* registry) {
  std::vector<RequiredPlugin> out;
  for (const auto& [type, binding] : spec.services) {
    RequiredPlugin required{type, binding.plugin, "*"};
    if (registry) {
      const auto* impl = registry->find(type, binding.plugin);
      if (!impl)
        return fail(ErrorCode::NotFound,
                    "services." + std::string(toKey(type)) + ".plugin: '" + binding.plugin +
                        "' is not a loaded implementation, so its version is unknown; load its "
                        "plugin or write the archive without plugin versions");
      required.version = impl->pluginVersion;
    }
    out.push_back(required);
  }
  return out;
}

std::vector<params::Issue> checkRequiredPlugins(const Manifest& manifest,
                                                const pipeline::PipelineSpec& spec,
                                                const plugin::Registry& registry) {
  std::vector<params::Issue> issues;
  for (std::size_t i = 0; i < manifest.requiredPlugins.size(); ++i) {
    const auto& required = manifest.requiredPlugins[i];
    const auto* impl = registry.find(required.service, required.implementation);
    if (impl && !versionSatisfies(required.version, impl->pluginVersion))
      issues.push_back({"manifest.json: required_plugins[" + std::to_string(i) + "]",
                        "'" + required.implementation + "' (" +
                            std::string(toKey(required.service)) + ") needs plugin version " +
                            required.version + " but " + impl->pluginName + " " +
                            impl->pluginVersion + " is loaded"});
  }
  for (const auto& [type, binding] : spec.services) {
    const bool listed =
        std::any_of(manifest.requiredPlugins.begin(), manifest.requiredPlugins.end(),
                    [&](const RequiredPlugin& r) {
                      return r.service == type && r.implementation == binding.plugin;
                    });
    if (!listed)
      issues.push_back({"manifest.json: required_plugins", "does not list '" + binding.plugin +
                                                               "' (" + std::string(toKey(type)) +
                                                               "), which pipeline.json uses"});
  }
  return issues;
}

}  // namespace pdk::archive
