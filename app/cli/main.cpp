// `pdk`: the headless PickingDK tool. Every sub-command lives in its own cmd_*.cpp file.

#include <iostream>

#include "app/cli/cli_common.hpp"
#include "engine/core/heap.hpp"
#include "engine/version.hpp"

int main(int argc, char** argv) {
  using namespace pdk::cli;
  pdk::keepLargeAllocationsInHeap();  // frames allocate tens of MB each (engine/core/heap.hpp)
  CLI::App app{"PickingDK " PDK_VERSION_STRING ": bin-picking pipelines, headless", "pdk"};
  app.require_subcommand(1);
  app.fallthrough();  // global options such as --plugin-dir may also follow the sub-command
  app.set_version_flag("--version", PDK_VERSION_STRING);
  CommonOptions options;
  app.add_option("--plugin-dir", options.pluginDirs,
                 "Load plugins from this folder instead of the default ones (repeatable)");
  app.add_flag("-q,--quiet", options.quiet, "Print only results and errors");

  for (CommandAdder add : {&addPluginsCommand, &addValidateCommand, &addPackCommand,
                           &addUnpackCommand, &addRunCommand, &addDatasetCommand, &addEvalCommand,
                           &addLocalizeCommand, &addReachCommand, &addSweepCommand,
                           &addRobotSimCommand})
    add(app, options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const CommandError& e) {
    printError(e.error);
    return 1;
  } catch (const std::exception& e) {
    printError({pdk::ErrorCode::Internal, e.what()});
    return 1;
  }
  return 0;
}
