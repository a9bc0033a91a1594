#pragma once
// The I/O map of ModbusGripper: which coils switch the vacuum or magnet and the blow-off, which
// discrete inputs report a held part and the supply, which input register the vacuum level.
// Every address is a parameter with a documented default (docs/devices.md); -1 means "not wired".

#include <nlohmann/json.hpp>

#include "engine/params/schema.hpp"

namespace pdk::plugins {

struct ToolMap {
  int on = 100;           ///< coil: vacuum generator or magnet on
  int off = -1;           ///< coil: off, for bistable valves that have one coil per side
  int blowOff = 101;      ///< coil: blow-off pulse that pushes the part off the cup
  int partPresent = 100;  ///< discrete input: vacuum ok (vacuum switch) or part present (sensor)
  int supplyOk = 101;     ///< discrete input: compressed air or power supply ok
  int vacuumLevel = 100;  ///< input register: measured vacuum, signed 16 bit
  double kpaPerCount = 0.1;
};

/// The "map" group of the schema.
params::Descriptor toolMapSchema();
ToolMap toolMap(const nlohmann::json& map);

}  // namespace pdk::plugins
