#pragma once
// The one part of the plugin that speaks Aravis (its GLib types stay in aravis_camera.cpp):
// discovery, opening a camera, setting GenICam features, streaming and grabbing one frame,
// packet statistics, and noticing when the camera stops answering. Not thread-safe: a
// GenICamCapture calls it from its device thread only.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "engine/core/camera.hpp"
#include "engine/core/error.hpp"
#include "plugins/capture_genicam/device_thread.hpp"
#include "plugins/capture_genicam/genicam_settings.hpp"
#include "plugins/capture_genicam/scan3d_decoding.hpp"

namespace pdk::capture_genicam {

/// A camera as discovery reports it.
struct DeviceInfo {
  std::string id;       ///< Aravis device id, e.g. "Aravis-Fake-GV01"
  std::string vendor;
  std::string model;
  std::string serial;
  std::string address;  ///< IP address for GigE Vision, empty for USB3 Vision
  std::string protocol;  ///< "GigEVision", "USB3Vision"
  /// "Aravis-Fake-GV01 (serial GV01 at 127.0.0.1)", the form errors name a camera by.
  std::string describe() const;
};

/// The cameras Aravis finds on this machine's interfaces (GigE Vision discovery on every
/// interface, loopback included, and USB3 Vision).
std::vector<DeviceInfo> discoverCameras();

/// The camera of `found` that `selector` names (its serial and name; the address is not used
/// here). NotFound listing what was found when none fits or several do.
Result<DeviceInfo> chooseCamera(const CameraSelector& selector,
                                const std::vector<DeviceInfo>& found);

/// One complete frame as the camera sent it.
struct RawFrame {
  std::size_t width = 0;
  std::size_t height = 0;
  std::string pixelFormat;          ///< GenICam name, e.g. "Mono8"
  std::vector<std::uint8_t> data;   ///< tightly packed pixels
  std::uint64_t frameId = 0;        ///< the camera's block id
};

/// Stream counters since the camera was opened (all streams together).
struct PacketStatistics {
  std::uint64_t completedFrames = 0;
  std::uint64_t failedFrames = 0;    ///< frames Aravis gave up on (timeouts, missing packets)
  std::uint64_t resentPackets = 0;   ///< packets the camera sent again on request
  std::uint64_t missingPackets = 0;  ///< packets that never arrived
  std::uint64_t incompleteFrames = 0;  ///< frames grab() dropped and asked for again
};

class AravisCamera {
 public:
  /// Opens the camera Aravis knows as `id` (a discovered device id or an IP address) and watches
  /// its control link. Unreachable with Aravis's reason when it cannot be opened.
  static Result<std::unique_ptr<AravisCamera>> open(const std::string& id);
  ~AravisCamera();
  AravisCamera(const AravisCamera&) = delete;
  AravisCamera& operator=(const AravisCamera&) = delete;

  const DeviceInfo& info() const;
  /// True once the camera stopped answering heartbeats (Aravis's control-lost signal).
  bool controlLost() const;

  /// Sets region, exposure, gain, packet size, trigger mode and the extra features, streaming
  /// stopped first. InvalidParameter naming the feature, the value and the camera's bounds.
  Status apply(const GenICamSettings& settings);
  /// The PixelFormat values the camera offers now.
  std::vector<std::string> pixelFormats();
  /// Streams in `pixelFormat` (a change of format stops and restarts acquisition). Unsupported
  /// naming the formats the camera offers when it does not offer this one.
  Status stream(const std::string& pixelFormat);
  /// One complete frame: fires TriggerSoftware first with Trigger::Software, discards frames
  /// that were waiting. An incomplete frame (lost packets) is counted and asked for again.
  /// Timeout at `deadline`, Aborted when `stop` is requested, NotConnected when the control link
  /// is lost.
  Result<RawFrame> grab(Trigger trigger, Clock::time_point deadline, std::stop_token stop);
  /// The Scan3d features: coordinate scale and offset, distance unit, invalid-data flag and value
  /// (defaults for the features the camera lacks). Unsupported for a distance unit other than
  /// Millimeter, Meter or Inch.
  Result<Scan3dParameters> scan3dParameters();
  /// Intrinsics from Scan3dFocalLength and Scan3dPrincipalPointU/V, when the camera has them.
  std::optional<CameraIntrinsics> intrinsics(std::size_t width, std::size_t height);
  /// A feature's current value as text; NotFound when the camera has no such feature.
  Result<std::string> featureValue(const std::string& feature);
  PacketStatistics statistics() const;

 private:
  struct Impl;
  explicit AravisCamera(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace pdk::capture_genicam
