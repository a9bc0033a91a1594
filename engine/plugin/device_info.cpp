#include "engine/plugin/device_info.hpp"

#include <algorithm>

#include "engine/params/schema.hpp"

namespace pdk::plugin {
namespace {

bool hasKey(const params::Schema& schema, const std::string& key) {
  return std::any_of(schema.begin(), schema.end(),
                     [&](const params::Descriptor& d) { return d.key == key; });
}

std::string textOf(const nlohmann::json& params, const char* key) {
  const auto it = params.find(key);
  if (it == params.end() || !it->is_string()) return {};
  return it->get<std::string>();
}

}  // namespace

bool isDevice(const Implementation& impl) {
  switch (impl.service) {
    case ServiceType::Capture2D:
    case ServiceType::Capture3D:
    case ServiceType::RobotControl:
    case ServiceType::GripperControl: break;
    default: return false;
  }
  return hasKey(impl.schema, "host") || hasKey(impl.schema, "address") ||
         hasKey(impl.schema, "serial");
}

std::string deviceAddress(const Implementation& impl, const nlohmann::json& given) {
  if (!isDevice(impl)) return {};
  const auto p = params::withDefaults(impl.schema, given.is_object() ? given : nlohmann::json::object());
  if (hasKey(impl.schema, "host")) {
    std::string out = textOf(p, "host");
    if (const auto port = p.find("port"); port != p.end() && port->is_number_integer())
      out += ":" + std::to_string(port->get<int>());
    return out;
  }
  if (auto address = textOf(p, "address"); !address.empty()) return address;
  if (auto serial = textOf(p, "serial"); !serial.empty()) return "serial " + serial;
  if (auto name = textOf(p, "name"); !name.empty()) return "name " + name;
  return "the only camera found";
}

}  // namespace pdk::plugin
