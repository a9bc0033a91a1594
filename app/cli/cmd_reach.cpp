// `pdk reach ARCHIVE`: the reachability study (the paper's use case 3). Grasp poses sampled in
// the bin are planned home -> pick -> drop for several cell variants; prints the success table,
// writes a box plot of the planning times (PNG) and every sample (CSV)
// (engine/studies/reach_study.hpp runs the study).

#include <iostream>
#include <numbers>

#include "app/cli/cli_common.hpp"
#include "app/cli/progress.hpp"
#include "engine/archive/archive.hpp"
#include "engine/core/text.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/studies/box_plot.hpp"
#include "engine/studies/reach_request.hpp"

namespace pdk::cli {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct ReachOptions {
  std::string archive;
  std::size_t samples = 1000;
  std::uint64_t seed = 1;
  std::string planner;        ///< empty: the pipeline's planner
  std::string plannerParams;  ///< JSON object; empty: the pipeline's (same planner) or defaults
  std::string scenarios;      ///< JSON file; empty: the four default variants
  double toolAngleDeg = 45;
  std::optional<double> ceilingHeight;
  double maxTiltDeg = 30;
  double fill = 0.5;
  int budgetMs = 1000;
  unsigned threads = 2;
  std::string csv = "reach.csv";
  std::string plot = "reach.png";
};

nlohmann::json parseJson(const std::string& text, const std::string& what) {
  try {
    return nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw CommandError{{ErrorCode::FormatError, what + " is not valid JSON: " + e.what()}};
  }
}

void runReach(const ReachOptions& o, const CommonOptions& common) {
  namespace reach = studies::reach;
  auto registry = loadPlugins(common);
  auto loaded = orThrow(archive::openArchive(o.archive));
  std::optional<nlohmann::json> plannerParams;
  if (!o.plannerParams.empty()) plannerParams = parseJson(o.plannerParams, "--planner-params");
  const auto planner =
      orThrow(reach::choosePlanner(*registry, loaded.pipeline, o.planner, plannerParams));
  const auto scenarios =
      o.scenarios.empty()
          ? reach::defaultScenarios(loaded.cell, o.toolAngleDeg * kDeg, o.ceilingHeight)
          : orThrow(reach::readScenarios(o.scenarios));

  reach::StudyOptions study;
  study.samples = o.samples;
  study.seed = o.seed;
  study.maxTilt = o.maxTiltDeg * kDeg;
  study.fillHeight = o.fill;
  study.budget = std::chrono::milliseconds(o.budgetMs);
  study.threads = o.threads;
  if (!common.quiet)
    std::cout << "reach study of cell '" << loaded.cell.name << "': " << o.samples
              << " grasp poses x " << scenarios.size() << " variants, planner " << planner.name
              << ", seed " << o.seed << ", " << o.threads << " threads\n";
  Progress progress("plans", o.samples * scenarios.size(), !common.quiet);
  auto result =
      orThrow(reach::runStudy(loaded.cell, loaded.dataDir, scenarios, study, planner.factory,
                              [&](std::size_t done, std::size_t) { progress.update(done); }));
  progress.finish();
  result.planner = planner.name;

  std::cout << reach::formatTable(result);
  if (!common.quiet)
    std::cout << formatText("%zu plans in %.1f s\n", o.samples * scenarios.size(),
                            result.wallSeconds);
  if (!o.csv.empty()) {
    orThrow(io::writeTextAtomic(o.csv, reach::toCsv(result)));
    if (!common.quiet) std::cout << "samples: " << o.csv << "\n";
  }
  if (!o.plot.empty()) {
    std::vector<reach::BoxSeries> series;
    for (const auto& s : result.scenarios) {
      reach::BoxSeries b{s.scenario.name, s.successTimes()};
      for (auto& v : b.values) v *= 1e3;
      series.push_back(std::move(b));
    }
    orThrow(reach::writeBoxPlot(
        o.plot, series, "Planning time of successful home-pick-drop plans (" + planner.name + ")",
        "planning time [ms]"));
    if (!common.quiet) std::cout << "plot: " << o.plot << "\n";
  }
}

}  // namespace

void addReachCommand(CLI::App& app, CommonOptions& common) {
  auto* cmd = app.add_subcommand(
      "reach",
      "Reachability study: plan home -> pick -> drop for grasp poses sampled in the bin, "
      "for robot on floor or ceiling x straight or angled tool");
  auto o = std::make_shared<ReachOptions>();
  cmd->add_option("archive", o->archive, "Pipeline archive (.pdk)")->required();
  cmd->add_option("-n,--samples", o->samples, "Grasp poses per variant")
      ->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", o->seed, "Seed of the sampled poses and the planners");
  cmd->add_option("--planner", o->planner,
                  "PathPlanning implementation (default: the pipeline's planner)");
  cmd->add_option("--planner-params", o->plannerParams, "Planner parameters as a JSON object");
  cmd->add_option("--scenarios", o->scenarios,
                  "JSON file of cell variants {\"scenarios\": [{\"name\", \"mounting\", "
                  "\"base_pose\", \"tool_angle_deg\", \"home_joints\", \"drop_joints\"}]}");
  cmd->add_option("--tool-angle", o->toolAngleDeg, "Angle of the angled tool variant, deg")
      ->check(CLI::Range(0.0, 90.0));
  cmd->add_option("--ceiling-height", o->ceilingHeight,
                  "Height of the ceiling-mounted base, m (default: 1.2 m above the bin's rim)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-tilt", o->maxTiltDeg, "Largest approach tilt from the vertical, deg")
      ->check(CLI::Range(0.0, 90.0));
  cmd->add_option("--fill", o->fill, "Sampled height as a fraction of the bin's inner height")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--budget-ms", o->budgetMs, "Planning time budget per motion, ms")
      ->check(CLI::Range(1, 600000));
  cmd->add_option("-j,--threads", o->threads, "Worker threads, one planner each")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--csv", o->csv, "Write every sample to this CSV file (empty: none)");
  cmd->add_option("--plot", o->plot, "Write the planning-time box plot to this PNG (empty: none)");
  cmd->callback([o, &common] { runReach(*o, common); });
}

}  // namespace pdk::cli
