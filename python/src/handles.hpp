#pragma once
// The C++ objects behind the module's Python classes that several of its files share.

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "engine/archive/archive.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/services/service.hpp"
#include "engine/sim/simulated_cell.hpp"
#include "python/src/convert.hpp"

namespace pdk::python {

/// An opened archive: the unpacked cell and pipeline (editable), the file it came from, and the
/// simulated cell its virtual services share.
struct ArchiveHandle {
  std::filesystem::path file;
  archive::LoadedArchive loaded;
  std::shared_ptr<sim::SimulatedCell> simulation = std::make_shared<sim::SimulatedCell>();
};

/// Log lines a service wrote, kept for Python to read (services log from any thread).
class LogBuffer {
 public:
  void add(LogLevel level, const std::string& line) {
    std::lock_guard lock(mutex_);
    lines_.emplace_back(level, line);
  }
  std::vector<std::pair<LogLevel, std::string>> take() {
    std::lock_guard lock(mutex_);
    return std::exchange(lines_, {});
  }

 private:
  std::mutex mutex_;
  std::vector<std::pair<LogLevel, std::string>> lines_;
};

/// A configured service created by name, with what its context points to kept alive.
struct ServiceHandle {
  ServiceType type = ServiceType::Capture3D;
  std::string name;
  std::shared_ptr<Service> service;
  std::shared_ptr<const cell::Cell> cell;                 ///< ServiceContext::cell points here
  std::shared_ptr<ArchiveHandle> archive;                 ///< keeps the data folder, or null
  std::shared_ptr<const robot::RobotModel> robot;
  std::shared_ptr<LogBuffer> log = std::make_shared<LogBuffer>();
  bool connected = false;

  ServiceHandle() = default;
  ServiceHandle(const ServiceHandle&) = delete;
  ServiceHandle& operator=(const ServiceHandle&) = delete;
  ~ServiceHandle() {
    if (service && connected) service->disconnect();
  }
};

/// The handle's service as `Interface`: UnsupportedError when it is another kind of service,
/// NotConnectedError before connect().
template <class Interface>
Interface& as(ServiceHandle& h, const char* method) {
  auto* typed = dynamic_cast<Interface*>(h.service.get());
  if (!typed)
    raise({ErrorCode::Unsupported, h.name + " is a " + std::string(toKey(h.type)) +
                                       " service; it has no " + method + "()"});
  if (!h.connected)
    raise({ErrorCode::NotConnected, h.name + " is not connected: call connect() first"});
  return *typed;
}

/// Adds the calls of the motion services (path planning, robot, gripper) to pickingdk.Service.
void bindMotionServices(py::module_& m);

/// Stable lower-case name of a log level ("debug", "info", "warning", "error").
const char* levelName(LogLevel level);

}  // namespace pdk::python
