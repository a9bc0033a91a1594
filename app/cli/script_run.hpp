#pragma once
// `pdk run` of an archive that holds a pipeline script (pipeline.py): the script runs in its own
// Python process (/usr/bin/python3 with the pickingdk module on its path), once trusted.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pdk::cli {

/// What the script's process is told.
struct ScriptRun {
  std::filesystem::path archive;
  std::string trustedSha256;  ///< already checked against the archive's manifest
  int cycles = 0;             ///< passed to the script's run(cell, cycles); 0: until it ends
  std::optional<std::uint64_t> seed;
  std::vector<std::string> pluginDirs;  ///< --plugin-dir, as PDK_PLUGIN_PATH
  bool verbose = false;
};

/// Runs the script in a Python process and waits for it; its exit status (128 + signal when a
/// signal ended it). Ctrl-C reaches the script, which halts robot and tool and ends.
/// CommandError when no Python process can be started.
int runPipelineScript(const ScriptRun& run);

}  // namespace pdk::cli
