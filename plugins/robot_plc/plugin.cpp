#include "engine/plugin/plugin_api.hpp"
#include "plugins/robot_plc/plc_robot_control.hpp"

PDK_REGISTER_PLUGIN(robot_plc, "1.0.0", r) {
  r.add<pdk::RobotControl, pdk::plugins::PlcRobotControl>(
      "PlcRobotControl",
      "A robot arm driven through its cell PLC over Modbus TCP: trajectories as waypoint "
      "sequences with acknowledged move requests, busy / in position / fault code / safety "
      "polling, halt on any fault, speed override and the PLC's digital outputs");
}
