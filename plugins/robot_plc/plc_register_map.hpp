#pragma once
// The register map of PlcRobotControl: where the PLC program keeps the move request and its
// acknowledge, the joints, the status flags, the fault code, the override and the outputs.
// Every address is a parameter with a documented default (docs/devices.md), so an integrator fits
// the map to the PLC program the cell has.

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/params/schema.hpp"
#include "plugins/modbus_common/fixed_point.hpp"

namespace pdk::plugins {

struct PlcRobotMap {
  // Holding registers, written by PickingDK.
  int moveSequence = 0;  ///< a new value requests a move to the target joints
  int segmentTime = 1;   ///< ms the move should take at 100 % override
  int speedOverride = 2; ///< percent
  int heartbeat = 3;     ///< counts up while a motion runs; the PLC's watchdog stops the axes when it stalls
  int targetJoints = 10; ///< two registers per joint, fixed point
  // Input registers, written by the PLC.
  int acknowledge = 0;   ///< the last move sequence number the PLC accepted
  int faultCode = 1;     ///< 0: no fault
  int actualJoints = 10; ///< two registers per joint, fixed point
  // Discrete inputs.
  int busy = 0;
  int inPosition = 1;
  int safetyOk = 2;
  int estop = 3;  ///< 1 while the emergency stop is pressed
  // Coils.
  int halt = 0;        ///< 1 stops the axes and refuses moves until cleared
  int faultReset = 1;  ///< a 1 acknowledges the fault (the PLC clears it again)
};

/// Everything of the schema that describes the PLC program's side.
struct PlcRobotProgram {
  PlcRobotMap map;
  double countsPerUnit = 1e6;
  modbus::WordOrder wordOrder = modbus::WordOrder::HighFirst;
  std::map<std::string, int> outputs;     ///< output name -> coil
  std::map<int, std::string> faultTexts;  ///< fault code -> what it means
};

/// map (group), joint_scale, word_order, outputs, fault_texts.
params::Schema plcRobotProgramSchema();
PlcRobotProgram plcRobotProgram(const nlohmann::json& params);

}  // namespace pdk::plugins
