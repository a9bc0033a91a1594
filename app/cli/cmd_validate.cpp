// `pdk validate ARCHIVE`: the whole archive checked (layout, checksums, limits, cell, pipeline),
// then the cell against what a run needs (files, part size, grasp points, reach) and the
// pipeline against the loaded plugins.

#include <iostream>

#include "app/cli/cli_common.hpp"
#include "engine/archive/archive.hpp"
#include "engine/archive/requirements.hpp"
#include "engine/archive/script_trust.hpp"
#include "engine/checks/cell_check.hpp"
#include "engine/pipeline/validation.hpp"

namespace pdk::cli {

void addValidateCommand(CLI::App& app, CommonOptions& options) {
  auto* cmd = app.add_subcommand("validate", "Check a pipeline archive before it is used");
  auto archive = std::make_shared<std::string>();
  auto archiveOnly = std::make_shared<bool>(false);
  auto noReach = std::make_shared<bool>(false);
  cmd->add_option("ARCHIVE", *archive, "The .pdk file")->required();
  cmd->add_flag("--archive-only", *archiveOnly,
                "Check the archive's structure alone (layout, checksums, cell.json and "
                "pipeline.json), not its models, reach nor plugins");
  cmd->add_flag("--no-reach", *noReach,
                "Skip the robot checks of home, drop and the bin's floor (IK and collisions)");
  cmd->callback([&options, archive, archiveOnly, noReach] {
    const auto loaded = orThrow(archive::openArchive(*archive));
    if (!*archiveOnly) {
      checks::CellCheckOptions cellOptions;
      cellOptions.checkReach = !*noReach;
      auto issues = checks::checkCell(loaded.cell, loaded.dataDir, cellOptions);
      const auto registry = loadPlugins(options);
      const auto pipelineIssues = pipeline::validatePipeline(loaded.pipeline, *registry, loaded.cell);
      const auto manifestIssues =
          archive::checkRequiredPlugins(loaded.manifest, loaded.pipeline, *registry);
      issues.insert(issues.end(), pipelineIssues.begin(), pipelineIssues.end());
      issues.insert(issues.end(), manifestIssues.begin(), manifestIssues.end());
      if (!issues.empty()) {
        std::string all;
        for (const auto& issue : issues) all += "\n  " + issue.describe();
        throw CommandError{
            {ErrorCode::InvalidParameter,
             *archive + ": " + std::to_string(issues.size()) +
                 (issues.size() == 1 ? " problem" : " problems") + " a run would stop on:" + all}};
      }
    }
    std::cout << "ok: " << *archive << " (" << loaded.entryCount << " entries, cell "
              << loaded.cell.name << ", pipeline " << loaded.pipeline.name << ")\n";
    // Code in an archive is said, whatever else is fine.
    if (const auto sha = archive::scriptSha256(loaded.manifest))
      std::cout << "code: " << *archive << " holds a pipeline script, pipeline.py (SHA-256 "
                << *sha << "); pdk run runs it, not pipeline.json's cycle, and only with "
                << "--trust-script " << *sha << "\n";
  });
}

}  // namespace pdk::cli
