#include "engine/plugin/plugin_api.hpp"
#include "plugins/gripper_modbus/modbus_gripper.hpp"

PDK_REGISTER_PLUGIN(gripper_modbus, "1.0.0", r) {
  r.add<pdk::GripperControl, pdk::plugins::ModbusGripper>(
      "ModbusGripper",
      "Vacuum or magnet gripper on a Modbus TCP bus coupler or PLC: configurable coils and "
      "inputs, grip check on the part present / vacuum ok input, blow-off, loss of the part "
      "while carrying reported at once, halt keeps holding");
}
