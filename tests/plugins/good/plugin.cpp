// The "test_services" plugin: synthetic services that tests call through the registry.

#include "engine/plugin/plugin_api.hpp"
#include "tests/plugins/good/test_capture.hpp"
#include "tests/plugins/good/test_grasping.hpp"
#include "tests/plugins/good/test_localization.hpp"

PDK_REGISTER_PLUGIN(test_services, "1.0.0", registrar) {
  using namespace pdk::test_plugins;
  registrar.add<pdk::Capture3D, TestCapture>("TestCapture", "Synthetic grid of points");
  registrar.add<pdk::Localization, TestLocalization>("TestLocalization",
                                                     "Centroid of the cloud as one part");
  registrar.add<pdk::Grasping, TestGrasping>("TestGrasping", "Top-down grasp above each part");
}
