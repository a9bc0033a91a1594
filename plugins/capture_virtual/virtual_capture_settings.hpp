#pragma once
// Parameters of the virtual camera: schema (units, ranges, defaults, docs) and their parsed form.

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"
#include "engine/params/schema.hpp"
#include "plugins/capture_virtual/bin_physics.hpp"
#include "plugins/capture_virtual/pile_generator.hpp"

namespace pdk::capture_virtual {

/// Every parameter of VirtualCapture, in SI units.
struct VirtualCaptureSettings {
  std::int64_t seed = 0;    ///< 0: use the pipeline's seed
  DropSettings drop;        ///< part_count, drop height, batch size
  PhysicsSettings physics;  ///< settle time, rest thresholds, friction
  std::string collisionShape = "auto";
  double collisionVoxelSize = 0.001;        ///< m
  double noiseCoefficient = 2e-4;           ///< 1/m: depth sigma = k z^2
  double grazingAngleLimit = 1.3963;        ///< rad
  std::optional<double> projectorBaseline;  ///< m; unset: the cell camera's
  double ambient = 0.15;
  double grayNoise = 2.0;  ///< grey levels
  double acquisitionSeconds = 0.8;
  double triggerTimeoutSeconds = 2.0;
  double resolutionScale = 1.0;
  int renderThreads = 2;
  double timeoutRate = 0;  ///< probability in [0, 1] that a capture times out
  bool refillWhenEmpty = false;
};

/// The parameter schema the registry publishes.
params::Schema virtualCaptureSchema();

/// Reads validated parameters (defaults filled in); InvalidParameter names the bad field.
Result<VirtualCaptureSettings> parseVirtualCaptureSettings(const nlohmann::json& params);

}  // namespace pdk::capture_virtual
