// GenICamCapture's frame rate and latency against a GigE Vision camera (Aravis's fake camera in
// bench/README.md): captures N frames in a row and prints frames per second, the latency of each
// capture (call to decoded frame: trigger, exposure, transfer, decoding) and the packet counters.
//
//   arv-fake-gv-camera-0.8 -i 127.0.0.1 -s BENCH &
//   genicam_bench --serial BENCH --frames 200 --width 1280 --height 1024 [--trigger free_run]
//                 [--format Mono8] [--features "AcquisitionFrameRate=100"]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/cell/cell.hpp"
#include "engine/params/schema.hpp"
#include "plugins/capture_genicam/genicam_capture.hpp"

using namespace pdk;
using pdk::capture_genicam::GenICamCapture;

namespace {

struct Options {
  nlohmann::json params = nlohmann::json::object();
  int frames = 100;
  int width = 1280, height = 1024;
};

[[noreturn]] void usage(const char* problem) {
  std::fprintf(stderr,
               "%s\nusage: genicam_bench (--serial S | --address A | --name N) [--frames 100] "
               "[--width 1280] [--height 1024] [--trigger software|free_run] [--format Mono8] "
               "[--features 'F=V ...'] [--timeout 2]\n",
               problem);
  std::exit(2);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) usage(("missing value after " + flag).c_str());
    const std::string value = argv[++i];
    if (flag == "--serial") o.params["serial"] = value;
    else if (flag == "--address") o.params["address"] = value;
    else if (flag == "--name") o.params["name"] = value;
    else if (flag == "--trigger") o.params["trigger"] = value;
    else if (flag == "--format") o.params["pixel_format_2d"] = value;
    else if (flag == "--features") o.params["features"] = value;
    else if (flag == "--timeout") o.params["frame_timeout"] = std::stod(value);
    else if (flag == "--frames") o.frames = std::stoi(value);
    else if (flag == "--width") o.width = std::stoi(value);
    else if (flag == "--height") o.height = std::stoi(value);
    else usage(("unknown option " + flag).c_str());
  }
  o.params["width"] = o.width;
  o.params["height"] = o.height;
  return o;
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(index, values.size() - 1)];
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse(argc, argv);
  const auto schema = GenICamCapture::schema();
  if (const auto issues = params::validate(schema, options.params); !issues.empty())
    usage(params::describe(issues).c_str());
  cell::Cell cell;
  const auto w = static_cast<std::size_t>(options.width), h = static_cast<std::size_t>(options.height);
  cell.camera.intrinsics = {w, h, 1000, 1000, (options.width - 1) / 2.0, (options.height - 1) / 2.0};
  ServiceContext context;
  context.cell = &cell;
  GenICamCapture camera;
  if (auto status = camera.configure(params::withDefaults(schema, options.params), context);
      !status) {
    std::fprintf(stderr, "%s\n", status.error().describe().c_str());
    return 1;
  }
  if (auto status = camera.connect({}); !status) {
    std::fprintf(stderr, "%s\n", status.error().describe().c_str());
    return 1;
  }
  (void)camera.capture2D({});  // the first frame starts the stream: not counted
  std::vector<double> latencies;
  int failures = 0;
  const auto started = std::chrono::steady_clock::now();
  for (int i = 0; i < options.frames; ++i) {
    auto frame = camera.capture2D({});
    if (!frame) {
      ++failures;
      std::fprintf(stderr, "frame %d: %s\n", i, frame.error().describe().c_str());
      continue;
    }
    latencies.push_back(frame->acquisitionSeconds * 1e3);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const auto stats = camera.statistics();
  camera.disconnect();
  std::printf("camera      %s, %d x %d, trigger %s\n", camera.deviceLabel().c_str(), options.width,
              options.height, options.params.value("trigger", "software").c_str());
  std::printf("frames      %zu of %d in %.2f s: %.1f frames/s\n", latencies.size(), options.frames,
              wall, static_cast<double>(latencies.size()) / wall);
  std::printf("latency ms  median %.1f  p95 %.1f  max %.1f  min %.1f\n", percentile(latencies, 0.5),
              percentile(latencies, 0.95), percentile(latencies, 1.0), percentile(latencies, 0.0));
  std::printf("packets     lost %llu  resent %llu  incomplete frames %llu  reconnects %llu  failures %d\n",
              static_cast<unsigned long long>(stats.missingPackets),
              static_cast<unsigned long long>(stats.resentPackets),
              static_cast<unsigned long long>(stats.incompleteFrames),
              static_cast<unsigned long long>(stats.reconnects), failures);
  return failures == 0 ? 0 : 1;
}
