#pragma once
// Which plugins a pipeline needs, and whether the loaded ones satisfy an archive's manifest.

#include <vector>

#include "engine/archive/manifest.hpp"
#include "engine/core/error.hpp"
#include "engine/params/schema.hpp"
#include "engine/pipeline/pipeline_spec.hpp"
#include "engine/plugin/registry.hpp"

namespace pdk::archive {

/// One RequiredPlugin per service of the pipeline, with the plugin version `registry` has
/// loaded, or "*" without a registry. NotFound names a service whose implementation is not
/// loaded in `registry`.
Result<std::vector<RequiredPlugin>> requiredPlugins(const pipeline::PipelineSpec& spec,
                                                    const plugin::Registry* registry);

/// Disagreements between a manifest's required plugins, the pipeline and the loaded plugins:
/// a loaded implementation with another version than required, or a pipeline service the
/// manifest does not list. Implementations that are not loaded at all are left to
/// pipeline::validatePipeline, which reports them.
std::vector<params::Issue> checkRequiredPlugins(const Manifest& manifest,
                                                const pipeline::PipelineSpec& spec,
                                                const plugin::Registry& registry);

}  // namespace pdk::archive
