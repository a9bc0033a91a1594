// `pdk eval --dataset DIR (--archive A | --plugin NAME) [--params JSON] [--csv F] [--json F]`:
// runs a localization plugin over a BOP-layout dataset (as `pdk dataset` writes it) and prints
// the paper's Table 3 per frame (detectable parts, TP, FP, FN, precision, recall, time) and
// totals. A pose is correct when its MSSD is below 0.2 x the part diameter, over the part's
// symmetries (engine/studies/evaluation.hpp, which runs the evaluation).

#include <iostream>
#include <optional>

#include "app/cli/cli_common.hpp"
#include "app/cli/progress.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/studies/evaluation_run.hpp"
#include "engine/studies/localizer_factory.hpp"

namespace pdk::cli {

namespace {

struct EvalCommandOptions {
  std::string dataset;
  std::string archive;
  std::string plugin;
  std::string params;
  std::string csv;
  std::string json;
  std::string split = "test";
  double minVisible = 0.5;
  double mssdFactor = 0.2;
  std::size_t frames = 0;
};

void runEval(const EvalCommandOptions& o, const CommonOptions& common) {
  namespace evaluation = studies::evaluation;
  evaluation::EvalRequest request;
  request.dataset = o.dataset;
  request.split = o.split;
  request.archive = o.archive;
  request.plugin = o.plugin;
  if (!o.params.empty()) request.params = orThrow(evaluation::parseParams(o.params));
  request.options.minVisibleFraction = o.minVisible;
  request.options.mssdFactor = o.mssdFactor;
  request.options.maxFrames = o.frames;
  std::optional<Progress> progress;
  request.options.progress = [&](std::size_t done, std::size_t total) {
    if (!progress) progress.emplace("frames", total, !common.quiet);
    progress->update(done);
  };
  auto registry = loadPlugins(common);
  std::stop_source stop;
  auto report = evaluation::runEvaluation(
      *registry, request, stop.get_token(), [&common](LogLevel level, const std::string& line) {
        if (!common.quiet && level >= LogLevel::Warning) std::cerr << "pdk: " << line << "\n";
      });
  if (progress) progress->finish();
  const auto r = orThrow(std::move(report));
  std::cout << evaluation::reportTable(r);
  if (!o.csv.empty()) orThrow(io::writeTextAtomic(o.csv, evaluation::reportCsv(r)));
  if (!o.json.empty())
    orThrow(io::writeTextAtomic(o.json, evaluation::reportJson(r).dump(2) + "\n"));
}

}  // namespace
void addEvalCommand(CLI::App& app, CommonOptions& common) {
  auto* cmd = app.add_subcommand(
      "eval", "Evaluate a localization plugin on a BOP dataset: TP, FP, FN, precision, recall, "
              "time per frame");
  auto o = std::make_shared<EvalCommandOptions>();
  cmd->add_option("--dataset", o->dataset, "BOP dataset folder (from `pdk dataset`)")->required();
  cmd->add_option("--archive", o->archive,
                  "Pipeline archive: its cell (bin = ROI, part) and localization service");
  cmd->add_option("--plugin", o->plugin,
                  "Localization plugin to evaluate (overrides the archive's); without --archive "
                  "the dataset's model is the part and there is no bin");
  cmd->add_option("--params", o->params, "Plugin parameters: JSON object or a JSON file");
  cmd->add_option("--csv", o->csv, "Also write the per-frame table as CSV");
  cmd->add_option("--json", o->json, "Also write the report (with every detection) as JSON");
  cmd->add_option("--split", o->split, "Dataset split folder")->capture_default_str();
  cmd->add_option("--min-visible", o->minVisible,
                  "Parts at least this visible are detectable (fraction)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--mssd-factor", o->mssdFactor,
                  "A pose is correct when MSSD < factor x diameter")
      ->check(CLI::Range(0.001, 10.0))
      ->capture_default_str();
  cmd->add_option("--frames", o->frames, "Evaluate only the first N images (0: all)");
  cmd->callback([o, &common] { runEval(*o, common); });
}

}  // namespace pdk::cli
