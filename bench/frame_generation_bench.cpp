// Time to generate one synthetic frame with VirtualCapture in the demo cell: pile 50 hat parts
// with physics and render the 1280x1024 structured-light frame, on 2 rendering threads.
//
//   build/bin/bench_frame_generation --benchmark_min_time=3
//
// BM_SettleAndRender is the whole frame (drop and settle 50 parts, then render); the others
// split it into its parts and time the per-cycle cost after a pick.

#include <fstream>
#include <memory>

#include <benchmark/benchmark.h>

#include "bench/demo_cell.hpp"
#include "engine/sim/simulated_cell.hpp"
#include "plugins/capture_virtual/virtual_capture.hpp"

namespace {

using pdk::capture_virtual::VirtualCapture;

using pdk::bench::demoCell;

/// A configured (not connected) camera over a fresh simulation.
struct Rig {
  std::shared_ptr<pdk::sim::SimulatedCell> simulation = std::make_shared<pdk::sim::SimulatedCell>();
  std::unique_ptr<VirtualCapture> camera = std::make_unique<VirtualCapture>();

  Rig(int parts, std::int64_t seed, double scale = 1.0) {
    pdk::ServiceContext context;
    context.cell = &demoCell();
    context.dataDir = std::string(PDK_SOURCE_DIR) + "/resources/cells/demo";
    context.simulation = simulation;
    const auto params =
        pdk::params::withDefaults(VirtualCapture::schema(), {{"part_count", parts},
                                                             {"seed", seed},
                                                             {"resolution_scale", scale},
                                                             {"render_threads", 2}});
    if (auto status = camera->configure(params, context); !status)
      throw std::runtime_error(status.error().describe());
  }
  void connect() {
    if (auto status = camera->connect({}); !status)
      throw std::runtime_error(status.error().describe());
  }
  pdk::Frame capture() {
    auto frame = camera->capture3D({});
    if (!frame) throw std::runtime_error(frame.error().describe());
    return std::move(*frame);
  }
};

/// One frame from nothing: drop and settle 50 parts, render 1280x1024. Each run uses another
/// seed, so the figure averages over piles.
void BM_SettleAndRender(benchmark::State& state) {
  std::int64_t seed = 1;
  double simulated = 0;
  for (auto _ : state) {
    Rig rig(static_cast<int>(state.range(0)), seed++);
    rig.connect();
    const pdk::Frame frame = rig.capture();
    benchmark::DoNotOptimize(frame.cloud.points.data());
    simulated += rig.camera->pile()->lastFill().simulatedSeconds;
  }
  state.counters["simulated_s"] = benchmark::Counter(simulated, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_SettleAndRender)->Arg(50)->Arg(13)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Only the pile: drop and settle.
void BM_Settle(benchmark::State& state) {
  std::int64_t seed = 1;
  for (auto _ : state) {
    Rig rig(static_cast<int>(state.range(0)), seed++);
    rig.connect();
    benchmark::DoNotOptimize(rig.simulation->partsInBin());
  }
}
BENCHMARK(BM_Settle)->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Only the rendering: the same settled pile of 50 captured again (nothing to re-settle).
void BM_Render(benchmark::State& state) {
  Rig rig(50, 1, state.range(0) / 100.0);
  rig.connect();
  for (auto _ : state) {
    const pdk::Frame frame = rig.capture();
    benchmark::DoNotOptimize(frame.cloud.points.data());
  }
  state.SetLabel(std::to_string(static_cast<int>(1280 * state.range(0) / 100)) + "x" +
                 std::to_string(static_cast<int>(1024 * state.range(0) / 100)));
}
BENCHMARK(BM_Render)->Arg(100)->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime();

/// A picking cycle's camera cost: the best visible part leaves the bin, the pile re-settles and
/// the next frame is rendered.
void BM_ResettleAfterPick(benchmark::State& state) {
  auto rig = std::make_unique<Rig>(50, 1);
  rig->connect();
  pdk::Frame frame = rig->capture();
  for (auto _ : state) {
    state.PauseTiming();
    if (rig->simulation->partsInBin() < 10) {
      rig = std::make_unique<Rig>(50, static_cast<std::int64_t>(state.iterations()) + 2);
      rig->connect();
      frame = rig->capture();
    }
    const auto& objects = frame.groundTruth->objects;
    const auto best = std::max_element(
        objects.begin(), objects.end(),
        [](const auto& a, const auto& b) { return a.visibleFraction < b.visibleFraction; });
    rig->simulation->attach(best->id, pdk::Pose::Identity());
    rig->simulation->setRobot({}, pdk::Pose(Eigen::Translation3d(2.5, 0, 1.0)));
    rig->simulation->release(true);
    state.ResumeTiming();
    frame = rig->capture();
  }
}
BENCHMARK(BM_ResettleAfterPick)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
