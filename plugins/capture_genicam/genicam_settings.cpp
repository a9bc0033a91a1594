#include "plugins/capture_genicam/genicam_settings.hpp"

#include "engine/core/json_io.hpp"

namespace pdk::capture_genicam {

std::string CameraSelector::describe() const {
  std::string out;
  const auto add = [&](const char* what, const std::string& value) {
    if (value.empty()) return;
    if (!out.empty()) out += ", ";
    out += std::string(what) + " '" + value + "'";
  };
  add("serial", serial);
  add("address", address);
  add("name", name);
  return out.empty() ? "any camera" : out;
}

params::Schema genicamSchema() {
  using namespace params;
  return {
      text("serial")
          .defaults("")
          .withLabel("Serial number")
          .inGroup("Camera")
          .withDoc("DeviceSerialNumber of the camera to open (printed on its label); empty: "
                   "any camera, if exactly one is found"),
      text("address")
          .defaults("")
          .withLabel("IP address")
          .inGroup("Camera")
          .withDoc("Address of a GigE Vision camera, opened directly (also across subnets "
                   "where discovery does not reach); with a serial, the camera found there "
                   "must have it"),
      text("name")
          .defaults("")
          .withLabel("Device name")
          .inGroup("Camera")
          .withDoc("Aravis device id (vendor-model-serial, as arv-camera-test-0.8 prints it) "
                   "or model name"),
      choice("trigger", {"software", "free_run"})
          .defaults("software")
          .withLabel("Trigger")
          .inGroup("Acquisition")
          .withDoc("software: each capture fires TriggerSoftware and waits for that frame; "
                   "free_run: the camera streams and a capture takes the next frame"),
      choice("pixel_format_2d", {"Mono8", "Mono10", "Mono12", "Mono14", "Mono16"})
          .defaults("Mono8")
          .withLabel("2D pixel format")
          .inGroup("Acquisition")
          .withDoc("PixelFormat of 2D captures; deeper formats are reduced to 8 bits"),
      choice("pixel_format_3d", {"Coord3D_C16", "Coord3D_ABC32f"})
          .defaults("Coord3D_C16")
          .withLabel("3D pixel format")
          .inGroup("Acquisition")
          .withDoc("PixelFormat of 3D captures: Coord3D_C16 depth (with Scan3dCoordinateScale "
                   "and Offset, and the intrinsics) or Coord3D_ABC32f point map"),
      real("exposure_us")
          .atLeast(1)
          .withUnit("us")
          .withLabel("Exposure time")
          .inGroup("Acquisition")
          .withDoc("ExposureTime; unset: as the camera has it"),
      real("gain_db")
          .atLeast(0)
          .withUnit("dB")
          .withLabel("Gain")
          .inGroup("Acquisition")
          .withDoc("Gain; unset: as the camera has it"),
      integer("width")
          .atLeast(1)
          .withUnit("px")
          .withLabel("Width")
          .inGroup("Acquisition")
          .withDoc("Width of the region of interest (from the sensor's left edge); unset: as "
                   "the camera has it"),
      integer("height")
          .atLeast(1)
          .withUnit("px")
          .withLabel("Height")
          .inGroup("Acquisition")
          .withDoc("Height of the region of interest; unset: as the camera has it"),
      integer("packet_size")
          .range(576, 16384)
          .withUnit("bytes")
          .withLabel("Packet size")
          .inGroup("Network")
          .isAdvanced()
          .withDoc("GevSCPSPacketSize of GigE Vision stream packets; unset: Aravis finds the "
                   "largest the network carries. Above 1500 needs jumbo frames on every link"),
      text("features")
          .defaults("")
          .withLabel("Other features")
          .inGroup("Acquisition")
          .isAdvanced()
          .withDoc("More GenICam features, set last: 'Feature=Value Feature=Value'"),
      real("frame_timeout")
          .range(0.05, 60)
          .defaults(2.0)
          .withUnit("s")
          .withLabel("Frame time-out")
          .inGroup("Time limits")
          .withDoc("Longest a capture waits for its frame, reconnecting included; raise it for "
                   "long exposures"),
      real("connect_timeout")
          .range(0.5, 60)
          .defaults(5.0)
          .withUnit("s")
          .withLabel("Connect time-out")
          .inGroup("Time limits")
          .withDoc("Longest connect() looks for and opens the camera"),
      choice("intrinsics", {"auto", "device", "cell"})
          .defaults("auto")
          .withLabel("Intrinsics from")
          .inGroup("3D")
          .withDoc("device: Scan3dFocalLength and Scan3dPrincipalPoint; cell: the cell's "
                   "camera; auto: the device's when it has them, else the cell's"),
  };
}

Result<GenICamSettings> parseGenICamSettings(const nlohmann::json& params) {
  json_io::Reader in(params, "GenICamCapture");
  GenICamSettings s;
  s.camera.serial = in.optional("serial").string("");
  s.camera.address = in.optional("address").string("");
  s.camera.name = in.optional("name").string("");
  s.trigger = in.optional("trigger").string("software") == "free_run" ? Trigger::FreeRun
                                                                      : Trigger::Software;
  s.pixelFormat2d = in.optional("pixel_format_2d").string("Mono8");
  s.pixelFormat3d = in.optional("pixel_format_3d").string("Coord3D_C16");
  if (in.has("exposure_us")) s.exposureUs = in.optional("exposure_us").positive(1);
  if (in.has("gain_db")) s.gainDb = in.optional("gain_db").number(0);
  if (in.has("width")) s.width = in.optional("width").integer(1);
  if (in.has("height")) s.height = in.optional("height").integer(1);
  if (in.has("packet_size")) s.packetSize = in.optional("packet_size").integer(1500);
  s.extraFeatures = in.optional("features").string("");
  s.frameTimeoutSeconds = in.optional("frame_timeout").positive(2.0);
  s.connectTimeoutSeconds = in.optional("connect_timeout").positive(5.0);
  const auto intrinsics = in.optional("intrinsics").string("auto");
  s.intrinsics = intrinsics == "device" ? IntrinsicsSource::Device
                 : intrinsics == "cell" ? IntrinsicsSource::Cell
                                        : IntrinsicsSource::Auto;
  if (auto status = in.status(); !status) return std::unexpected(status.error());
  return s;
}

}  // namespace pdk::capture_genicam
