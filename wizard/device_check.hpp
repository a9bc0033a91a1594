#pragma once
// "Test connection": configures and connects one device service with given parameters, reads
// what it reports, and disconnects again. Qt-free; the services page runs it off the GUI thread.

#include <filesystem>
#include <stop_token>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/cell/cell.hpp"
#include "engine/plugin/registry.hpp"

namespace pdk::wizard {

struct DeviceCheck {
  bool connected = false;
  /// Plain words: "Connected to SocketRobotControl at 127.0.0.1:30010 (...)", or the device's
  /// own error and what to do.
  std::string text;
};

/// Connects `plugin` as `service` with `params` (defaults filled in) in `cell`, whose files lie
/// in `dataDir`, and disconnects. Bounded by the plugin's own time-outs and by `stop`.
DeviceCheck checkDeviceConnection(const plugin::Registry& registry, ServiceType service,
                                  const std::string& plugin, const nlohmann::json& params,
                                  const cell::Cell& cell, const std::filesystem::path& dataDir,
                                  std::stop_token stop);

}  // namespace pdk::wizard
