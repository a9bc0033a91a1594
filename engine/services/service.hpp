#pragma once
// Base of the seven service interfaces.

#include <filesystem>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <stop_token>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"

namespace pdk {

namespace cell {
struct Cell;
}
namespace sim {
class SimulatedCell;
}
namespace robot {
class RobotModel;
}

/// The seven kinds of service a pipeline is made of.
enum class ServiceType {
  Capture2D,
  Capture3D,
  Localization,
  Grasping,
  PathPlanning,
  RobotControl,
  GripperControl
};

/// Stable key of a service type ("capture3d", "path_planning", ...), used in pipeline.json.
std::string_view toKey(ServiceType type);
/// Inverse of toKey.
Result<ServiceType> serviceTypeFromKey(std::string_view key);
/// All service types in pipeline order.
const std::array<ServiceType, 7>& allServiceTypes();

/// Severity of a log line from a service.
enum class LogLevel { Debug, Info, Warning, Error };

/// What the engine hands every service when it configures it.
struct ServiceContext {
  /// The cell the pipeline runs in (scene, robot, tool, part, poses).
  const cell::Cell* cell = nullptr;
  /// Folder where the archive's models/ and frames/ were unpacked; cell paths are relative to it.
  std::filesystem::path dataDir;
  /// The robot model built from the cell's URDF (null when the cell has no robot).
  std::shared_ptr<const robot::RobotModel> robot;
  /// Shared state of a virtual cell: virtual services meet here, real ones ignore it.
  std::shared_ptr<sim::SimulatedCell> simulation;
  /// Seed for anything random, so a run is repeatable.
  std::uint64_t seed = 1;
  /// Log sink: the engine forwards lines to its event observers.
  std::function<void(LogLevel, const std::string&)> log;

  /// Absolute path of a cell-relative data file.
  std::filesystem::path resolve(const std::string& relative) const { return dataDir / relative; }
};

/// Common base: parameters, connection and identity. Implementations are created by the plugin
/// registry, configured once with validated parameters (defaults filled in), then connected.
class Service {
 public:
  virtual ~Service();

  /// Applies validated parameters. Called before connect(); may be called again when idle.
  virtual Status configure(const nlohmann::json& params, const ServiceContext& context) = 0;
  /// Opens the link to hardware (or starts the simulation). Must honour `stop`.
  virtual Status connect(std::stop_token stop) {
    (void)stop;
    return {};
  }
  /// Closes the link; safe to call twice.
  virtual void disconnect() {}
};

}  // namespace pdk
