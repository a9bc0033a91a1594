#include "engine/plugin/plugin_api.hpp"
#include "plugins/robot_virtual/virtual_robot_control.hpp"

PDK_REGISTER_PLUGIN(robot_virtual, "1.0.0", r) {
  r.add<pdk::RobotControl, pdk::plugins::VirtualRobotControl>(
      "VirtualRobotControl",
      "Simulated controller: checks trajectories against the robot's limits, moves on the "
      "simulated clock at the control period, with speed override, halt and injected faults");
}
