#include "engine/plugin/plugin_api.hpp"
#include "plugins/localization_lccp/lccp_localization.hpp"

PDK_REGISTER_PLUGIN(localization_lccp, "1.0.0", r) {
  r.add<pdk::Localization, pdk::plugins::localization_lccp::LccpLocalization>(
      "LCCPLocalization",
      "Supervoxel + LCCP segmentation of the bin, ICP of the part model on each segment, "
      "verified against the scene (paper use case 2)");
}
