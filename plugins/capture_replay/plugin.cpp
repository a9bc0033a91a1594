#include "engine/plugin/plugin_api.hpp"
#include "plugins/capture_replay/replay_capture.hpp"

PDK_REGISTER_PLUGIN(capture_replay, "1.0.0", r) {
  using pdk::capture_replay::ReplayCapture;
  r.add<pdk::Capture3D, ReplayCapture>("ReplayCapture",
                                       "Plays recorded frames back in order, optionally in a loop");
  r.add<pdk::Capture2D, ReplayCapture>("ReplayCapture",
                                       "Plays the grey images of recorded frames back in order");
}
