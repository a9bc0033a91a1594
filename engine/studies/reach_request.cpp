#include "engine/studies/reach_request.hpp"

#include <fstream>

#include "engine/archive/archive.hpp"
#include "engine/params/schema.hpp"

namespace pdk::studies::reach {

Result<PlannerChoice> choosePlanner(const plugin::Registry& registry,
                                    const pipeline::PipelineSpec& pipeline, const std::string& name,
                                    const std::optional<nlohmann::json>& params) {
  PlannerChoice choice;
  choice.name = name;
  nlohmann::json values = nlohmann::json::object();
  const auto binding = pipeline.services.find(ServiceType::PathPlanning);
  if (choice.name.empty()) {
    if (binding == pipeline.services.end())
      return fail(ErrorCode::InvalidInput,
                  "the pipeline has no path planner; name one with --planner");
    choice.name = binding->second.plugin;
  }
  if (binding != pipeline.services.end() && binding->second.plugin == choice.name)
    values = binding->second.params;
  if (params) values = *params;
  const auto* impl = registry.find(ServiceType::PathPlanning, choice.name);
  if (!impl) {
    std::string known;
    for (const auto* i : registry.implementations(ServiceType::PathPlanning))
      known += (known.empty() ? "" : ", ") + i->name;
    return fail(ErrorCode::NotFound, "no path planner named '" + choice.name +
                                         "'; loaded planners: " + (known.empty() ? "none" : known));
  }
  if (auto issues = params::validate(impl->schema, values, "planner"); !issues.empty())
    return fail(ErrorCode::InvalidParameter, params::describe(issues));
  choice.params = params::withDefaults(impl->schema, values);
  choice.factory = [&registry, name = choice.name, values = choice.params](
                       const ServiceContext& context) -> Result<std::shared_ptr<PathPlanning>> {
    auto planner = plugin::createAs<PathPlanning>(registry, name);
    if (!planner) return std::unexpected(planner.error());
    if (auto status = (*planner)->configure(values, context); !status)
      return fail(status.error().code,
                  "configuring planner '" + name + "' failed: " + status.error().message);
    return *planner;
  };
  return choice;
}

Result<std::vector<Scenario>> readScenarios(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    return fail(ErrorCode::InvalidInput,
                file.string() + " is a folder; give the scenario file (JSON) inside it");
  std::ifstream in(file);
  if (!in) return fail(ErrorCode::NotFound, "cannot open the scenario file " + file.string());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    return fail(ErrorCode::FormatError, file.string() + " is not valid JSON: " + e.what());
  }
  auto parsed = scenariosFromJson(json);
  if (!parsed) return fail(parsed.error().code, file.string() + ": " + parsed.error().message);
  return parsed;
}

Result<StudyResult> runReach(const plugin::Registry& registry, const ReachRequest& request,
                             const std::function<void(std::size_t, std::size_t)>& progress) {
  auto loaded = archive::openArchive(request.archive);
  if (!loaded) return std::unexpected(loaded.error());
  auto planner = choosePlanner(registry, loaded->pipeline, request.planner, request.plannerParams);
  if (!planner) return std::unexpected(planner.error());
  std::vector<Scenario> scenarios;
  if (request.scenarios.empty()) {
    scenarios = defaultScenarios(loaded->cell, request.toolAngle, request.ceilingHeight);
  } else {
    auto read = readScenarios(request.scenarios);
    if (!read) return std::unexpected(read.error());
    scenarios = std::move(*read);
  }
  auto result = runStudy(loaded->cell, loaded->dataDir, scenarios, request.study,
                         planner->factory, progress);
  if (result) result->planner = planner->name;
  return result;
}

}  // namespace pdk::studies::reach
