#include "app/cli/sweep_table.hpp"

#include <cmath>

#include "engine/core/text.hpp"

namespace pdk::cli {

Result<std::vector<double>> sweepValues(double from, double to, double step,
                                        std::size_t maxValues) {
  if (!std::isfinite(from) || !std::isfinite(to) || !std::isfinite(step))
    return fail(ErrorCode::InvalidParameter, "--from, --to and --step must be finite numbers");
  if (!(step > 0))
    return fail(ErrorCode::InvalidParameter,
                formatText("--step %g must be above 0 (the sweep goes from --from up to --to)", step));
  if (to < from)
    return fail(ErrorCode::InvalidParameter,
                formatText("--to %g is below --from %g; swap them", to, from));
  const double count = std::floor((to - from) / step + 1e-6) + 1;
  if (count > double(maxValues))
    return fail(ErrorCode::LimitExceeded,
                formatText("the sweep has %.0f values, more than %zu: use a larger --step", count,
                           maxValues));
  std::vector<double> values;
  for (std::size_t i = 0; i < std::size_t(count); ++i) {
    const double v = from + double(i) * step;  // no accumulated rounding
    values.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  }
  return values;
}

Result<nlohmann::json> sweepParamValue(const params::Descriptor& d, double value) {
  if (d.type == params::Type::Int) {
    if (std::abs(value - std::round(value)) > 1e-9)
      return fail(ErrorCode::InvalidParameter,
                  formatText("'%s' is an integer parameter but the sweep reaches %g; use a whole "
                             "--from and --step",
                             d.key.c_str(), value));
    return nlohmann::json(static_cast<std::int64_t>(std::llround(value)));
  }
  if (d.type == params::Type::Double) return nlohmann::json(value);
  return fail(ErrorCode::InvalidParameter,
              "'" + d.key + "' is a " + std::string(params::toString(d.type)) +
                  " parameter; only int and double parameters can be swept");
}

std::string sweepCsv(const std::string& param, const std::vector<SweepRow>& rows) {
  std::string out = param +
                    ",frames,detectable,tp,fp,fn,recall,precision,mean_seconds,median_seconds\n";
  for (const auto& r : rows)
    out += formatText("%.10g,%d,%d,%d,%d,%d,%.4f,%.4f,%.4f,%.4f\n", r.value, r.frames,
                      r.detectable, r.tp, r.fp, r.fn, r.recall, r.precision, r.meanSeconds,
                      r.medianSeconds);
  return out;
}

}  // namespace pdk::cli
