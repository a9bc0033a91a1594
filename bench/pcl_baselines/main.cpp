// PPFLocalization against PCL's SHOT+GC and FPFH+SampleConsensusPrerejective pipelines on a BOP
// dataset made by `pdk dataset`, in one run, scored as `pdk eval` scores (MSSD < 0.2 x diameter,
// parts at least half visible are detectable). Timed, so run it pinned (bench/README.md):
//
//   taskset -c 0,1 build/bin/bench_pcl_baselines DATASET [FRAMES] [ppf,shot,fpfh]
//
// The cell is the demo cell (its bin is every method's crop), the part the dataset's model.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "engine/io/bop_reader.hpp"
#include "engine/studies/evaluation.hpp"
#include "bench/pcl_baselines/pcl_pipelines.hpp"
#include "bench/demo_cell.hpp"
#include "engine/core/heap.hpp"
#include "plugins/localization_ppf/ppf_localization.hpp"

using namespace pdk;

int main(int argc, char** argv) {
  keepLargeAllocationsInHeap();  // as the pdk tool does
  if (argc < 2) {
    std::cerr << "usage: bench_pcl_baselines DATASET [FRAMES] [ppf,shot,fpfh]\n";
    return 2;
  }
  auto dataset = io::openBopDataset(argv[1]);
  if (!dataset) {
    std::cerr << dataset.error().describe() << "\n";
    return 1;
  }
  studies::evaluation::EvalOptions options;
  if (argc > 2) options.maxFrames = std::stoul(argv[2]);
  const std::string methods = argc > 3 ? argv[3] : "ppf,shot,fpfh";
  cell::Cell cell = bench::demoCellWithPartOf(*dataset);
  ServiceContext context;
  context.cell = &cell;
  std::printf("| method | frames | detectable | TP | FP | recall | precision | median s/frame | mean s/frame |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  std::stringstream list(methods);
  for (std::string method; std::getline(list, method, ',');) {
    std::unique_ptr<Localization> localizer;
    nlohmann::json params = nlohmann::json::object();
    std::string name;
    if (method == "ppf") {
      params = params::withDefaults(plugins::localization_ppf::PpfLocalization::schema(), {});
      localizer = std::make_unique<plugins::localization_ppf::PpfLocalization>();
      name = "PPFLocalization (defaults)";
    } else if (method == "shot") {
      localizer = bench::makeShotGc({});
      name = "PCL SHOT + GC + ICP";
    } else if (method == "fpfh") {
      localizer = bench::makeFpfhPrerejective({});
      name = "PCL FPFH + prerejective RANSAC + ICP";
    } else {
      std::cerr << "unknown method '" << method << "' (ppf, shot, fpfh)\n";
      return 2;
    }
    if (auto s = localizer->configure(params, context); !s) {
      std::cerr << s.error().describe() << "\n";
      return 1;
    }
    auto report = studies::evaluation::evaluate(*localizer, *dataset, options, {}, name);
    if (!report) {
      std::cerr << report.error().describe() << "\n";
      return 1;
    }
    std::printf("| %s | %zu | %d | %d | %d | %.1f %% | %.1f %% | %.3f | %.3f |\n", name.c_str(),
                report->frames.size(), report->detectable(), report->tp(), report->fp(),
                100 * report->recall(), 100 * report->precision(), report->medianSeconds(),
                report->meanSeconds());
    std::fflush(stdout);
  }
  return 0;
}
