#include "engine/plugin/plugin_api.hpp"
#include "plugins/gripper_virtual/virtual_gripper.hpp"

PDK_REGISTER_PLUGIN(gripper_virtual, "1.0.0", r) {
  r.add<pdk::GripperControl, pdk::plugins::VirtualGripper>(
      "VirtualGripper",
      "Simulated vacuum, magnet or parallel-jaw gripper: grips the part in contact in the "
      "simulated "
      "cell, with grip failures, losses during carry and supply faults (without a simulated robot "
      "and pile every grip succeeds by timing only)");
}
