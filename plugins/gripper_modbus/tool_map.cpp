#include "plugins/gripper_modbus/tool_map.hpp"

namespace pdk::plugins {

namespace {

params::Descriptor address(std::string key, std::string label, int value, std::string doc) {
  return params::integer(std::move(key))
      .withLabel(std::move(label))
      .range(-1, 65535)
      .defaults(value)
      .withDoc(std::move(doc));
}

}  // namespace

params::Descriptor toolMapSchema() {
  using namespace params;
  const ToolMap d;
  return group("map",
               {
                   address("on", "On (coil)", d.on,
                           "Switches the vacuum generator (or the magnet) on while 1."),
                   address("off", "Off (coil)", d.off,
                           "Bistable valves only: the coil that switches the vacuum off; -1 when "
                           "the on coil alone switches."),
                   address("blow_off", "Blow-off (coil)", d.blowOff,
                           "Pulsed on release to push the part off the cup; -1 when not wired."),
                   address("part_present", "Part present / vacuum ok (discrete input)",
                           d.partPresent,
                           "1 while the tool holds a part: the vacuum switch of a cup, the part "
                           "sensor of a magnet."),
                   address("supply_ok", "Supply ok (discrete input)", d.supplyOk,
                           "1 while compressed air (or power) is there; -1 when not wired."),
                   address("vacuum_level", "Vacuum level (input register)", d.vacuumLevel,
                           "Measured vacuum as a signed 16-bit value; -1 when not wired."),
                   real("vacuum_scale")
                       .withLabel("Vacuum scale")
                       .withUnit("kPa/count")
                       .range(1e-6, 100)
                       .defaults(d.kpaPerCount)
                       .withDoc("kPa per count of the vacuum level register (negative "
                                "values are vacuum)."),
               })
      .withLabel("I/O map")
      .inGroup("Bus coupler");
}

ToolMap toolMap(const nlohmann::json& m) {
  ToolMap map;
  map.on = m.at("on").get<int>();
  map.off = m.at("off").get<int>();
  map.blowOff = m.at("blow_off").get<int>();
  map.partPresent = m.at("part_present").get<int>();
  map.supplyOk = m.at("supply_ok").get<int>();
  map.vacuumLevel = m.at("vacuum_level").get<int>();
  map.kpaPerCount = m.at("vacuum_scale").get<double>();
  return map;
}

}  // namespace pdk::plugins
