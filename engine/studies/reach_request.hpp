#pragma once
// A reachability study as `pdk reach` runs it on an archive: the planner chosen from the
// registry, the cell variants (the default four, or a scenario file), then runStudy
// (reach_study.hpp).

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/pipeline/pipeline_spec.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/studies/reach_study.hpp"

namespace pdk::studies::reach {

/// The planner a study uses and how to make one per worker.
struct PlannerChoice {
  std::string name;
  nlohmann::json params;   ///< validated, defaults filled in
  PlannerFactory factory;  ///< refers to the registry, which must outlive it
};

/// The PathPlanning implementation `name` (empty: the pipeline's planner) with `params` (none:
/// the pipeline's when it is the pipeline's planner, else the schema's defaults), checked against
/// its schema. NotFound names the loaded planners.
Result<PlannerChoice> choosePlanner(const plugin::Registry& registry,
                                    const pipeline::PipelineSpec& pipeline, const std::string& name,
                                    const std::optional<nlohmann::json>& params);

/// Scenarios from a JSON file (scenariosFromJson); errors name the file.
Result<std::vector<Scenario>> readScenarios(const std::filesystem::path& file);

/// A whole study of an archive's cell.
struct ReachRequest {
  std::filesystem::path archive;
  std::string planner;                   ///< empty: the pipeline's
  std::optional<nlohmann::json> plannerParams;
  std::filesystem::path scenarios;       ///< JSON file; empty: defaultScenarios
  double toolAngle = 0.7853981633974483;  ///< rad, of the default angled-tool variants
  std::optional<double> ceilingHeight;   ///< m, of the default ceiling variants
  StudyOptions study;
};

/// Opens the archive, chooses the planner and the scenarios and runs the study (result.planner
/// set). `progress(done, total)` is called from the calling thread.
Result<StudyResult> runReach(const plugin::Registry& registry, const ReachRequest& request,
                             const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace pdk::studies::reach
