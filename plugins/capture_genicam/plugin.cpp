#include "engine/plugin/plugin_api.hpp"
#include "plugins/capture_genicam/genicam_capture.hpp"

PDK_REGISTER_PLUGIN(capture_genicam, "1.0.0", r) {
  using pdk::capture_genicam::GenICamCapture;
  r.add<pdk::Capture3D, GenICamCapture>(
      "GenICamCapture",
      "GigE Vision / USB3 Vision 3D camera through Aravis: Coord3D_C16 depth or Coord3D_ABC32f "
      "point map, with the GenICam Scan3d features");
  r.add<pdk::Capture2D, GenICamCapture>(
      "GenICamCapture", "GigE Vision / USB3 Vision camera through Aravis: monochrome images");
}
