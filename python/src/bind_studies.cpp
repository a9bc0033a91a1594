// The studies of engine/studies from Python (pickingdk.studies): the same code as `pdk dataset`,
// `eval`, `sweep` and `reach`, returning plain Python data and numpy arrays. The GIL is released
// while they run.

#include <numbers>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "engine/io/bop_reader.hpp"
#include "engine/studies/dataset_render.hpp"
#include "engine/studies/evaluation_run.hpp"
#include "engine/studies/reach_request.hpp"
#include "engine/studies/sweep.hpp"
#include "python/src/convert.hpp"

namespace pdk::python {

namespace {

namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

template <class T>
py::array_t<T> column(const std::vector<T>& values) {
  py::array_t<T> array(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), array.mutable_data());
  return array;
}

std::optional<nlohmann::json> optionalJson(const py::object& o, const std::string& where) {
  if (o.is_none()) return std::nullopt;
  return fromPython(o, where);
}

py::dict dataset(const fs::path& archive, const fs::path& output, int frames, std::int64_t seed,
                 std::optional<int> partsMin, std::optional<int> partsMax,
                 std::optional<double> resolutionScale) {
  studies::DatasetRequest request{archive, output, frames, seed, partsMin, partsMax, resolutionScale};
  const auto plan = unwrap(studies::planDataset(*registry(), request));
  std::stop_source stop;
  const auto summary = unwrap(withoutGil([&] { return studies::renderDataset(*registry(), plan, stop.get_token()); }));
  py::dict d;
  d["scene_dir"] = summary.sceneDir;
  d["objects"] = summary.objects;
  d["capture_params"] = toPython(plan.captureParams);
  d["note"] = plan.captureNote;
  std::vector<int> ids, counts;
  std::vector<std::int64_t> seeds, objects;
  for (const auto& image : summary.images) {
    ids.push_back(image.imageId);
    seeds.push_back(image.seed);
    counts.push_back(image.partCount);
    objects.push_back(static_cast<std::int64_t>(image.objects));
  }
  d["image"] = column(ids);
  d["seed"] = column(seeds);
  d["part_count"] = column(counts);
  d["annotated"] = column(objects);
  return d;
}

py::dict evaluate(const fs::path& datasetDir, const std::string& plugin,
                  const std::optional<fs::path>& archive,
                  const py::object& params, const std::string& split, double mssdFactor,
                  double minVisible, std::size_t frames) {
  studies::evaluation::EvalRequest request;
  request.dataset = datasetDir;
  request.split = split;
  request.archive = archive.value_or(fs::path());
  request.plugin = plugin;
  request.params = optionalJson(params, "params");
  request.options.mssdFactor = mssdFactor;
  request.options.minVisibleFraction = minVisible;
  request.options.maxFrames = frames;
  std::stop_source stop;
  const auto r = unwrap(withoutGil([&] {
    return studies::evaluation::runEvaluation(*registry(), request, stop.get_token());
  }));
  py::dict d;
  d["localizer"] = r.localizer;
  d["diameter"] = r.diameter;
  d["symmetry"] = r.symmetry;
  py::dict totals;
  totals["frames"] = r.frames.size();
  totals["detectable"] = r.detectable();
  totals["tp"] = r.tp();
  totals["fp"] = r.fp();
  totals["fn"] = r.fn();
  totals["ignored"] = r.ignored();
  totals["precision"] = r.precision();
  totals["recall"] = r.recall();
  totals["mean_seconds"] = r.meanSeconds();
  totals["median_seconds"] = r.medianSeconds();
  d["totals"] = totals;
  std::vector<int> image, parts, detectable, tp, fp, fn, ignored;
  std::vector<double> precision, recall, seconds;
  py::list scenes;
  for (const auto& f : r.frames) {
    scenes.append(f.scene);
    image.push_back(f.imageId);
    parts.push_back(f.parts);
    detectable.push_back(f.detectable);
    tp.push_back(f.tp);
    fp.push_back(f.fp);
    fn.push_back(f.fn);
    ignored.push_back(f.ignored);
    precision.push_back(f.precision());
    recall.push_back(f.recall());
    seconds.push_back(f.seconds);
  }
  py::dict perFrame;
  perFrame["scene"] = scenes;
  perFrame["image"] = column(image);
  perFrame["parts"] = column(parts);
  perFrame["detectable"] = column(detectable);
  perFrame["tp"] = column(tp);
  perFrame["fp"] = column(fp);
  perFrame["fn"] = column(fn);
  perFrame["ignored"] = column(ignored);
  perFrame["precision"] = column(precision);
  perFrame["recall"] = column(recall);
  perFrame["seconds"] = column(seconds);
  d["frames"] = perFrame;
  d["report"] = toPython(studies::evaluation::reportJson(r));
  d["csv"] = studies::evaluation::reportCsv(r);
  return d;
}

py::dict sweep(const fs::path& datasetDir, const std::string& plugin, const std::string& param,
               double from, double to, double step, const py::object& params,
               const std::optional<fs::path>& archive, double mssdFactor, double minVisible,
               std::size_t frames) {
  studies::SweepRequest request;
  request.dataset = datasetDir;
  request.plugin = plugin;
  request.param = param;
  request.from = from;
  request.to = to;
  request.step = step;
  if (!params.is_none()) request.params = fromPython(params, "params");
  request.archive = archive.value_or(fs::path());
  request.options.mssdFactor = mssdFactor;
  request.options.minVisibleFraction = minVisible;
  request.options.maxFrames = frames;
  std::stop_source stop;
  const auto result =
      unwrap(withoutGil([&] { return studies::runSweep(*registry(), request, stop.get_token()); }));
  std::vector<double> value, recall, precision, mean, median;
  std::vector<int> framesColumn, detectable, tp, fp, fn;
  for (const auto& r : result.rows) {
    value.push_back(r.value);
    framesColumn.push_back(r.frames);
    detectable.push_back(r.detectable);
    tp.push_back(r.tp);
    fp.push_back(r.fp);
    fn.push_back(r.fn);
    recall.push_back(r.recall);
    precision.push_back(r.precision);
    mean.push_back(r.meanSeconds);
    median.push_back(r.medianSeconds);
  }
  py::dict d;
  d["param"] = param;
  d["unit"] = result.unit;
  d["value"] = column(value);
  d["frames"] = column(framesColumn);
  d["detectable"] = column(detectable);
  d["tp"] = column(tp);
  d["fp"] = column(fp);
  d["fn"] = column(fn);
  d["recall"] = column(recall);
  d["precision"] = column(precision);
  d["mean_seconds"] = column(mean);
  d["median_seconds"] = column(median);
  d["csv"] = studies::sweepCsv(param, result.rows);
  return d;
}

py::dict reach(const fs::path& archive, std::size_t samples, std::uint64_t seed,
               const std::string& planner, const py::object& plannerParams,
               const std::optional<fs::path>& scenarios, double toolAngleDeg, std::optional<double> ceilingHeight,
               double maxTiltDeg, double fill, int budgetMs, unsigned threads) {
  studies::reach::ReachRequest request;
  request.archive = archive;
  request.planner = planner;
  request.plannerParams = optionalJson(plannerParams, "planner_params");
  request.scenarios = scenarios.value_or(fs::path());
  request.toolAngle = toolAngleDeg * kDeg;
  request.ceilingHeight = ceilingHeight;
  request.study.samples = samples;
  request.study.seed = seed;
  request.study.maxTilt = maxTiltDeg * kDeg;
  request.study.fillHeight = fill;
  request.study.budget = std::chrono::milliseconds(budgetMs);
  request.study.threads = threads;
  const auto result =
      unwrap(withoutGil([&] { return studies::reach::runReach(*registry(), request); }));
  py::dict d;
  d["planner"] = result.planner;
  d["wall_seconds"] = result.wallSeconds;
  py::list list;
  for (const auto& s : result.scenarios) {
    py::dict sd;
    sd["name"] = s.scenario.name;
    sd["setup_error"] = s.setupError ? py::cast(s.setupError->describe()) : py::none();
    py::array_t<double> positions({py::ssize_t(s.samples.size()), py::ssize_t(3)});
    auto p = positions.mutable_unchecked<2>();
    std::vector<double> tilt, planSeconds;
    py::list outcome, stage, message;
    for (std::size_t i = 0; i < s.samples.size(); ++i) {
      const auto& r = s.samples[i];
      for (int k = 0; k < 3; ++k) p(py::ssize_t(i), k) = r.pick.translation()[k];
      tilt.push_back(r.tilt / kDeg);
      planSeconds.push_back(r.planSeconds);
      outcome.append(std::string(studies::reach::toString(r.outcome)));
      stage.append(r.stage);
      message.append(r.message);
    }
    sd["position"] = positions;
    sd["tilt_deg"] = column(tilt);
    sd["plan_seconds"] = column(planSeconds);
    sd["outcome"] = outcome;
    sd["stage"] = stage;
    sd["message"] = message;
    py::dict counts;
    for (const auto o : {studies::reach::Outcome::Success, studies::reach::Outcome::Unreachable,
                         studies::reach::Outcome::Collision, studies::reach::Outcome::PlanningFailed,
                         studies::reach::Outcome::Other})
      counts[py::str(std::string(studies::reach::toString(o)))] = s.count(o);
    sd["counts"] = counts;
    list.append(sd);
  }
  d["scenarios"] = list;
  d["table"] = studies::reach::formatTable(result);
  d["csv"] = studies::reach::toCsv(result);
  return d;
}

}  // namespace

void bindStudies(py::module_& m) {
  auto s = m.def_submodule("studies", "The studies of `pdk dataset`, `eval`, `sweep` and `reach`.");
  s.def("dataset", &dataset, py::arg("archive"), py::arg("output"), py::arg("frames"),
        py::arg("seed") = 1, py::arg("parts_min") = py::none(), py::arg("parts_max") = py::none(),
        py::arg("resolution_scale") = py::none(),
        "Renders `frames` synthetic frames of the archive's cell (VirtualCapture, a fresh pile "
        "each) into a new BOP dataset folder; the same arguments give the same files.");
  s.def("evaluate", &evaluate, py::arg("dataset"), py::arg("plugin") = "",
        py::arg("archive") = py::none(), py::arg("params") = py::none(), py::arg("split") = "test",
        py::arg("mssd_factor") = 0.2, py::arg("min_visible") = 0.5, py::arg("frames") = 0,
        "Evaluates a localization plugin (or the archive's) on a BOP dataset: per-frame "
        "columns as numpy arrays, totals, the full report and its CSV.");
  s.def("sweep", &sweep, py::arg("dataset"), py::arg("plugin"), py::arg("param"),
        py::arg("start"), py::arg("stop"), py::arg("step"), py::arg("params") = py::none(),
        py::arg("archive") = py::none(), py::arg("mssd_factor") = 0.2,
        py::arg("min_visible") = 0.5, py::arg("frames") = 0,
        "Evaluates the plugin once per value of one numeric parameter (start to stop "
        "inclusive); one numpy column per figure, and the CSV.");
  s.def("reach", &reach, py::arg("archive"), py::arg("samples") = 100, py::arg("seed") = 1,
        py::arg("planner") = "", py::arg("planner_params") = py::none(),
        py::arg("scenarios") = py::none(), py::arg("tool_angle_deg") = 45.0,
        py::arg("ceiling_height") = py::none(), py::arg("max_tilt_deg") = 30.0,
        py::arg("fill") = 0.5, py::arg("budget_ms") = 1000, py::arg("threads") = 2,
        "The reachability study: per cell variant the sampled grasp positions (n, 3), tilts, "
        "outcomes and planning times, the success table and the CSV.");
  m.def("load_bop_frame", [](const fs::path& dir, std::size_t index, const std::string& split) {
        const auto dataset = unwrap(io::openBopDataset(dir, split));
        return std::make_shared<Frame>(unwrap(withoutGil([&] { return io::loadBopFrame(dataset, index); })));
      }, py::arg("dataset"), py::arg("index"), py::arg("split") = "test",
      "Frame `index` of a BOP dataset (as pickingdk.studies.dataset writes it), with ground truth.");
}

}  // namespace pdk::python
