#include "engine/studies/sweep.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/text.hpp"
#include "engine/studies/evaluation_run.hpp"
#include "engine/studies/localizer_factory.hpp"

namespace pdk::studies {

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

namespace {

/// The evaluation totals of one run at `value`.
SweepRow rowOf(const evaluation::EvalReport& r, double value) {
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

}  // namespace

Result<SweepResult> runSweep(const plugin::Registry& registry, const SweepRequest& request,
                             std::stop_token stop, const std::function<void(const SweepRow&)>& onRow,
                             std::function<void(LogLevel, const std::string&)> log) {
  const auto values = sweepValues(request.from, request.to, request.step);
  if (!values) return std::unexpected(values.error());
  const auto* impl = registry.find(ServiceType::Localization, request.plugin);
  if (!impl) {
    std::string names;
    for (const auto* i : registry.implementations(ServiceType::Localization))
      names += (names.empty() ? "" : ", ") + i->name;
    return fail(ErrorCode::NotFound, "no localization plugin '" + request.plugin +
                                         "' is loaded (loaded: " +
                                         (names.empty() ? "none" : names) + ")");
  }
  const auto descriptor = std::find_if(impl->schema.begin(), impl->schema.end(),
                                       [&](const auto& d) { return d.key == request.param; });
  if (descriptor == impl->schema.end()) {
    std::string keys;
    for (const auto& d : impl->schema)
      if (d.type == params::Type::Int || d.type == params::Type::Double)
        keys += (keys.empty() ? "" : ", ") + d.key;
    return fail(ErrorCode::InvalidParameter, request.plugin + " has no parameter '" +
                                                 request.param + "' (numeric ones: " + keys + ")");
  }
  if (!request.params.is_object())
    return fail(ErrorCode::InvalidParameter,
                "the other parameters must be a JSON object such as {\"sampling_factor\": 30}");
  if (request.params.contains(request.param))
    return fail(ErrorCode::InvalidParameter,
                "--params sets '" + request.param + "', the swept parameter; leave it out");
  // Every value must fit the parameter's type before the first (long) evaluation starts.
  std::vector<nlohmann::json> paramValues;
  for (const double value : *values) {
    auto v = sweepParamValue(*descriptor, value);
    if (!v) return std::unexpected(v.error());
    paramValues.push_back(std::move(*v));
  }

  const auto dataset = io::openBopDataset(request.dataset);
  if (!dataset) return std::unexpected(dataset.error());
  auto setting = evaluation::localizerSetting(request.archive, *dataset);
  if (!setting) return std::unexpected(setting.error());
  ServiceContext context;
  context.cell = &setting->cell;
  context.dataDir = setting->dataDir;
  context.log = std::move(log);

  SweepResult result;
  result.unit = descriptor->unit;
  for (std::size_t i = 0; i < values->size(); ++i) {
    const double value = (*values)[i];
    nlohmann::json params = request.params;
    params[request.param] = paramValues[i];
    auto created = evaluation::createLocalizer(registry, request.plugin, params, context);
    if (!created)
      return fail(created.error().code,
                  formatText("at %s = %g: ", request.param.c_str(), value) +
                      created.error().message);
    auto report = evaluation::evaluate(**created, *dataset, request.options, stop, request.plugin);
    (*created)->disconnect();
    if (!report) return std::unexpected(report.error());
    result.rows.push_back(rowOf(*report, value));
    if (onRow) onRow(result.rows.back());
  }
  return result;
}

}  // namespace pdk::studies
