#include "engine/plugin/plugin_api.hpp"
#include "plugins/grasping_gripper/active_gripper_grasping.hpp"
#include "plugins/grasping_gripper/passive_gripper_grasping.hpp"

PDK_REGISTER_PLUGIN(grasping_gripper, "1.0.0", r) {
  r.add<pdk::Grasping, pdk::plugins::gripper::PassiveGripperGrasping>(
      "PassiveGripperGrasping",
      "Vacuum cup or magnet: the face must rest on the part's surface; the tool clear of the bin "
      "and neighbours, pick and pre-pick reachable, in a chosen pick order");
  r.add<pdk::Grasping, pdk::plugins::gripper::ActiveGripperGrasping>(
      "ActiveGripperGrasping",
      "Parallel jaw: the part must fit the opening; open fingers clear of the bin and "
      "neighbours, pick and pre-pick reachable, in a chosen pick order");
}
