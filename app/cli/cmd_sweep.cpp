// `pdk sweep --dataset DIR --plugin NAME --param KEY --from A --to B --step S [--params JSON]
//  [--archive A] --csv F [--plot F.png]`: the paper's use case 4. Runs a localization plugin over
// a BOP dataset once per value of one parameter and writes detection rate (recall), precision
// and time per frame for each value as CSV, and as a PNG chart (engine/studies/sweep.hpp).

#include <iostream>
#include <optional>

#include "app/cli/cli_common.hpp"
#include "engine/core/text.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/studies/localizer_factory.hpp"
#include "engine/studies/sweep.hpp"
#include "engine/studies/sweep_plot.hpp"

namespace pdk::cli {

namespace {

struct SweepOptions {
  std::string dataset;
  std::string plugin;
  std::string param;
  double from = 0, to = 0, step = 1;
  std::string params = "{}";
  std::optional<std::string> archive;
  std::string csv;
  std::optional<std::string> plot;
  std::size_t maxFrames = 0;
  double mssdFactor = 0.2;
  double minVisible = 0.5;
};

void sweep(const SweepOptions& o, const CommonOptions& common) {
  studies::SweepRequest request;
  request.dataset = o.dataset;
  request.plugin = o.plugin;
  request.param = o.param;
  request.from = o.from;
  request.to = o.to;
  request.step = o.step;
  request.params = orThrow(studies::evaluation::parseParams(o.params));
  if (o.archive) request.archive = *o.archive;
  request.options.mssdFactor = o.mssdFactor;
  request.options.minVisibleFraction = o.minVisible;
  request.options.maxFrames = o.maxFrames;

  auto registry = loadPlugins(common);
  std::stop_source stop;
  const auto onRow = [&](const studies::SweepRow& r) {
    if (!common.quiet)
      std::cerr << formatText("%s = %g: recall %.1f %% (%d/%d), precision %.1f %% (%d FP), "
                              "mean %.3f s, median %.3f s per frame\n",
                              o.param.c_str(), r.value, 100 * r.recall, r.tp, r.detectable,
                              100 * r.precision, r.fp, r.meanSeconds, r.medianSeconds);
  };
  const auto result = orThrow(studies::runSweep(
      *registry, request, stop.get_token(), onRow, [](LogLevel level, const std::string& line) {
        if (level >= LogLevel::Warning) std::cerr << "pdk: " << line << "\n";
      }));
  orThrow(io::writeTextAtomic(o.csv, studies::sweepCsv(o.param, result.rows)));
  if (o.plot) {
    studies::SweepPlotLabels labels;
    labels.title = o.plugin + " on " + std::filesystem::path(o.dataset).filename().string() +
                   formatText(" (%d frames)", result.frames());
    labels.xLabel = o.param + (result.unit.empty() ? "" : " (" + result.unit + ")");
    orThrow(studies::writeSweepPlot(*o.plot, result.rows, labels));
  }
  if (!common.quiet)
    std::cout << "wrote " << result.rows.size() << " values to " << o.csv
              << (o.plot ? " and " + *o.plot : std::string()) << "\n";
}

}  // namespace
void addSweepCommand(CLI::App& app, CommonOptions& common) {
  auto* cmd = app.add_subcommand(
      "sweep", "Evaluate a localization plugin over a BOP dataset for each value of a parameter");
  auto o = std::make_shared<SweepOptions>();
  cmd->add_option("--dataset", o->dataset, "BOP dataset folder (as `pdk dataset` writes it)")
      ->required();
  cmd->add_option("--plugin", o->plugin, "Localization implementation, e.g. LCCPLocalization")
      ->required();
  cmd->add_option("--param", o->param, "Numeric parameter to vary (a key of the plugin's schema)")
      ->required();
  cmd->add_option("--from", o->from, "First value")->required();
  cmd->add_option("--to", o->to, "Last value (included when the steps reach it)")->required();
  cmd->add_option("--step", o->step, "Increment")->required();
  cmd->add_option("--params", o->params,
                  "Other parameters: a JSON object, or a file holding one (default: the schema's)");
  cmd->add_option("--archive", o->archive,
                  "Pipeline archive whose cell (bin, part) the localizer gets; default: a cell "
                  "made of the dataset's model, without a bin");
  cmd->add_option("--csv", o->csv, "Output CSV, one row per value")->required();
  cmd->add_option("--plot", o->plot, "Output PNG chart");
  cmd->add_option("--frames", o->maxFrames, "Evaluate only the first N images (0: all)");
  cmd->add_option("--mssd", o->mssdFactor,
                  "A pose is correct when its MSSD is below this times the part diameter")
      ->check(CLI::Range(0.001, 10.0));
  cmd->add_option("--min-visible", o->minVisible,
                  "A part counts as detectable from this visible fraction")
      ->check(CLI::Range(0.0, 1.0));
  cmd->callback([o, &common] { sweep(*o, common); });
}

}  // namespace pdk::cli
