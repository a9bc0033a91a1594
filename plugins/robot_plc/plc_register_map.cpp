#include "plugins/robot_plc/plc_register_map.hpp"

namespace pdk::plugins {

namespace {

params::Descriptor address(std::string key, std::string label, int value, std::string doc) {
  return params::integer(std::move(key))
      .withLabel(std::move(label))
      .range(0, 65535)
      .defaults(value)
      .withDoc(std::move(doc));
}

}  // namespace

params::Schema plcRobotProgramSchema() {
  using namespace params;
  const PlcRobotMap d;
  return {
      group("map",
            {
                address("move_sequence", "Move sequence (holding register)", d.moveSequence,
                        "Written last: a new value asks the PLC to move to the target joints."),
                address("segment_time", "Segment time (holding register)", d.segmentTime,
                        "Milliseconds the move should take at 100 % override."),
                address("speed_override", "Speed override (holding register)", d.speedOverride,
                        "Percent, 1..100."),
                address("heartbeat", "Heartbeat (holding register)", d.heartbeat,
                        "Counts up at every poll while a motion runs; the PLC program stops the "
                        "axes when it stalls (link lost)."),
                address("target_joints", "Target joints (holding registers)", d.targetJoints,
                        "First of two registers per joint, fixed point (joint_scale)."),
                address("acknowledge", "Acknowledge (input register)", d.acknowledge,
                        "The last move sequence number the PLC accepted."),
                address("fault_code", "Fault code (input register)", d.faultCode,
                        "0 when the PLC has no fault."),
                address("actual_joints", "Actual joints (input registers)", d.actualJoints,
                        "First of two registers per joint, fixed point (joint_scale)."),
                address("busy", "Busy (discrete input)", d.busy, "1 while the axes move."),
                address("in_position", "In position (discrete input)", d.inPosition,
                        "1 when the axes stand at the target."),
                address("safety_ok", "Safety ok (discrete input)", d.safetyOk,
                        "1 while the safety circuit is closed."),
                address("estop", "E-stop (discrete input)", d.estop,
                        "1 while the emergency stop is pressed."),
                address("halt", "Halt (coil)", d.halt,
                        "PickingDK sets it to stop the axes at once, and clears it before the "
                        "next motion."),
                address("fault_reset", "Fault reset (coil)", d.faultReset,
                        "A 1 acknowledges the PLC's fault; the PLC clears the coil again."),
            })
          .withLabel("Register map")
          .inGroup("PLC program"),
      real("joint_scale")
          .withLabel("Joint scale")
          .withUnit("counts/rad")
          .range(1, 1e9)
          .defaults(1e6)
          .inGroup("PLC program")
          .withDoc("Counts per radian (per metre for linear axes) of the 32-bit joint values: "
                   "1e6 is micro-radians."),
      choice("word_order", {"high_first", "low_first"})
          .withLabel("Word order")
          .defaults("high_first")
          .inGroup("PLC program")
          .withDoc("Which register of a joint's pair holds the high 16 bits (TwinCAT DINTs are "
                   "low_first)."),
      list("outputs", group("output", {text("name").withLabel("Name").isRequired(),
                                       integer("coil").withLabel("Coil").range(0, 65535)
                                           .isRequired()}))
          .withLabel("Digital outputs")
          .defaults(nlohmann::json::array({{{"name", "bin_vibrator"}, {"coil", 8}}}))
          .inGroup("PLC program")
          .withDoc("Outputs the runner may switch (RobotControl::setOutput), each a coil of the "
                   "PLC: the bin vibrator, a light, a valve."),
      list("fault_texts", group("fault", {integer("code").withLabel("Code").range(1, 65535)
                                              .isRequired(),
                                          text("text").withLabel("Meaning").isRequired()}))
          .withLabel("Fault texts")
          .defaults(nlohmann::json::array({
              {{"code", 1}, {"text", "drive fault"}},
              {{"code", 2}, {"text", "following error too large"}},
              {{"code", 3}, {"text", "axis limit switch reached"}},
              {{"code", 4}, {"text", "watchdog: the link to PickingDK was lost during a motion"}},
              {{"code", 5}, {"text", "emergency stop"}},
          }))
          .inGroup("PLC program")
          .withDoc("What the PLC program's fault codes mean, for the messages."),
  };
}

PlcRobotProgram plcRobotProgram(const nlohmann::json& p) {
  PlcRobotProgram program;
  const auto& m = p.at("map");
  auto& map = program.map;
  map.moveSequence = m.at("move_sequence").get<int>();
  map.segmentTime = m.at("segment_time").get<int>();
  map.speedOverride = m.at("speed_override").get<int>();
  map.heartbeat = m.at("heartbeat").get<int>();
  map.targetJoints = m.at("target_joints").get<int>();
  map.acknowledge = m.at("acknowledge").get<int>();
  map.faultCode = m.at("fault_code").get<int>();
  map.actualJoints = m.at("actual_joints").get<int>();
  map.busy = m.at("busy").get<int>();
  map.inPosition = m.at("in_position").get<int>();
  map.safetyOk = m.at("safety_ok").get<int>();
  map.estop = m.at("estop").get<int>();
  map.halt = m.at("halt").get<int>();
  map.faultReset = m.at("fault_reset").get<int>();
  program.countsPerUnit = p.at("joint_scale").get<double>();
  program.wordOrder = p.at("word_order").get<std::string>() == "low_first"
                          ? modbus::WordOrder::LowFirst
                          : modbus::WordOrder::HighFirst;
  for (const auto& o : p.at("outputs")) program.outputs[o.at("name")] = o.at("coil").get<int>();
  for (const auto& f : p.at("fault_texts"))
    program.faultTexts[f.at("code").get<int>()] = f.at("text").get<std::string>();
  return program;
}

}  // namespace pdk::plugins
