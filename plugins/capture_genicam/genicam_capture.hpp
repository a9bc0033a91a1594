#pragma once
// GenICamCapture: a GigE Vision or USB3 Vision camera through Aravis, serving Capture2D (a
// monochrome image) and Capture3D (the GenICam 3D formats Coord3D_C16 and Coord3D_ABC32f) as one
// device. The camera is found by serial, address or name; every call to it runs on a device
// thread of its own and is waited for no longer than its time limit; a camera that drops off is
// reopened at the next capture.

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "engine/cell/cell.hpp"
#include "engine/params/schema.hpp"
#include "engine/services/capture.hpp"
#include "plugins/capture_genicam/genicam_settings.hpp"

namespace pdk::capture_genicam {

class DeviceThread;

/// Counters of the link to the camera since configure().
struct LinkStatistics {
  std::uint64_t frames = 0;            ///< frames delivered by capture2D / capture3D
  std::uint64_t reconnects = 0;        ///< times the camera was reopened after a failure
  std::uint64_t resentPackets = 0;     ///< stream packets the camera sent again on request
  std::uint64_t missingPackets = 0;    ///< stream packets that never arrived
  std::uint64_t incompleteFrames = 0;  ///< frames dropped for lost packets and asked for again
};

class GenICamCapture final : public Capture3D, public Capture2D {
 public:
  GenICamCapture();
  /// Closes the camera; waits for a device call still under way (Aravis bounds each).
  ~GenICamCapture() override;

  static params::Schema schema();

  /// Reads the parameters and keeps the cell's camera intrinsics and pose.
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  /// Finds and opens the camera and sets its features, within connect_timeout. NotFound when no
  /// camera fits, InvalidParameter when it refuses a feature value.
  Status connect(std::stop_token stop) override;
  void disconnect() override;
  /// One grey image (pixel_format_2d) within frame_timeout.
  Result<Frame> capture2D(std::stop_token stop) override;
  /// One organized cloud and depth image (pixel_format_3d) within frame_timeout; Unsupported when
  /// the camera does not offer that format.
  Result<Frame> capture3D(std::stop_token stop) override;

  /// A GenICam feature's current value on the connected camera, as text.
  Result<std::string> featureValue(const std::string& feature, std::stop_token stop = {});
  LinkStatistics statistics() const;
  /// The connected camera as errors name it, e.g. "Aravis-Fake-GV01 (serial GV01 at 127.0.0.1)".
  std::string deviceLabel() const;

 private:
  struct DeviceSide;
  Result<Frame> capture(bool depth, std::stop_token stop);

  mutable std::mutex mutex_;
  GenICamSettings settings_;
  bool configured_ = false;
  bool connected_ = false;
  std::optional<CameraIntrinsics> cellIntrinsics_;
  Pose worldFromCamera_ = Pose::Identity();
  std::function<void(LogLevel, const std::string&)> log_;
  std::uint64_t sequence_ = 0;
  std::chrono::steady_clock::time_point epoch_;
  std::unique_ptr<DeviceThread> closer_;  // closes cameras that may not answer
  std::shared_ptr<DeviceSide> device_;
  // Declared last, so it is joined first: calls still running use device_ and closer_.
  std::unique_ptr<DeviceThread> thread_;
};

}  // namespace pdk::capture_genicam
