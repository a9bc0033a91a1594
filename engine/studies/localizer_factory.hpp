#pragma once
// Creating a configured localizer from a plugin name and JSON parameters, as `pdk localize`,
// `pdk eval` and `pdk sweep` need it.

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/plugin/registry.hpp"
#include "engine/services/localization.hpp"

namespace pdk::studies::evaluation {

/// A Localization implementation `plugin` from `registry`, its parameters validated against its
/// schema (every problem reported with its dotted path under "localization"), defaults filled in,
/// configured with `context` and connected. NotFound names the plugins that are loaded.
Result<std::shared_ptr<Localization>> createLocalizer(const plugin::Registry& registry,
                                                      const std::string& plugin,
                                                      const nlohmann::json& params,
                                                      const ServiceContext& context);

/// Parameters from the command line: a JSON object text, or the path of a file holding one.
Result<nlohmann::json> parseParams(const std::string& textOrFile);

}  // namespace pdk::studies::evaluation
