// LCCPLocalization against the Localization conformance suite (engine/test_suite), in the demo
// cell on a pile of hat parts rendered by VirtualCapture.

#include <filesystem>

#include "engine/test_suite/localization_suite.hpp"

namespace {

pdk::test_suite::Subject lccpInDemoCell() {
  pdk::test_suite::Subject s;
  s.label = "LCCPLocalization";
  s.plugin = "LCCPLocalization";
  s.cellDir = std::filesystem::path(PDK_SOURCE_DIR) / "resources/cells/demo";
  s.pluginDirs = {PDK_BUILD_PLUGIN_DIR};
  return s;
}

}  // namespace

namespace pdk::test_suite {
INSTANTIATE_TEST_SUITE_P(Lccp, LocalizationConformance, ::testing::Values(lccpInDemoCell()),
                         SubjectName{});
}  // namespace pdk::test_suite
