// `pdk eval --dataset DIR (--archive A | --plugin NAME) [--params JSON] [--csv F] [--json F]`:
// runs a localization plugin over a BOP-layout dataset (as `pdk dataset` writes it) and prints
// the paper's Table 3 per frame (detectable parts, TP, FP, FN, precision, recall, time) and
// totals. A pose is correct when its MSSD is below 0.2 x the part diameter, over the part's
// symmetries (app/cli/evaluation/evaluation.hpp).

#include <iostream>

#include "app/cli/cli_common.hpp"
#include "app/cli/evaluation/evaluation.hpp"
#include "app/cli/evaluation/localizer_factory.hpp"
#include "app/cli/progress.hpp"
#include "engine/archive/archive.hpp"
#include "engine/io/atomic_file.hpp"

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
  if (o.archive.empty() && o.plugin.empty())
    throw CommandError{{ErrorCode::InvalidInput,
                        "give --archive (its cell and localization) or --plugin NAME"}};
  auto dataset = orThrow(evaluation::openBopDataset(o.dataset, o.split));
  auto registry = loadPlugins(common);

  std::optional<archive::LoadedArchive> loaded;
  cell::Cell cell;
  ServiceContext context;
  std::string plugin = o.plugin;
  nlohmann::json params = orThrow(evaluation::parseParams(o.params));
  if (!o.archive.empty()) {
    loaded = orThrow(archive::openArchive(o.archive));
    cell = loaded->cell;
    context.dataDir = loaded->dataDir;
    const auto it = loaded->pipeline.services.find(ServiceType::Localization);
    if (plugin.empty()) {
      if (it == loaded->pipeline.services.end())
        throw CommandError{{ErrorCode::InvalidInput,
                            "the archive's pipeline has no localization service: pass --plugin"}};
      plugin = it->second.plugin;
      if (o.params.empty()) params = it->second.params;
    }
  } else {
    cell = evaluation::datasetCell(dataset);
    context.dataDir = dataset.dir;
  }
  context.cell = &cell;
  context.log = [&common](LogLevel level, const std::string& line) {
    if (!common.quiet && level >= LogLevel::Warning) std::cerr << "pdk: " << line << "\n";
  };
  auto localizer = orThrow(evaluation::createLocalizer(*registry, plugin, params, context));

  evaluation::EvalOptions options;
  options.minVisibleFraction = o.minVisible;
  options.mssdFactor = o.mssdFactor;
  options.maxFrames = o.frames;
  const std::size_t total =
      o.frames > 0 ? std::min(o.frames, dataset.images.size()) : dataset.images.size();
  Progress progress("frames", total, !common.quiet);
  options.progress = [&progress](std::size_t done, std::size_t) { progress.update(done); };
  std::stop_source stop;
  auto report = evaluation::evaluate(*localizer, dataset, options, stop.get_token(), plugin);
  progress.finish();
  localizer->disconnect();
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
