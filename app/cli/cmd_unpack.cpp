// `pdk unpack FILE.pdk -o DIR`: a validated archive into a folder, nothing written outside it.

#include <iostream>

#include "app/cli/cli_common.hpp"
#include "engine/archive/archive.hpp"

namespace pdk::cli {

void addUnpackCommand(CLI::App& app, CommonOptions& options) {
  auto* cmd = app.add_subcommand("unpack", "Validate a .pdk and unpack it into a folder");
  auto archive = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  cmd->add_option("ARCHIVE", *archive, "The .pdk file")->required();
  cmd->add_option("-o,--output", *output, "The folder to unpack into (empty or new)")->required();
  cmd->add_flag("-f,--force", *force,
                "Replace the contents of a non-empty folder that holds an unpacked pipeline");
  cmd->callback([&options, archive, output, force] {
    orThrow(archive::unpackArchive(*archive, *output, *force));
    if (!options.quiet) std::cout << "unpacked: " << *archive << " -> " << *output << "\n";
  });
}

}  // namespace pdk::cli
