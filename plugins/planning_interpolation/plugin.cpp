#include "engine/plugin/plugin_api.hpp"
#include "plugins/planning_interpolation/joint_interpolation_planner.hpp"

PDK_REGISTER_PLUGIN(planning_interpolation, "1.0.0", r) {
  r.add<pdk::PathPlanning, pdk::plugins::JointInterpolationPlanner>(
      "JointInterpolationPlanner",
      "Straight joint-space and straight TCP-line motions, collision-checked against the bin, "
      "floor and environment and refused when blocked (no search around obstacles), with a "
      "synchronised trapezoidal velocity profile");
}
