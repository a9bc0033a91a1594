// `pdk run ARCHIVE [--cycles N] [--report FILE] [--record DIR]`: runs an archive headless.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "app/cli/cli_common.hpp"
#include "app/cli/script_run.hpp"
#include "engine/archive/archive.hpp"
#include "engine/archive/script_trust.hpp"
#include "engine/checks/cell_check.hpp"
#include "engine/io/atomic_file.hpp"
#include "engine/io/run_recorder.hpp"
#include "engine/pipeline/runner.hpp"

namespace pdk::cli {

namespace {

struct RunOptions {
  std::string archive;
  int cycles = 0;
  std::string report;
  std::optional<std::uint64_t> seed;
  std::optional<double> speed;
  bool verbose = false;
  bool noCheck = false;
  std::string record;  ///< --record DIR: frames and events for offline replay
  std::optional<std::string> trustScript;  ///< --trust-script SHA256: run the archive's pipeline.py
};

std::string fixed(double v, int digits = 2) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, v);
  return buffer;
}

void printCycle(const pipeline::CycleReport& r) {
  std::cout << "cycle " << r.cycle << ": " << pipeline::toString(r.outcome);
  if (r.outcome == pipeline::CycleOutcome::Picked) std::cout << " part " << r.pickedObject;
  std::cout << " | cycle time " << fixed(r.cycleSeconds()) << " s (cell clock)"
            << " | compute " << fixed(r.compute.total(), 3) << " s (capture "
            << fixed(r.compute.capture, 3) << ", localization " << fixed(r.compute.localization, 3)
            << ", grasping " << fixed(r.compute.grasping, 3) << ", planning "
            << fixed(r.compute.planning, 3) << ") | " << r.posesFound << " poses";
  if (r.outcome != pipeline::CycleOutcome::Picked && !r.message.empty()) std::cout << " | " << r.message;
  if (r.wrongPick) std::cout << " | WRONG PICK: " << r.truth;
  std::cout << std::endl;  // a line per cycle as it ends, also when piped to a log
}

void printSummary(const pipeline::RunReport& run) {
  const double cycleTime = run.totalCycleSeconds();
  std::cout << "summary: " << run.picks << " picked, " << run.failedCycles << " failed cycles, "
            << run.agitations << " bin shakes, " << run.cycles.size() << " cycles, "
            << (run.binEmpty ? "bin empty" : "bin not empty");
  if (run.unrecognisedCycles > 0) std::cout << ", " << run.unrecognisedCycles << " with parts not recognised";
  // Simulated cells know the truth: what is left in the bin and which picks were wrong.
  if (run.partsLeft)
    std::cout << "\n         truth: " << *run.partsLeft << " part(s) left in the bin, " << run.wrongPicks
              << " wrong pick(s)";
  std::cout << "\n         cell time " << fixed(cycleTime) << " s";
  if (run.picks > 0)
    std::cout << " (" << fixed(cycleTime / run.picks) << " s per pick, "
              << fixed(3600.0 * run.picks / cycleTime, 0) << " picks/h)";
  std::cout << ", compute " << fixed(run.totalComputeSeconds(), 2) << " s\n"
            << "         ended: " << run.endReason << "\n";
}

/// An archive with a pipeline script runs it, once trusted (its own process); 0 when it ran well.
int runScript(const RunOptions& o, const CommonOptions& common,
              const archive::LoadedArchive& loaded) {
  orThrow(archive::checkScriptTrusted(loaded.manifest, o.archive, o.trustScript,
                                      "pass --trust-script "));
  if (!o.report.empty() || !o.record.empty() || o.speed)
    throw CommandError{{ErrorCode::Unsupported,
                        "--report, --record and --speed are for pipeline.json runs; " + o.archive +
                            "'s pipeline.py drives the cell itself"}};
  if (!common.quiet)
    std::cout << "running the pipeline script of " << o.archive << " (pipeline.py, SHA-256 "
              << *archive::scriptSha256(loaded.manifest) << ")\n";
  return runPipelineScript({o.archive, *o.trustScript, o.cycles, o.seed, common.pluginDirs,
                            o.verbose});
}

int run(const RunOptions& o, const CommonOptions& common) {
  // Refuse a report that cannot be written before the run, not after it.
  if (!o.report.empty()) {
    const auto folder = std::filesystem::path(o.report).parent_path();
    if (!folder.empty() && !std::filesystem::is_directory(folder))
      throw CommandError{{ErrorCode::NotFound, "the report's folder '" + folder.string() +
                                                   "' does not exist; create it or choose another"}};
  }
  auto registry = loadPlugins(common);
  auto loaded = orThrow(archive::openArchive(o.archive));
  // Mistakes in the cell stop here, named, not cycles later as "the bin is empty".
  if (!o.noCheck) {
    const auto issues = checks::checkCell(loaded.cell, loaded.dataDir);
    if (!issues.empty()) {
      std::string all;
      for (const auto& issue : issues) all += "\n  " + issue.describe();
      throw CommandError{{ErrorCode::InvalidParameter,
                          o.archive + ": the cell has " + std::to_string(issues.size()) +
                              (issues.size() == 1 ? " problem" : " problems") +
                              " a run would stop on (fix them, or run anyway with --no-check):" +
                              all}};
    }
  }
  if (archive::scriptSha256(loaded.manifest) || o.trustScript) return runScript(o, common, loaded);
  auto spec = loaded.pipeline;
  if (o.seed) spec.cycle.seed = *o.seed;
  if (o.speed) spec.cycle.speedOverride = *o.speed;

  pipeline::PipelineRunner runner(registry);
  runner.addObserver([&](const pipeline::Event& e) {
    if (e.type == pipeline::EventType::Fault) std::cout << "  fault: " << e.message << "\n";
    else if (e.type == pipeline::EventType::Log &&
             (o.verbose || e.message.starts_with("warning: ") || e.message.starts_with("error: ")))
      std::cout << "  " << e.message << "\n";  // warnings carry the cause of an empty answer
  });
  std::shared_ptr<io::RunRecorder> recorder;
  if (!o.record.empty()) {
    recorder = orThrow(io::RunRecorder::open(o.record));
    runner.addObserver(recorder->observer());
  }
  orThrow(runner.load(loaded.cell, spec, loaded.dataDir));
  orThrow(runner.connect());
  if (!common.quiet)
    std::cout << "running '" << spec.name << "' in cell '" << loaded.cell.name << "' (seed "
              << spec.cycle.seed << ", " << (o.cycles == 0 ? std::string("until the bin is empty")
                                                           : std::to_string(o.cycles) + " cycles")
              << ")\n";

  const auto report = runner.run(o.cycles, [](const pipeline::CycleReport& c) { printCycle(c); });
  printSummary(report);
  runner.disconnect();
  if (recorder) {
    recorder->flush();
    if (!common.quiet)
      std::cout << "recorded " << recorder->framesRecorded() << " frames and "
                << recorder->eventsRecorded() << " events into " << o.record << "\n";
    if (auto error = recorder->error())
      std::cerr << "pdk: warning: the recording is incomplete: " << error->describe() << "\n";
  }

  if (!o.report.empty()) {
    auto json = pipeline::toJson(report);
    json["archive"] = o.archive;
    json["seed"] = spec.cycle.seed;
    // All or nothing: a reader of the report never sees half a file.
    orThrow(io::writeTextAtomic(o.report, json.dump(2) + "\n"));
  }
  if (runner.state() == pipeline::CycleState::Faulted)
    throw CommandError{{ErrorCode::HardwareFault, "the run faulted: " + report.endReason}};
  return 0;
}

}  // namespace

void addRunCommand(CLI::App& app, CommonOptions& common) {
  auto* cmd = app.add_subcommand("run", "Run a pipeline archive headless");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("archive", o->archive, "Pipeline archive (.pdk)")->required();
  cmd->add_option("--cycles", o->cycles, "Cycles to run; 0 runs until the bin is empty")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--report", o->report, "Write the run's figures as JSON to this file");
  cmd->add_option("--seed", o->seed, "Override the pipeline's seed");
  cmd->add_option("--speed", o->speed, "Override the speed in percent (1..100)")->check(CLI::Range(1.0, 100.0));
  cmd->add_flag("-v,--verbose", o->verbose, "Print the engine's log lines");
  cmd->add_flag("--no-check", o->noCheck,
                "Run without checking the cell first (files, part size, grasp points, reach)");
  cmd->add_option("--record", o->record,
                  "Record every frame (DIR/frames/) and event (DIR/events.jsonl) for offline replay "
                  "with ReplayCapture");
  cmd->add_option("--trust-script", o->trustScript,
                  "Run the archive's pipeline script (pipeline.py), trusting the script of this "
                  "SHA-256 (pdk validate prints it)");
  cmd->callback([o, &common] {
    // A pipeline script's own exit status (it printed why); the archive's folder is gone by now.
    if (const int status = run(*o, common); status != 0) {
      std::cout.flush();
      std::exit(status);
    }
  });
}

}  // namespace pdk::cli
