// `pdk sweep --dataset DIR --plugin NAME --param KEY --from A --to B --step S [--params JSON]
//  [--archive A] --csv F [--plot F.png]`: the paper's use case 4. Runs a localization plugin over
// a BOP dataset once per value of one parameter and writes detection rate (recall), precision
// and time per frame for each value as CSV, and as a PNG chart.

#include <algorithm>
#include <iostream>
#include <optional>

#include "app/cli/cli_common.hpp"
#include "app/cli/evaluation/bop_dataset.hpp"
#include "app/cli/evaluation/evaluation.hpp"
#include "app/cli/evaluation/localizer_factory.hpp"
#include "app/cli/sweep_plot.hpp"
#include "app/cli/sweep_table.hpp"
#include "engine/archive/archive.hpp"
#include "engine/core/text.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/params/schema.hpp"
#include "engine/services/localization.hpp"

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

/// One evaluation of the plugin with `params` (the swept one at `value`).
SweepRow runOnce(const plugin::Registry& registry, const SweepOptions& o,
                 const evaluation::BopDataset& dataset, const ServiceContext& context,
                 const nlohmann::json& params, double value) {
  auto created = evaluation::createLocalizer(registry, o.plugin, params, context);
  if (!created)
    throw CommandError{{created.error().code, formatText("at %s = %g: ", o.param.c_str(), value) +
                                                  created.error().message}};
  Localization& localizer = **created;
  std::stop_source stop;
  evaluation::EvalOptions eval;
  eval.mssdFactor = o.mssdFactor;
  eval.minVisibleFraction = o.minVisible;
  eval.maxFrames = o.maxFrames;
  auto report = evaluation::evaluate(localizer, dataset, eval, stop.get_token(), o.plugin);
  localizer.disconnect();
  const auto r = orThrow(std::move(report));
  SweepRow row;
  row.value = value;
  row.frames = static_cast<int>(r.frames.size());
  row.detectable = r.detectable();
  row.tp = r.tp();
  row.fp = r.fp();
  row.fn = r.fn();
  row.recall = r.recall();
  row.precision = r.precision();
  row.meanSeconds = r.meanSeconds();
  row.medianSeconds = r.medianSeconds();
  return row;
}

void sweep(const SweepOptions& o, const CommonOptions& common) {
  const auto values = orThrow(sweepValues(o.from, o.to, o.step));
  auto registry = loadPlugins(common);
  const auto* impl = registry->find(ServiceType::Localization, o.plugin);
  if (!impl) {
    std::string names;
    for (const auto* i : registry->implementations(ServiceType::Localization))
      names += (names.empty() ? "" : ", ") + i->name;
    throw CommandError{{ErrorCode::NotFound, "no localization plugin '" + o.plugin +
                                                 "' is loaded (loaded: " +
                                                 (names.empty() ? "none" : names) + ")"}};
  }
  const auto descriptor = std::find_if(impl->schema.begin(), impl->schema.end(),
                                       [&](const auto& d) { return d.key == o.param; });
  if (descriptor == impl->schema.end()) {
    std::string keys;
    for (const auto& d : impl->schema)
      if (d.type == params::Type::Int || d.type == params::Type::Double)
        keys += (keys.empty() ? "" : ", ") + d.key;
    throw CommandError{{ErrorCode::InvalidParameter,
                        o.plugin + " has no parameter '" + o.param + "' (numeric ones: " + keys + ")"}};
  }
  const nlohmann::json base = orThrow(evaluation::parseParams(o.params));
  if (base.contains(o.param))
    throw CommandError{{ErrorCode::InvalidParameter,
                        "--params sets '" + o.param + "', the swept parameter; leave it out"}};

  const auto dataset = orThrow(evaluation::openBopDataset(o.dataset));
  // The cell: the archive's (bin for the region of interest, part) or the dataset's model alone.
  std::optional<archive::LoadedArchive> loaded;
  cell::Cell cell;
  ServiceContext context;
  if (o.archive) {
    loaded = orThrow(archive::openArchive(*o.archive));
    cell = loaded->cell;
    context.dataDir = loaded->dataDir;
  } else {
    cell = evaluation::datasetCell(dataset);
    context.dataDir = dataset.dir;
  }
  context.cell = &cell;
  context.log = [](LogLevel level, const std::string& line) {
    if (level >= LogLevel::Warning) std::cerr << "pdk: " << line << "\n";
  };

  std::vector<SweepRow> rows;
  for (const double value : values) {
    nlohmann::json params = base;
    params[o.param] = orThrow(sweepParamValue(*descriptor, value));
    rows.push_back(runOnce(*registry, o, dataset, context, params, value));
    const auto& r = rows.back();
    if (!common.quiet)
      std::cerr << formatText("%s = %g: recall %.1f %% (%d/%d), precision %.1f %% (%d FP), "
                              "mean %.3f s, median %.3f s per frame\n",
                              o.param.c_str(), value, 100 * r.recall, r.tp, r.detectable,
                              100 * r.precision, r.fp, r.meanSeconds, r.medianSeconds);
  }
  orThrow(io::writeTextAtomic(o.csv, sweepCsv(o.param, rows)));
  if (o.plot) {
    SweepPlotLabels labels;
    labels.title = o.plugin + " on " + std::filesystem::path(o.dataset).filename().string() +
                   formatText(" (%d frames)", rows.front().frames);
    labels.xLabel = o.param + (descriptor->unit.empty() ? "" : " (" + descriptor->unit + ")");
    orThrow(writeSweepPlot(*o.plot, rows, labels));
  }
  if (!common.quiet)
    std::cout << "wrote " << rows.size() << " values to " << o.csv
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
