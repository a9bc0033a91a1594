// `pdk pack DIR -o FILE.pdk`: a pipeline folder into an archive, with a generated manifest.

#include <iostream>

#include "app/cli/cli_common.hpp"
#include "engine/archive/archive.hpp"

namespace pdk::cli {

void addPackCommand(CLI::App& app, CommonOptions& options) {
  auto* cmd = app.add_subcommand(
      "pack", "Pack a pipeline folder (cell.json, pipeline.json, models/, frames/) into a .pdk");
  auto dir = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto anyVersion = std::make_shared<bool>(false);
  auto pipeline = std::make_shared<std::string>();
  cmd->add_option("DIR", *dir, "The pipeline folder")->required();
  cmd->add_option("--pipeline", *pipeline,
                  "Pack this pipeline.json instead of the folder's own (one cell, several pipelines)");
  cmd->add_option("-o,--output", *output, "The archive to write (replaced atomically)")->required();
  cmd->add_flag("--any-version", *anyVersion,
                "Require any version of each plugin instead of the loaded plugins' versions");
  cmd->callback([&options, dir, output, anyVersion, pipeline] {
    std::shared_ptr<plugin::Registry> registry;
    if (!*anyVersion) registry = loadPlugins(options);
    auto status = archive::packDirectory(*dir, *output, registry.get(), {}, *pipeline);
    if (!status && !*anyVersion &&
        status.error().message.find("is not a loaded implementation") != std::string::npos)
      status.error().message += " (pdk pack --any-version)";
    orThrow(std::move(status));
    if (!options.quiet) std::cout << "packed: " << *dir << " -> " << *output << "\n";
  });
}

}  // namespace pdk::cli
