#pragma once
// What every `pdk` sub-command shares: plugin loading and error reporting.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "engine/core/error.hpp"
#include "engine/plugin/registry.hpp"

namespace pdk::cli {

/// Options common to all sub-commands.
struct CommonOptions {
  std::vector<std::string> pluginDirs;  ///< --plugin-dir, searched before the default folders
  bool quiet = false;
};

/// Thrown by a sub-command to end with exit code 1 and a one-line reason.
struct CommandError {
  Error error;
};

/// Loads the plugins from --plugin-dir folders (if given, only those) or else the default
/// folders. Load errors are printed as warnings unless `strict`, where they are fatal.
std::shared_ptr<plugin::Registry> loadPlugins(const CommonOptions& options, bool strict = false);

/// Prints "pdk: <reason>" to stderr.
void printError(const Error& error);

/// Value or CommandError.
template <class T>
T orThrow(Result<T> result) {
  if (!result) throw CommandError{result.error()};
  return std::move(*result);
}
inline void orThrow(Status status) {
  if (!status) throw CommandError{status.error()};
}

/// A sub-command: adds itself to the app; the callback runs when it is chosen.
using CommandAdder = void (*)(CLI::App& app, CommonOptions& options);

void addPluginsCommand(CLI::App& app, CommonOptions& options);
void addValidateCommand(CLI::App& app, CommonOptions& options);
void addPackCommand(CLI::App& app, CommonOptions& options);
void addUnpackCommand(CLI::App& app, CommonOptions& options);
void addRunCommand(CLI::App& app, CommonOptions& options);
void addDatasetCommand(CLI::App& app, CommonOptions& options);
void addEvalCommand(CLI::App& app, CommonOptions& options);
void addLocalizeCommand(CLI::App& app, CommonOptions& options);
void addReachCommand(CLI::App& app, CommonOptions& options);
void addSweepCommand(CLI::App& app, CommonOptions& options);
void addRobotSimCommand(CLI::App& app, CommonOptions& options);

}  // namespace pdk::cli
