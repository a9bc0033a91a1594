#pragma once
// Which implementations are devices (they talk to hardware over a link) and where they are.

#include <string>

#include <nlohmann/json.hpp>

#include "engine/plugin/registrar.hpp"

namespace pdk::plugin {

/// A device: a capture, robot or gripper implementation whose schema has a link parameter
/// (`host`, `address` or `serial`). Virtual and replay implementations have none.
bool isDevice(const Implementation& impl);

/// Where a device is, from its parameters (defaults filled in from the schema): "host:port",
/// a camera's address, "serial S" or "name N", "the only camera found" when none is given.
/// Empty for an implementation that is no device.
std::string deviceAddress(const Implementation& impl, const nlohmann::json& params);

}  // namespace pdk::plugin
