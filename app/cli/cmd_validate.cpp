// `pdk validate ARCHIVE`: the whole archive checked (layout, checksums, limits, cell, pipeline),
// then the pipeline checked against the loaded plugins.

#include <iostream>

#include "app/cli/cli_common.hpp"
#include "engine/archive/archive.hpp"
#include "engine/archive/requirements.hpp"
#include "engine/pipeline/validation.hpp"

namespace pdk::cli {

void addValidateCommand(CLI::App& app, CommonOptions& options) {
  auto* cmd = app.add_subcommand("validate", "Check a pipeline archive before it is used");
  auto archive = std::make_shared<std::string>();
  auto archiveOnly = std::make_shared<bool>(false);
  cmd->add_option("ARCHIVE", *archive, "The .pdk file")->required();
  cmd->add_flag("--archive-only", *archiveOnly,
                "Check the archive alone, not its pipeline against the loaded plugins");
  cmd->callback([&options, archive, archiveOnly] {
    const auto loaded = orThrow(archive::openArchive(*archive));
    if (!*archiveOnly) {
      const auto registry = loadPlugins(options);
      auto issues = pipeline::validatePipeline(loaded.pipeline, *registry, loaded.cell);
      const auto manifestIssues =
          archive::checkRequiredPlugins(loaded.manifest, loaded.pipeline, *registry);
      issues.insert(issues.end(), manifestIssues.begin(), manifestIssues.end());
      if (!issues.empty()) {
        std::string all;
        for (const auto& issue : issues) all += (all.empty() ? "" : "; ") + issue.describe();
        throw CommandError{
            {ErrorCode::InvalidParameter, *archive + ": " + std::to_string(issues.size()) +
                                              (issues.size() == 1 ? " problem" : " problems") +
                                              " with the loaded plugins: " + all}};
      }
    }
    std::cout << "ok: " << *archive << " (" << loaded.entryCount << " entries, cell "
              << loaded.cell.name << ", pipeline " << loaded.pipeline.name << ")\n";
  });
}

}  // namespace pdk::cli
