#pragma once
// `pdk sweep` results: the values a parameter takes, one row of evaluation totals per value, and
// the CSV they are written as.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/core/error.hpp"
#include "engine/params/schema.hpp"

namespace pdk::cli {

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

}  // namespace pdk::cli
