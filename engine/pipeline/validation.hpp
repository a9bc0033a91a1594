#pragma once
// Whole-pipeline validation, before anything runs.

#include <vector>

#include "engine/cell/cell.hpp"
#include "engine/params/schema.hpp"
#include "engine/pipeline/pipeline_spec.hpp"
#include "engine/plugin/registry.hpp"

namespace pdk::pipeline {

/// Every problem of a pipeline against the loaded plugins and the cell: missing services,
/// unknown implementations, bad parameters (dotted paths such as
/// "services.localization.params.voxel_size"), inconsistent action steps and cell poses.
std::vector<params::Issue> validatePipeline(const PipelineSpec& spec,
                                            const plugin::Registry& registry,
                                            const cell::Cell& cell);

}  // namespace pdk::pipeline
