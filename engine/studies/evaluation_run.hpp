#pragma once
// One evaluation as `pdk eval` runs it: a localization plugin, the cell it works in (an archive's,
// or the dataset's model alone), over a BOP dataset. The CLI, the Python module and the GUIs call
// this; evaluation.hpp holds the scoring itself.

#include <filesystem>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/cell/cell.hpp"
#include "engine/io/bop_reader.hpp"
#include "engine/pipeline/pipeline_spec.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/studies/evaluation.hpp"

namespace pdk::studies::evaluation {

/// A cell for localizers when no archive is given: the dataset's model (mm) and symmetry, and
/// no bin (inner size 0: localizers do not crop).
cell::Cell datasetCell(const io::BopDataset& dataset);

/// Where a localizer runs: the cell it is given and the folder its files are read from. Holds the
/// unpacked archive (when there is one) for as long as it lives.
struct LocalizerSetting {
  cell::Cell cell;
  std::filesystem::path dataDir;
  std::optional<pipeline::ServiceBinding> archiveLocalization;  ///< the archive's, if any
  std::shared_ptr<void> archiveFolder;                          ///< keeps dataDir alive
};

/// The archive's cell (bin = region of interest, part) and localization when `archive` is not
/// empty, else datasetCell(dataset) read from the dataset's folder.
Result<LocalizerSetting> localizerSetting(const std::filesystem::path& archive,
                                          const io::BopDataset& dataset);

/// What to evaluate.
struct EvalRequest {
  std::filesystem::path dataset;  ///< BOP dataset folder
  std::string split = "test";
  std::filesystem::path archive;  ///< empty: the dataset's model, no bin
  std::string plugin;             ///< empty: the archive's localization
  /// The plugin's parameters. None: the archive's when its localization is taken, else the
  /// schema's defaults.
  std::optional<nlohmann::json> params;
  EvalOptions options;
};

/// Runs the request: opens the dataset, creates and configures the localizer (parameters checked
/// against its schema), evaluates it and disconnects it. `log` receives the localizer's lines.
Result<EvalReport> runEvaluation(
    const plugin::Registry& registry, const EvalRequest& request, std::stop_token stop,
    std::function<void(LogLevel, const std::string&)> log = {});

}  // namespace pdk::studies::evaluation
