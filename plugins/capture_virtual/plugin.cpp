// Registers the virtual structured-light camera as a 3D and a 2D capture service.

#include "engine/plugin/plugin_api.hpp"
#include "plugins/capture_virtual/virtual_capture.hpp"

PDK_REGISTER_PLUGIN(capture_virtual, "0.1.0", registrar) {
  using pdk::capture_virtual::VirtualCapture;
  registrar.add<pdk::Capture3D, VirtualCapture>(
      "VirtualCapture",
      "Simulated structured-light sensor over a physics-settled pile of the cell's part, with "
      "projector shadows, dropouts, depth noise and ground truth.");
  registrar.add<pdk::Capture2D, VirtualCapture>(
      "VirtualCapture",
      "Grey image of the simulated structured-light sensor (projector and ambient light), with "
      "ground truth.");
}
