#pragma once
// GenICamCapture's parameters: which camera, the GenICam features set on it, time limits and
// where the intrinsics come from.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"
#include "engine/params/schema.hpp"

namespace pdk::capture_genicam {

/// How a capture starts an exposure.
enum class Trigger {
  Software,  ///< TriggerMode On, TriggerSource Software: each capture fires TriggerSoftware
  FreeRun    ///< TriggerMode Off: the camera streams, a capture takes the next frame to arrive
};

/// Where the pinhole intrinsics of a frame come from.
enum class IntrinsicsSource {
  Auto,    ///< the device's Scan3dFocalLength / Scan3dPrincipalPoint when it has them, else the cell
  Device,  ///< the device's Scan3d features only
  Cell     ///< the cell's camera only
};

/// Which camera to open; empty fields do not narrow the search.
struct CameraSelector {
  std::string serial;   ///< DeviceSerialNumber
  std::string address;  ///< IP address (GigE Vision), opened directly without discovery
  std::string name;     ///< Aravis device id (vendor-model-serial) or model name
  /// "serial 'X', address 'Y'", or "any camera" when nothing narrows the search.
  std::string describe() const;
};

struct GenICamSettings {
  CameraSelector camera;
  Trigger trigger = Trigger::Software;
  std::string pixelFormat2d = "Mono8";
  std::string pixelFormat3d = "Coord3D_C16";
  std::optional<double> exposureUs;      ///< ExposureTime; unset: as the camera has it
  std::optional<double> gainDb;          ///< Gain; unset: as the camera has it
  std::optional<int> packetSize;         ///< GevSCPSPacketSize; unset: negotiated by Aravis
  std::optional<int> width, height;      ///< region of interest; unset: as the camera has it
  std::string extraFeatures;             ///< "Feature=Value Feature=Value", applied last
  double frameTimeoutSeconds = 2.0;
  double connectTimeoutSeconds = 5.0;
  IntrinsicsSource intrinsics = IntrinsicsSource::Auto;
};

/// The schema of GenICamCapture's parameters.
params::Schema genicamSchema();

/// Settings from validated parameters (defaults filled in).
Result<GenICamSettings> parseGenICamSettings(const nlohmann::json& params);

}  // namespace pdk::capture_genicam
