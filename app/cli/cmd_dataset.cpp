// `pdk dataset ARCHIVE -o DIR --frames N [--seed S] [--parts-min A --parts-max B]`: renders
// synthetic frames of the archive's cell with VirtualCapture, each a fresh pile, and writes them
// as a BOP dataset with ground truth for training and evaluation
// (engine/studies/dataset_render.hpp renders and writes them).

#include <cstdio>
#include <iostream>

#include "app/cli/cli_common.hpp"
#include "app/cli/progress.hpp"
#include "engine/studies/dataset_render.hpp"

namespace pdk::cli {

namespace {

constexpr std::int64_t kMaxSeed = studies::kMaxDatasetSeed;

struct DatasetOptions {
  std::string archive;
  std::string output;
  int frames = 0;
  std::int64_t seed = 1;
  std::optional<int> partsMin, partsMax;
  std::optional<double> resolutionScale;
  bool verbose = false;
};

void dataset(const DatasetOptions& o, const CommonOptions& common) {
  studies::DatasetRequest request;
  request.archive = o.archive;
  request.output = o.output;
  request.frames = o.frames;
  request.seed = o.seed;
  request.partsMin = o.partsMin;
  request.partsMax = o.partsMax;
  request.resolutionScale = o.resolutionScale;
  auto registry = loadPlugins(common);
  const auto plan = orThrow(studies::planDataset(*registry, request));
  if (!common.quiet) {
    if (!plan.captureNote.empty()) std::cerr << "pdk: note: " << plan.captureNote << "\n";
    const int lo = plan.partsMin, hi = plan.partsMax;
    std::cerr << "pdk: rendering " << o.frames << " frames of cell '" << plan.archive.cell.name
              << "' (" << lo << (lo == hi ? "" : " to " + std::to_string(hi)) << " parts, seed "
              << o.seed << ") into " << o.output << "\n";
  }
  Progress progress("frames", static_cast<std::size_t>(o.frames), !common.quiet);
  std::stop_source stop;
  auto summary = studies::renderDataset(
      *registry, plan, stop.get_token(),
      [&progress](std::size_t done, std::size_t) { progress.update(done); },
      [&o](LogLevel level, const std::string& line) {
        if (o.verbose || level >= LogLevel::Warning) std::cerr << "\n  " << line << "\n";
      });
  progress.finish();
  const auto written = orThrow(std::move(summary));
  if (!common.quiet) {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.1f", progress.elapsed());
    std::cout << "wrote " << o.frames << " frames with " << written.objects
              << " annotated parts to " << written.sceneDir.string() << " in " << seconds
              << " s\n";
  }
}

}  // namespace

void addDatasetCommand(CLI::App& app, CommonOptions& common) {
  auto* cmd = app.add_subcommand(
      "dataset", "Render synthetic frames of an archive's cell as a BOP dataset with ground truth");
  auto o = std::make_shared<DatasetOptions>();
  cmd->add_option("archive", o->archive, "Pipeline archive (.pdk) whose cell is rendered")
      ->required();
  cmd->add_option("-o,--output", o->output, "New or empty folder for the dataset")->required();
  cmd->add_option("--frames", o->frames, "Frames to render, each a fresh pile")
      ->required()
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", o->seed, "Seed of the first frame; frame i uses seed + i")
      ->check(CLI::Range(std::int64_t{1}, kMaxSeed));
  cmd->add_option("--parts-min", o->partsMin,
                  "Fewest parts in a pile (default: the archive's part_count)")
      ->check(CLI::Range(1, 500));
  cmd->add_option("--parts-max", o->partsMax, "Most parts in a pile (default: --parts-min)")
      ->check(CLI::Range(1, 500));
  cmd->add_option(
         "--resolution-scale", o->resolutionScale,
         "Render at this fraction of the camera's resolution (VirtualCapture's resolution_scale)")
      ->check(CLI::Range(0.05, 2.0));
  cmd->add_flag("-v,--verbose", o->verbose, "Print VirtualCapture's log lines");
  cmd->callback([o, &common] { dataset(*o, common); });
}

}  // namespace pdk::cli
