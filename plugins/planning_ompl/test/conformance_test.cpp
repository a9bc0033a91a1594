// The PathPlanning conformance suite applied to OMPLPlanner and JointInterpolationPlanner, both
// loaded from their plugin libraries.
#include <gtest/gtest.h>

#include "engine/plugin/registry.hpp"
#include "engine/test_suite/path_planning_suite.hpp"

using namespace pdk;

namespace {

/// A factory that loads `library` once and configures `name` with default parameters.
test_suite::PathPlanningTarget fromPlugin(std::string name, std::string library,
                                          test_suite::PathPlanningCapabilities capabilities) {
  auto create = [name, library](const ServiceContext& context)
      -> Result<std::shared_ptr<PathPlanning>> {
    static plugin::Registry registry;
    if (!registry.find(ServiceType::PathPlanning, name))
      if (auto loaded = registry.loadLibrary(library); !loaded)
        return std::unexpected(loaded.error());
    auto planner = plugin::createAs<PathPlanning>(registry, name);
    if (!planner) return std::unexpected(planner.error());
    const auto* impl = registry.find(ServiceType::PathPlanning, name);
    if (auto ok = (*planner)->configure(params::withDefaults(impl->schema, nlohmann::json::object()),
                                        context);
        !ok)
      return std::unexpected(ok.error());
    return *planner;
  };
  return {name, create, capabilities, {}};
}

}  // namespace

using pdk::test_suite::PathPlanningConformance;

INSTANTIATE_TEST_SUITE_P(
    Planners, PathPlanningConformance,
    ::testing::Values(fromPlugin("OMPLPlanner", PDK_PLANNING_OMPL_PLUGIN, {true}),
                      fromPlugin("JointInterpolationPlanner", PDK_PLANNING_INTERPOLATION_PLUGIN,
                                 {.goesAroundObstacles = false})),
    test_suite::targetName);
