#pragma once
// The link parameters every Modbus TCP device plugin shares: address, unit id and time-outs.

#include <string>

#include <nlohmann/json.hpp>

#include "engine/params/schema.hpp"

namespace pdk::plugins::modbus {

/// Where a Modbus TCP device is and how long to wait for it.
struct LinkSettings {
  std::string device;  ///< the plugin's name, as messages name the device
  std::string host = "127.0.0.1";
  int port = 502;
  int unitId = 1;
  double connectTimeout = 1.0;   ///< s
  double responseTimeout = 0.5;  ///< s
};

/// host, port, unit_id, connect_timeout (ms), response_timeout (ms), in group "Link".
params::Schema linkSchema();
/// The link settings from validated parameters that include linkSchema().
LinkSettings linkSettings(const nlohmann::json& params, std::string device);

}  // namespace pdk::plugins::modbus
