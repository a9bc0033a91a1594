#pragma once
// A parameter sweep (`pdk sweep`, the paper's use case 4): a localization plugin evaluated over
// a BOP dataset once per value of one numeric parameter; the values, one row of evaluation totals
// per value, and the CSV they are written as.

#include <filesystem>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"
#include "engine/params/schema.hpp"
#include "engine/plugin/registry.hpp"
#include "engine/studies/evaluation.hpp"

namespace pdk::studies {

/// Totals of one evaluation run at one parameter value.
struct SweepRow {
  double value = 0;
  int frames = 0;
  int detectable = 0;
  int tp = 0, fp = 0, fn = 0;
  double recall = 0;     ///< detection rate: tp / detectable
  double precision = 0;  ///< tp / (tp + fp); 1 when nothing was reported
  double meanSeconds = 0, medianSeconds = 0;
};

/// from, from + step, ... up to `to` (inclusive within a millionth of a step). InvalidParameter
/// for a step that is not > 0, a range that runs backwards or more than `maxValues` values.
Result<std::vector<double>> sweepValues(double from, double to, double step,
                                        std::size_t maxValues = 1000);

/// `value` as the JSON the parameter `descriptor` takes: an integer for Int parameters
/// (InvalidParameter when the value is not whole), a number for Double ones; other types
/// cannot be swept (InvalidParameter naming the type).
Result<nlohmann::json> sweepParamValue(const params::Descriptor& descriptor, double value);

/// The rows as CSV: a header (the parameter's key first), then one row per value.
std::string sweepCsv(const std::string& param, const std::vector<SweepRow>& rows);

/// What to sweep.
struct SweepRequest {
  std::filesystem::path dataset;  ///< BOP dataset folder
  std::string plugin;             ///< Localization implementation
  std::string param;              ///< numeric key of its schema
  double from = 0, to = 0, step = 1;
  nlohmann::json params = nlohmann::json::object();  ///< the other parameters
  std::filesystem::path archive;  ///< its cell for the localizer; empty: the dataset's model
  evaluation::EvalOptions options;
};

/// The rows of a sweep, and the unit of the swept parameter (from its schema).
struct SweepResult {
  std::vector<SweepRow> rows;
  std::string unit;
  int frames() const { return rows.empty() ? 0 : rows.front().frames; }
};

/// Runs the request: checks the plugin, the parameter and the values first, then evaluates the
/// plugin once per value (a fresh instance each). `onRow` is called after each value.
Result<SweepResult> runSweep(const plugin::Registry& registry, const SweepRequest& request,
                             std::stop_token stop,
                             const std::function<void(const SweepRow&)>& onRow = {},
                             std::function<void(LogLevel, const std::string&)> log = {});

}  // namespace pdk::studies
