#include "engine/plugin/plugin_api.hpp"
#include "plugins/localization_virtual/virtual_localization.hpp"

PDK_REGISTER_PLUGIN(localization_virtual, "1.0.0", r) {
  r.add<pdk::Localization, pdk::plugins::VirtualLocalization>(
      "VirtualLocalization",
      "Ground-truth poses of simulated frames with configurable noise, misses and false poses");
}
