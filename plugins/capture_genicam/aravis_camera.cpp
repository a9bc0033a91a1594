#include "plugins/capture_genicam/aravis_camera.hpp"

#include <arv.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <sstream>

namespace pdk::capture_genicam {

namespace {

constexpr int kStreamBuffers = 4;
constexpr auto kPopSlice = std::chrono::milliseconds(20);

/// The message of `error` (cleared), or "" when there is none.
std::string take(GError*& error) {
  if (!error) return {};
  std::string message = error->message ? error->message : "unknown error";
  g_clear_error(&error);
  return message;
}

std::string text(const char* value) { return value ? value : ""; }

std::vector<std::string> strings(const char** values, guint count) {
  std::vector<std::string> out;
  for (guint i = 0; values && i < count; ++i) out.push_back(text(values[i]));
  g_free(values);
  return out;
}

std::string joined(const std::vector<std::string>& values) {
  std::string out;
  for (const auto& v : values) out += (out.empty() ? "" : ", ") + v;
  return out.empty() ? "none" : out;
}

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string addressOf(ArvDevice* device) {
  if (!ARV_IS_GV_DEVICE(device)) return {};
  GSocketAddress* socket = arv_gv_device_get_device_address(ARV_GV_DEVICE(device));
  if (!socket || !G_IS_INET_SOCKET_ADDRESS(socket)) return {};
  gchar* address =
      g_inet_address_to_string(g_inet_socket_address_get_address(G_INET_SOCKET_ADDRESS(socket)));
  std::string out = text(address);
  g_free(address);
  return out;
}

}  // namespace

std::string DeviceInfo::describe() const {
  std::string out = id.empty() ? model : id;
  std::string where;
  if (!serial.empty()) where = "serial " + serial;
  if (!address.empty()) where += (where.empty() ? "at " : " at ") + address;
  return where.empty() ? out : out + " (" + where + ")";
}

std::vector<DeviceInfo> discoverCameras() {
  arv_update_device_list();
  std::vector<DeviceInfo> found;
  for (unsigned i = 0; i < arv_get_n_devices(); ++i)
    found.push_back({text(arv_get_device_id(i)), text(arv_get_device_vendor(i)),
                     text(arv_get_device_model(i)), text(arv_get_device_serial_nbr(i)),
                     text(arv_get_device_address(i)), text(arv_get_device_protocol(i))});
  return found;
}

Result<DeviceInfo> chooseCamera(const CameraSelector& selector,
                                const std::vector<DeviceInfo>& found) {
  std::vector<DeviceInfo> matching;
  for (const auto& device : found) {
    if (!selector.serial.empty() && device.serial != selector.serial) continue;
    if (!selector.name.empty() && device.id != selector.name && device.model != selector.name)
      continue;
    matching.push_back(device);
  }
  if (matching.size() == 1) return matching.front();
  std::string list;
  for (const auto& device : found) list += (list.empty() ? "" : ", ") + device.describe();
  const std::string seen = found.empty() ? "Aravis found no camera at all"
                                         : "Aravis found " + list;
  if (matching.empty())
    return fail(ErrorCode::NotFound,
                "no GenICam camera with " + selector.describe() + ": " + seen +
                    ". Check that the camera is powered and on a network this machine is on "
                    "(same subnet for GigE Vision discovery, or give its address), and the "
                    "serial on its label; arv-camera-test-0.8 lists the cameras Aravis sees");
  return fail(ErrorCode::NotFound, std::to_string(matching.size()) + " cameras fit " +
                                       selector.describe() + " (" + seen +
                                       "); set serial or name to choose one");
}

struct AravisCamera::Impl {
  ArvCamera* camera = nullptr;
  ArvDevice* device = nullptr;  // owned by camera
  ArvStream* stream = nullptr;
  gulong lostHandler = 0;
  std::atomic<bool> lost{false};
  DeviceInfo info;
  std::string streamingFormat;
  ArvPixelFormat expectedPixel = 0;
  PacketStatistics closedStreams;  // counters of the streams already destroyed
  std::uint64_t incompleteFrames = 0;

  std::string label() const { return "camera " + info.describe(); }

  PacketStatistics streamStatistics() const {
    PacketStatistics out;
    if (!stream) return out;
    guint64 completed = 0, failures = 0, underruns = 0;
    arv_stream_get_statistics(stream, &completed, &failures, &underruns);
    out.completedFrames = completed;
    out.failedFrames = failures;
    if (ARV_IS_GV_STREAM(stream)) {
      guint64 resent = 0, missing = 0;
      arv_gv_stream_get_statistics(ARV_GV_STREAM(stream), &resent, &missing);
      out.resentPackets = resent;
      out.missingPackets = missing;
    }
    return out;
  }

  /// Stops acquisition and destroys the stream, keeping its counters.
  void stopStreaming() {
    if (!stream) return;
    if (!lost) {
      GError* error = nullptr;
      arv_camera_stop_acquisition(camera, &error);
      g_clear_error(&error);
    }
    const auto last = streamStatistics();
    closedStreams.completedFrames += last.completedFrames;
    closedStreams.failedFrames += last.failedFrames;
    closedStreams.resentPackets += last.resentPackets;
    closedStreams.missingPackets += last.missingPackets;
    g_clear_object(&stream);
    streamingFormat.clear();
  }

  Status outOfBounds(const std::string& feature, const std::string& value,
                     const std::string& bounds) {
    return fail(ErrorCode::InvalidParameter, label() + " cannot take " + feature + " = " + value +
                                                 ": it accepts " + bounds +
                                                 "; choose a value within them");
  }

  Status refused(const std::string& feature, const std::string& value, GError*& error,
                 const std::string& bounds = "") {
    const std::string reason = take(error);
    return fail(ErrorCode::InvalidParameter,
                label() + " refused " + feature + " = " + value + ": " + reason +
                    (bounds.empty() ? "" : " (it accepts " + bounds + ")") +
                    "; choose a value the camera accepts");
  }
};

namespace {

void onControlLost(ArvDevice*, gpointer flag) {
  static_cast<std::atomic<bool>*>(flag)->store(true);
}

}  // namespace

AravisCamera::AravisCamera(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

AravisCamera::~AravisCamera() {
  impl_->stopStreaming();
  if (impl_->lostHandler) g_signal_handler_disconnect(impl_->device, impl_->lostHandler);
  g_clear_object(&impl_->camera);
}

Result<std::unique_ptr<AravisCamera>> AravisCamera::open(const std::string& id) {
  GError* error = nullptr;
  ArvCamera* camera = arv_camera_new(id.c_str(), &error);
  if (!camera)
    return fail(ErrorCode::Unreachable,
                "cannot open camera '" + id + "': " + take(error) +
                    "; check that it is powered and reachable, and that no other program "
                    "(a viewer, another pipeline) controls it: a GigE Vision camera takes one "
                    "controller at a time");
  // Aravis then refuses a value outside a feature's bounds instead of writing it.
  arv_camera_set_range_check_policy(camera, ARV_RANGE_CHECK_POLICY_ENABLE);
  auto impl = std::make_unique<Impl>();
  impl->camera = camera;
  impl->device = arv_camera_get_device(camera);
  impl->info.id = text(arv_camera_get_device_id(camera, &error));
  g_clear_error(&error);
  impl->info.vendor = text(arv_camera_get_vendor_name(camera, &error));
  g_clear_error(&error);
  impl->info.model = text(arv_camera_get_model_name(camera, &error));
  g_clear_error(&error);
  impl->info.serial = text(arv_camera_get_device_serial_number(camera, &error));
  g_clear_error(&error);
  impl->info.address = addressOf(impl->device);
  // The id discovery gives a GigE Vision camera; DeviceID alone is often just the serial.
  if (!impl->info.vendor.empty() && !impl->info.model.empty() && !impl->info.serial.empty())
    impl->info.id = impl->info.vendor + "-" + impl->info.model + "-" + impl->info.serial;
  impl->info.protocol = arv_camera_is_gv_device(camera)   ? "GigEVision"
                        : arv_camera_is_uv_device(camera) ? "USB3Vision"
                                                          : "";
  impl->lostHandler = g_signal_connect(impl->device, "control-lost", G_CALLBACK(onControlLost),
                                       &impl->lost);
  return std::unique_ptr<AravisCamera>(new AravisCamera(std::move(impl)));
}

const DeviceInfo& AravisCamera::info() const { return impl_->info; }

bool AravisCamera::controlLost() const { return impl_->lost; }

Status AravisCamera::apply(const GenICamSettings& settings) {
  Impl& d = *impl_;
  d.stopStreaming();
  GError* error = nullptr;
  if (settings.width || settings.height) {
    gint x = 0, y = 0, width = 0, height = 0;
    arv_camera_get_region(d.camera, &x, &y, &width, &height, &error);
    if (error) return d.refused("Width/Height", "(read)", error);
    const int w = settings.width.value_or(width), h = settings.height.value_or(height);
    gint wMin = 0, wMax = 0, hMin = 0, hMax = 0;
    arv_camera_get_width_bounds(d.camera, &wMin, &wMax, nullptr);
    arv_camera_get_height_bounds(d.camera, &hMin, &hMax, nullptr);
    const std::string bounds = "width " + std::to_string(wMin) + " to " + std::to_string(wMax) +
                               ", height " + std::to_string(hMin) + " to " +
                               std::to_string(hMax);
    if (w < wMin || w > wMax || h < hMin || h > hMax)
      return fail(ErrorCode::InvalidParameter,
                  d.label() + " cannot take a region of " + std::to_string(w) + " x " +
                      std::to_string(h) + " pixels: it accepts " + bounds +
                      "; set width and height within them");
    arv_camera_set_region(d.camera, 0, 0, w, h, &error);
    if (error) return d.refused("Width x Height", std::to_string(w) + " x " + std::to_string(h),
                                error, bounds);
  }
  if (settings.exposureUs) {
    double lo = 0, hi = 0;
    arv_camera_get_exposure_time_bounds(d.camera, &lo, &hi, nullptr);
    if (hi > lo && (*settings.exposureUs < lo || *settings.exposureUs > hi))
      return d.outOfBounds("ExposureTime", number(*settings.exposureUs) + " us",
                           number(lo) + " to " + number(hi) + " us");
    arv_camera_set_exposure_time(d.camera, *settings.exposureUs, &error);
    if (error) return d.refused("ExposureTime", number(*settings.exposureUs) + " us", error,
                                number(lo) + " to " + number(hi) + " us");
  }
  if (settings.gainDb) {
    double lo = 0, hi = 0;
    arv_camera_get_gain_bounds(d.camera, &lo, &hi, nullptr);
    if (hi > lo && (*settings.gainDb < lo || *settings.gainDb > hi))
      return d.outOfBounds("Gain", number(*settings.gainDb) + " dB",
                           number(lo) + " to " + number(hi) + " dB");
    arv_camera_set_gain(d.camera, *settings.gainDb, &error);
    if (error) return d.refused("Gain", number(*settings.gainDb) + " dB", error,
                                number(lo) + " to " + number(hi) + " dB");
  }
  if (settings.packetSize && arv_camera_is_gv_device(d.camera)) {
    arv_camera_gv_set_packet_size(d.camera, *settings.packetSize, &error);
    if (error) return d.refused("GevSCPSPacketSize", std::to_string(*settings.packetSize), error);
    // Keep the size asked for: Aravis would otherwise adjust it when the stream starts.
    arv_camera_gv_set_packet_size_adjustment(d.camera, ARV_GV_PACKET_SIZE_ADJUSTMENT_NEVER);
  }
  if (settings.trigger == Trigger::Software) {
    if (!arv_camera_is_software_trigger_supported(d.camera, nullptr))
      return fail(ErrorCode::Unsupported,
                  d.label() + " has no software trigger (TriggerSoftware); use trigger free_run");
    arv_camera_set_trigger(d.camera, "Software", &error);
    if (error) return d.refused("TriggerSource", "Software", error);
  } else {
    arv_camera_clear_triggers(d.camera, &error);
    if (error) return d.refused("TriggerMode", "Off", error);
  }
  arv_camera_set_acquisition_mode(d.camera, ARV_ACQUISITION_MODE_CONTINUOUS, &error);
  if (error) return d.refused("AcquisitionMode", "Continuous", error);
  if (!settings.extraFeatures.empty() &&
      !arv_device_set_features_from_string(d.device, settings.extraFeatures.c_str(), &error))
    return d.refused("features", "'" + settings.extraFeatures + "'", error);
  return {};
}

std::vector<std::string> AravisCamera::pixelFormats() {
  guint count = 0;
  GError* error = nullptr;
  const char** values =
      arv_camera_dup_available_pixel_formats_as_strings(impl_->camera, &count, &error);
  g_clear_error(&error);
  return strings(values, count);
}

Status AravisCamera::stream(const std::string& pixelFormat) {
  Impl& d = *impl_;
  if (d.stream && d.streamingFormat == pixelFormat) return {};
  d.stopStreaming();
  const auto offered = pixelFormats();
  if (std::find(offered.begin(), offered.end(), pixelFormat) == offered.end())
    return fail(ErrorCode::Unsupported,
                d.label() + " does not offer pixel format " + pixelFormat + " (it offers " +
                    joined(offered) + "); choose one of them, or use a camera that has it");
  GError* error = nullptr;
  arv_camera_set_pixel_format_from_string(d.camera, pixelFormat.c_str(), &error);
  if (error) return d.refused("PixelFormat", pixelFormat, error);
  d.expectedPixel = arv_camera_get_pixel_format(d.camera, &error);
  g_clear_error(&error);
  const guint payload = arv_camera_get_payload(d.camera, &error);
  if (error || payload == 0)
    return fail(ErrorCode::HardwareFault, d.label() + " reports no payload size: " +
                                              take(error) + "; power-cycle the camera");
  d.stream = arv_camera_create_stream(d.camera, nullptr, nullptr, &error);
  if (!d.stream)
    return fail(ErrorCode::HardwareFault,
                d.label() + " would not open a stream: " + take(error) +
                    "; check that a firewall lets its UDP stream packets in");
  for (int i = 0; i < kStreamBuffers; ++i)
    arv_stream_push_buffer(d.stream, arv_buffer_new(payload, nullptr));
  arv_camera_start_acquisition(d.camera, &error);
  if (error) {
    const std::string reason = take(error);
    g_clear_object(&d.stream);
    return fail(ErrorCode::HardwareFault,
                d.label() + " did not start acquisition: " + reason + "; power-cycle it");
  }
  d.streamingFormat = pixelFormat;
  return {};
}

Result<RawFrame> AravisCamera::grab(Trigger trigger, Clock::time_point deadline,
                                    std::stop_token stop) {
  Impl& d = *impl_;
  if (!d.stream) return fail(ErrorCode::Internal, "grab() before stream()");
  // Frames already waiting were exposed before this call: hand their buffers back.
  while (ArvBuffer* stale = arv_stream_try_pop_buffer(d.stream))
    arv_stream_push_buffer(d.stream, stale);
  const auto lostError = [&] {
    return fail(ErrorCode::NotConnected, d.label() + " stopped answering (control link lost)");
  };
  for (;;) {
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, "capture cancelled");
    if (d.lost) return lostError();
    if (Clock::now() >= deadline)
      return fail(ErrorCode::Timeout, d.label() + " delivered no complete frame in time");
    if (trigger == Trigger::Software) {
      GError* error = nullptr;
      arv_camera_software_trigger(d.camera, &error);
      if (error) {
        const std::string reason = take(error);
        if (d.lost) return lostError();
        return fail(ErrorCode::HardwareFault,
                    d.label() + " did not take the software trigger: " + reason);
      }
    }
    ArvBuffer* buffer = nullptr;
    while (!buffer) {
      if (stop.stop_requested()) return fail(ErrorCode::Aborted, "capture cancelled");
      if (d.lost) return lostError();
      const auto now = Clock::now();
      if (now >= deadline)
        return fail(ErrorCode::Timeout, d.label() + " delivered no complete frame in time");
      const auto slice = std::min<Clock::duration>(kPopSlice, deadline - now);
      buffer = arv_stream_timeout_pop_buffer(
          d.stream,
          static_cast<guint64>(
              std::chrono::duration_cast<std::chrono::microseconds>(slice).count()));
    }
    if (arv_buffer_get_status(buffer) != ARV_BUFFER_STATUS_SUCCESS) {
      ++d.incompleteFrames;  // lost packets or a cut frame: ask for another
      arv_stream_push_buffer(d.stream, buffer);
      continue;
    }
    RawFrame frame;
    const ArvPixelFormat pixel = arv_buffer_get_image_pixel_format(buffer);
    if (pixel != d.expectedPixel) {
      arv_stream_push_buffer(d.stream, buffer);
      return fail(ErrorCode::FormatError,
                  d.label() + " sent a frame in another pixel format than " + d.streamingFormat +
                      "; check that nothing else changes its PixelFormat");
    }
    size_t size = 0;
    const auto* bytes = static_cast<const std::uint8_t*>(arv_buffer_get_image_data(buffer, &size));
    frame.width = static_cast<std::size_t>(std::max(0, arv_buffer_get_image_width(buffer)));
    frame.height = static_cast<std::size_t>(std::max(0, arv_buffer_get_image_height(buffer)));
    frame.pixelFormat = d.streamingFormat;
    frame.frameId = arv_buffer_get_frame_id(buffer);
    if (bytes) frame.data.assign(bytes, bytes + size);
    arv_stream_push_buffer(d.stream, buffer);
    return frame;
  }
}

Result<Scan3dParameters> AravisCamera::scan3dParameters() {
  Impl& d = *impl_;
  Scan3dParameters out;
  GError* error = nullptr;
  const auto has = [&](const char* feature) {
    const bool available = arv_device_is_feature_available(d.device, feature, &error);
    g_clear_error(&error);
    return available;
  };
  const auto readFloat = [&](const char* feature, double fallback) {
    if (!has(feature)) return fallback;
    const double value = arv_device_get_float_feature_value(d.device, feature, &error);
    return take(error).empty() ? value : fallback;
  };
  const std::pair<const char*, CoordinateTransform*> coordinates[] = {
      {"CoordinateA", &out.a}, {"CoordinateB", &out.b}, {"CoordinateC", &out.c}};
  for (const auto& [selector, transform] : coordinates) {
    if (has("Scan3dCoordinateSelector")) {
      arv_device_set_string_feature_value(d.device, "Scan3dCoordinateSelector", selector, &error);
      if (!take(error).empty()) continue;
    }
    transform->scale = readFloat("Scan3dCoordinateScale", 1.0);
    transform->offset = readFloat("Scan3dCoordinateOffset", 0.0);
  }
  if (has("Scan3dDistanceUnit")) {
    const std::string unit =
        text(arv_device_get_string_feature_value(d.device, "Scan3dDistanceUnit", &error));
    g_clear_error(&error);
    if (unit == "Millimeter") out.metresPerUnit = 0.001;
    else if (unit == "Meter") out.metresPerUnit = 1.0;
    else if (unit == "Inch") out.metresPerUnit = 0.0254;
    else
      return fail(ErrorCode::Unsupported, d.label() + " measures in Scan3dDistanceUnit '" + unit +
                                              "'; set it to Millimeter");
  }
  if (has("Scan3dInvalidDataFlag")) {
    out.invalidDataFlag =
        arv_device_get_boolean_feature_value(d.device, "Scan3dInvalidDataFlag", &error);
    g_clear_error(&error);
    out.invalidDataValue = readFloat("Scan3dInvalidDataValue", 0.0);
  }
  return out;
}

std::optional<CameraIntrinsics> AravisCamera::intrinsics(std::size_t width, std::size_t height) {
  Impl& d = *impl_;
  GError* error = nullptr;
  double values[3];
  const char* features[3] = {"Scan3dFocalLength", "Scan3dPrincipalPointU",
                             "Scan3dPrincipalPointV"};
  for (int i = 0; i < 3; ++i) {
    const bool available = arv_device_is_feature_available(d.device, features[i], &error);
    g_clear_error(&error);
    if (!available) return std::nullopt;
    values[i] = arv_device_get_float_feature_value(d.device, features[i], &error);
    if (!take(error).empty()) return std::nullopt;
  }
  CameraIntrinsics out{width, height, values[0], values[0], values[1], values[2]};
  if (!out.isValid()) return std::nullopt;
  return out;
}

Result<std::string> AravisCamera::featureValue(const std::string& feature) {
  ArvGcNode* node = arv_device_get_feature(impl_->device, feature.c_str());
  if (!node || !ARV_IS_GC_FEATURE_NODE(node))
    return fail(ErrorCode::NotFound, impl_->label() + " has no feature " + feature);
  GError* error = nullptr;
  const char* value = arv_gc_feature_node_get_value_as_string(ARV_GC_FEATURE_NODE(node), &error);
  if (error)
    return fail(ErrorCode::HardwareFault,
                impl_->label() + " did not answer a read of " + feature + ": " + take(error));
  return text(value);
}

PacketStatistics AravisCamera::statistics() const {
  PacketStatistics out = impl_->closedStreams;
  const auto now = impl_->streamStatistics();
  out.completedFrames += now.completedFrames;
  out.failedFrames += now.failedFrames;
  out.resentPackets += now.resentPackets;
  out.missingPackets += now.missingPackets;
  out.incompleteFrames = impl_->incompleteFrames;
  return out;
}

}  // namespace pdk::capture_genicam
