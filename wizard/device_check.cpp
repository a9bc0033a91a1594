#include "wizard/device_check.hpp"

#include <cmath>
#include <cstdio>

#include "engine/params/schema.hpp"
#include "engine/plugin/device_info.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/services/services.hpp"

namespace pdk::wizard {
namespace {

std::string jointsText(const std::vector<double>& q) {
  std::string out;
  for (double v : q) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%s%.1f", out.empty() ? "" : ", ", v * 180.0 / M_PI);
    out += buffer;
  }
  return out;
}

/// What the connected device reports, for the "(...)" of the success text.
std::string whatItReports(Service& service, ServiceType type) {
  if (type == ServiceType::RobotControl) {
    auto* robot = dynamic_cast<RobotControl*>(&service);
    if (!robot) return {};
    auto state = robot->jointState();
    if (!state) return "it does not report its joints: " + state.error().message;
    return std::to_string(state->positions.size()) + " joints at [" + jointsText(state->positions) +
           "] deg";
  }
  if (type == ServiceType::GripperControl) {
    auto* gripper = dynamic_cast<GripperControl*>(&service);
    if (!gripper) return {};
    auto state = gripper->state();
    if (!state) return "it does not report its state: " + state.error().message;
    return state->holding ? "it holds a part" : "it holds no part";
  }
  return "the camera opened";
}

std::string whatToDo(ErrorCode code) {
  switch (code) {
    case ErrorCode::NotFound:
    case ErrorCode::NotConnected:
    case ErrorCode::Timeout:
      return "Check that the device is on and wired, and its address and port above, then test again.";
    case ErrorCode::InvalidParameter:
    case ErrorCode::InvalidInput:
      return "Fix the parameter named above, then test again.";
    case ErrorCode::Aborted: return "The test was stopped; test again.";
    default: return "Check the device and the parameters above, then test again.";
  }
}

DeviceCheck failed(const Error& error, const std::string& plugin, const std::string& where) {
  std::string text = error.message;
  if (text.find(plugin) == std::string::npos) text = where + ": " + text;
  if (!text.empty() && text.back() != '.') text += '.';
  // The devices' messages say what to check; others get the general advice.
  const bool advises = text.find("check") != std::string::npos || text.find("fit ") != std::string::npos ||
                       text.find("raise") != std::string::npos || text.find("set ") != std::string::npos;
  return {false, "Not connected: " + text + " " +
                     (advises ? std::string("Then test again.") : whatToDo(error.code))};
}

}  // namespace

DeviceCheck checkDeviceConnection(const plugin::Registry& registry, ServiceType service,
                                  const std::string& plugin, const nlohmann::json& params,
                                  const cell::Cell& cell, const std::filesystem::path& dataDir,
                                  std::stop_token stop) {
  const auto* impl = registry.find(service, plugin);
  if (!impl) return {false, "The plugin " + plugin + " is not installed; choose another one."};
  const std::string where = plugin + " at " + plugin::deviceAddress(*impl, params);
  auto created = registry.create(service, plugin);
  if (!created) return failed(created.error(), plugin, where);
  std::shared_ptr<Service> instance = *created;

  ServiceContext context;
  context.cell = &cell;
  context.dataDir = dataDir;
  context.log = [](LogLevel, const std::string&) {};
  if (!cell.robot.urdf.empty()) {
    auto model = robot::loadRobotModel(cell, dataDir);
    if (!model)
      return {false, "The cell's robot model could not be loaded (" + model.error().message +
                         "); fix the robot on the Robot page, then test again."};
    context.robot = *model;
  }
  const auto filled = params::withDefaults(impl->schema, params);
  if (const auto issues = params::validate(impl->schema, filled); !issues.empty())
    return {false, where + ": " + params::describe(issues) + ". Fix the parameter, then test again."};
  if (auto status = instance->configure(filled, context); !status) return failed(status.error(), plugin, where);
  if (auto status = instance->connect(stop); !status) {
    instance->disconnect();
    return failed(status.error(), plugin, where);
  }
  const std::string reports = whatItReports(*instance, service);
  instance->disconnect();
  return {true, "Connected to " + where + " (" + reports + ")."};
}

}  // namespace pdk::wizard
