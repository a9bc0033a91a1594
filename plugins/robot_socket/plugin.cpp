#include "engine/plugin/plugin_api.hpp"
#include "plugins/robot_socket/socket_robot_control.hpp"

PDK_REGISTER_PLUGIN(robot_socket, "1.0.0", r) {
  r.add<pdk::RobotControl, pdk::plugins::SocketRobotControl>(
      "SocketRobotControl",
      "Streams trajectories over TCP to the PickingDK robot program on the controller (URScript, "
      "KRL with EthernetKRL) or to `pdk robot-sim`: hello with version, state, time-stamped "
      "waypoints, stop, outputs and inputs, faults; halts on a lost or malformed link");
}
