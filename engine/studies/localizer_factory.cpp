#include "engine/studies/localizer_factory.hpp"

#include <filesystem>
#include <fstream>

#include "engine/params/schema.hpp"

namespace pdk::studies::evaluation {

Result<std::shared_ptr<Localization>> createLocalizer(const plugin::Registry& registry,
                                                      const std::string& plugin,
                                                      const nlohmann::json& params,
                                                      const ServiceContext& context) {
  const auto* impl = registry.find(ServiceType::Localization, plugin);
  if (!impl) {
    std::string names;
    for (const auto* i : registry.implementations(ServiceType::Localization))
      names += (names.empty() ? "" : ", ") + i->name;
    return fail(ErrorCode::NotFound, "no localization plugin '" + plugin + "' is loaded (loaded: " +
                                         (names.empty() ? "none" : names) +
                                         "); check the name or pass --plugin-dir");
  }
  const nlohmann::json values = params.is_null() ? nlohmann::json::object() : params;
  const auto issues = params::validate(impl->schema, values, "localization");
  if (!issues.empty())
    return fail(ErrorCode::InvalidParameter,
                "the " + plugin + " parameters are not valid:\n" + params::describe(issues));
  auto service = plugin::createAs<Localization>(registry, plugin);
  if (!service) return std::unexpected(service.error());
  if (auto s = (*service)->configure(params::withDefaults(impl->schema, values), context); !s)
    return std::unexpected(s.error());
  std::stop_source stop;
  if (auto s = (*service)->connect(stop.get_token()); !s) return std::unexpected(s.error());
  return *service;
}

Result<nlohmann::json> parseParams(const std::string& textOrFile) {
  if (textOrFile.empty()) return nlohmann::json::object();
  std::string text = textOrFile;
  std::error_code ec;
  const auto first = textOrFile.find_first_not_of(" \t\n");
  if (first != std::string::npos && textOrFile[first] != '{' &&
      std::filesystem::is_regular_file(textOrFile, ec)) {
    std::ifstream in(textOrFile);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  try {
    auto json = nlohmann::json::parse(text);
    if (!json.is_object())
      return fail(ErrorCode::InvalidParameter,
                  "--params must be a JSON object such as '{\"sampling_factor\": 30}'");
    return json;
  } catch (const std::exception& e) {
    return fail(ErrorCode::InvalidParameter,
                "--params is neither a JSON object nor a readable JSON file: " +
                    std::string(e.what()));
  }
}

}  // namespace pdk::studies::evaluation
