#include "plugins/capture_genicam/genicam_capture.hpp"

#include <cstdio>

#include "engine/core/guarded.hpp"
#include "plugins/capture_genicam/aravis_camera.hpp"
#include "plugins/capture_genicam/device_thread.hpp"
#include "plugins/capture_genicam/frame_intrinsics.hpp"
#include "plugins/capture_genicam/gray_decoding.hpp"
#include "plugins/capture_genicam/scan3d_decoding.hpp"

namespace pdk::capture_genicam {

namespace {

const std::string kName = "GenICamCapture";

std::string seconds(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f s", value);
  return text;
}

Clock::time_point after(double secondsFromNow) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(secondsFromNow));
}

Error prefixed(Error error) {
  error.message = kName + ": " + error.message;
  return error;
}

/// Finds the camera the selector names and opens it.
Result<std::unique_ptr<AravisCamera>> openCamera(const CameraSelector& selector) {
  std::string id = selector.address;
  if (id.empty()) {
    auto chosen = chooseCamera(selector, discoverCameras());
    if (!chosen) return std::unexpected(chosen.error());
    id = chosen->id;
  }
  auto camera = AravisCamera::open(id);
  if (!camera) {
    if (selector.address.empty()) return camera;
    return fail(ErrorCode::NotFound, "no GenICam camera answers at address " + selector.address +
                                         " (" + camera.error().message + ")");
  }
  if (!selector.serial.empty() && (*camera)->info().serial != selector.serial)
    return fail(ErrorCode::NotFound,
                "the camera at " + selector.address + " is " + (*camera)->info().describe() +
                    ", not serial " + selector.serial + "; correct the address or the serial");
  return camera;
}

}  // namespace

/// What the device thread alone touches (the camera), and counters both sides read.
struct GenICamCapture::DeviceSide {
  explicit DeviceSide(DeviceThread& closer) : closer(closer) {}

  std::unique_ptr<AravisCamera> camera;
  /// Closes cameras that may not answer: Aravis then spends seconds on GVCP retries to stop
  /// acquisition and give up control, which must not hold up the next capture's reconnect.
  DeviceThread& closer;

  mutable std::mutex mutex;  // guards what follows
  std::string label;
  LinkStatistics counters;     // frames and reconnects
  PacketStatistics closed;     // packet counters of the cameras already closed
  PacketStatistics current;    // packet counters of the open camera

  /// Opens the camera and sets its features (device thread).
  Status open(const GenICamSettings& settings) {
    close(/*answering=*/camera && !camera->controlLost());
    auto opened = openCamera(settings.camera);
    if (!opened) return std::unexpected(opened.error());
    if (auto status = (*opened)->apply(settings); !status) return status;
    camera = std::move(*opened);
    std::lock_guard lock(mutex);
    label = camera->info().describe();
    return {};
  }

  /// Closes the camera, keeping its counters (device thread); one that may not answer is
  /// closed on the closer thread.
  void close(bool answering = true) {
    if (!camera) return;
    const auto last = camera->statistics();
    if (answering) {
      camera.reset();
    } else {
      closer.post([gone = std::shared_ptr<AravisCamera>(std::move(camera))]() mutable {
        gone.reset();
      });
    }
    std::lock_guard lock(mutex);
    closed.resentPackets += last.resentPackets;
    closed.missingPackets += last.missingPackets;
    closed.incompleteFrames += last.incompleteFrames;
    current = {};
  }

  void countPackets() {
    if (!camera) return;
    const auto now = camera->statistics();
    std::lock_guard lock(mutex);
    current = now;
  }

  std::string currentLabel() const {
    std::lock_guard lock(mutex);
    return label;
  }
};

GenICamCapture::GenICamCapture()
    : closer_(std::make_unique<DeviceThread>()),
      device_(std::make_shared<DeviceSide>(*closer_)),
      thread_(std::make_unique<DeviceThread>()) {}

GenICamCapture::~GenICamCapture() {
  thread_->post([device = device_] { device->close(); });
  thread_.reset();
  closer_.reset();
}

params::Schema GenICamCapture::schema() { return genicamSchema(); }

Status GenICamCapture::configure(const nlohmann::json& params, const ServiceContext& context) {
  std::lock_guard lock(mutex_);
  return guarded<void>(kName, "configure", [&]() -> Status {
    if (connected_)
      return fail(ErrorCode::InvalidInput, kName + ": disconnect before configuring again");
    auto settings = parseGenICamSettings(params);
    if (!settings) return std::unexpected(settings.error());
    settings_ = std::move(*settings);
    cellIntrinsics_.reset();
    worldFromCamera_ = Pose::Identity();
    if (context.cell) {
      if (context.cell->camera.intrinsics.isValid())
        cellIntrinsics_ = context.cell->camera.intrinsics;
      worldFromCamera_ = context.cell->camera.worldFromCamera;
    }
    log_ = context.log;
    configured_ = true;
    return {};
  });
}

Status GenICamCapture::connect(std::stop_token stop) {
  std::lock_guard lock(mutex_);
  if (!configured_)
    return fail(ErrorCode::NotConnected, kName + ": configure() must come before connect()");
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, kName + ": connect cancelled");
  const GenICamSettings settings = settings_;
  auto status = thread_->call<void>(
      [device = device_, settings](std::stop_token) { return device->open(settings); },
      after(settings.connectTimeoutSeconds), stop,
      kName + ": no camera with " + settings.camera.describe() + " was found and opened within " +
          seconds(settings.connectTimeoutSeconds) +
          " (connect_timeout); check that it is powered and on this machine's network, or "
          "raise connect_timeout",
      kName + ": connect cancelled");
  if (!status) return std::unexpected(prefixed(status.error()));
  connected_ = true;
  sequence_ = 0;
  epoch_ = Clock::now();
  return {};
}

void GenICamCapture::disconnect() {
  std::lock_guard lock(mutex_);
  if (!connected_) return;
  connected_ = false;
  // Not waited for: stopping a camera that no longer answers takes Aravis seconds.
  thread_->post([device = device_] { device->close(); });
}

Result<Frame> GenICamCapture::capture2D(std::stop_token stop) { return capture(false, stop); }

Result<Frame> GenICamCapture::capture3D(std::stop_token stop) { return capture(true, stop); }

Result<Frame> GenICamCapture::capture(bool depth, std::stop_token stop) {
  std::lock_guard lock(mutex_);
  if (!connected_)
    return fail(ErrorCode::NotConnected,
                kName + ": capture before connect(); connect the camera first");
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, kName + ": capture cancelled");
  const GenICamSettings settings = settings_;
  const auto cellIntrinsics = cellIntrinsics_;
  // The device thread works to a slightly earlier deadline than the caller waits for, so its
  // own time-out, which knows why (lost packets), arrives within frame_timeout.
  const auto started = Clock::now();
  const auto deadline = after(settings.frameTimeoutSeconds);
  const auto deviceDeadline = after(0.9 * settings.frameTimeoutSeconds);
  const std::string label = device_->currentLabel();
  const auto before = statistics();

  const std::string timeout =
      kName + ": " + (label.empty() ? std::string("the camera") : "camera " + label) +
      " delivered no frame within " + seconds(settings.frameTimeoutSeconds) +
      " (frame_timeout); check that it is powered, connected and " +
      (settings.trigger == Trigger::Software ? "takes software triggers"
                                             : "streaming (free_run)") +
      ", that no other program holds it, or raise frame_timeout for long exposures";
  auto body = [device = device_, settings, cellIntrinsics, depth, deadline = deviceDeadline,
               timeout](std::stop_token givenUp) -> Result<Frame> {
    if (!device->camera || device->camera->controlLost()) {
      const std::string before = device->currentLabel();
      if (auto status = device->open(settings); !status)
        return fail(ErrorCode::NotConnected,
                    "camera " + before + " dropped off and does not answer a reconnect (" +
                        status.error().message +
                        "); check its power and network cable: the next capture tries again");
      std::lock_guard lock(device->mutex);
      ++device->counters.reconnects;
    }
    AravisCamera& camera = *device->camera;
    const std::string format = depth ? settings.pixelFormat3d : settings.pixelFormat2d;
    if (auto status = camera.stream(format); !status) {
      if (status.error().code != ErrorCode::Unsupported) device->close(/*answering=*/false);
      return std::unexpected(status.error());
    }
    const auto incompleteBefore = camera.statistics().incompleteFrames;
    auto raw = camera.grab(settings.trigger, deadline, givenUp);
    device->countPackets();
    if (!raw) {
      const auto code = raw.error().code;
      if (code == ErrorCode::Aborted) return std::unexpected(raw.error());
      // A camera that timed out or refused a trigger may have been restarted or taken over:
      // open it afresh at the next capture.
      const auto lost = camera.statistics();
      const std::string lostLabel = camera.info().describe();
      device->close(/*answering=*/false);  // `camera` is gone from here on
      if (code == ErrorCode::Timeout && lost.incompleteFrames > incompleteBefore)
        return fail(ErrorCode::Timeout,
                    kName + ": camera " + lostLabel + " sent " +
                        std::to_string(lost.incompleteFrames - incompleteBefore) +
                        " frames within frame_timeout, each with stream packets lost (" +
                        std::to_string(lost.missingPackets) +
                        " lost so far): none came complete; check the network cable and "
                        "switch, lower packet_size or the frame rate");
      if (code == ErrorCode::Timeout) return fail(ErrorCode::Timeout, timeout);
      if (code != ErrorCode::NotConnected && code != ErrorCode::HardwareFault)
        return std::unexpected(raw.error());
      return fail(ErrorCode::NotConnected,
                  raw.error().message +
                      "; check its power and network cable: the next capture reconnects");
    }
    const std::string cameraLabel = "camera " + camera.info().describe();
    Frame frame;
    auto intrinsics = chooseIntrinsics(settings.intrinsics,
                                       camera.intrinsics(raw->width, raw->height), cellIntrinsics,
                                       raw->width, raw->height, cameraLabel);
    if (!intrinsics) return std::unexpected(intrinsics.error());
    frame.intrinsics = *intrinsics;
    if (!depth) {
      auto gray = decodeMono(raw->data, raw->width, raw->height, raw->pixelFormat);
      if (!gray) return std::unexpected(gray.error());
      frame.gray = std::move(*gray);
    } else {
      auto parameters = camera.scan3dParameters();
      if (!parameters) return std::unexpected(parameters.error());
      auto decoded = raw->pixelFormat == "Coord3D_C16"
                         ? decodeCoord3dC16(raw->data, raw->width, raw->height, *parameters,
                                            frame.intrinsics)
                         : decodeCoord3dAbc32f(raw->data, raw->width, raw->height, *parameters);
      if (!decoded) return fail(decoded.error().code, cameraLabel + ": " + decoded.error().message);
      frame.cloud = std::move(decoded->cloud);
      frame.depth = std::move(decoded->depth);
    }
    return frame;
  };

  auto frame = thread_->call<Frame>(body, deadline, stop, timeout, kName + ": capture cancelled");
  if (!frame) {
    if (frame.error().message.starts_with(kName)) return std::unexpected(frame.error());
    return std::unexpected(prefixed(frame.error()));
  }
  const auto finished = Clock::now();
  frame->sequence = ++sequence_;
  frame->timestamp = std::chrono::duration<double>(finished - epoch_).count();
  frame->acquisitionSeconds = std::chrono::duration<double>(finished - started).count();
  frame->worldFromCamera = worldFromCamera_;
  frame->source = kName;
  {
    std::lock_guard counters(device_->mutex);
    ++device_->counters.frames;
  }
  const auto now = statistics();
  if (log_ && now.missingPackets + now.incompleteFrames > 0 &&
      (now.missingPackets != before.missingPackets ||
       now.incompleteFrames != before.incompleteFrames))
    log_(LogLevel::Warning,
         kName + ": camera " + device_->currentLabel() + ": " +
             std::to_string(now.missingPackets) + " stream packets lost, " +
             std::to_string(now.resentPackets) + " resent, " +
             std::to_string(now.incompleteFrames) +
             " frames dropped so far; check the network cable and switch, lower packet_size "
             "or the frame rate");
  return frame;
}

Result<std::string> GenICamCapture::featureValue(const std::string& feature,
                                                 std::stop_token stop) {
  std::lock_guard lock(mutex_);
  if (!connected_)
    return fail(ErrorCode::NotConnected, kName + ": connect before reading " + feature);
  auto value = thread_->call<std::string>(
      [device = device_, feature](std::stop_token) -> Result<std::string> {
        if (!device->camera)
          return fail(ErrorCode::NotConnected, "the camera is being reconnected");
        return device->camera->featureValue(feature);
      },
      after(settings_.frameTimeoutSeconds), stop,
      kName + ": the camera did not answer a read of " + feature + " within frame_timeout",
      kName + ": read cancelled");
  if (!value && !value.error().message.starts_with(kName))
    return std::unexpected(prefixed(value.error()));
  return value;
}

LinkStatistics GenICamCapture::statistics() const {
  std::lock_guard lock(device_->mutex);
  LinkStatistics out = device_->counters;
  out.resentPackets = device_->closed.resentPackets + device_->current.resentPackets;
  out.missingPackets = device_->closed.missingPackets + device_->current.missingPackets;
  out.incompleteFrames = device_->closed.incompleteFrames + device_->current.incompleteFrames;
  return out;
}

std::string GenICamCapture::deviceLabel() const { return device_->currentLabel(); }

}  // namespace pdk::capture_genicam
