#pragma once
// Test fixture: starts `pdk robot-sim` on 127.0.0.1 with a free port as a child process, waits
// until it prints the port it listens on, and stops it (SIGTERM, then SIGKILL) at the end.

#include <memory>
#include <string>
#include <vector>

#include "tests/devices/child_process.hpp"

namespace pdk::test_devices {

class RobotSim {
 public:
  /// The running simulator for the cell at `cell`, with `extra` options (fault injection), or
  /// null with `problem` saying why it did not start.
  static std::unique_ptr<RobotSim> start(const std::string& cell,
                                         const std::vector<std::string>& extra,
                                         std::string& problem) {
    std::vector<std::string> args = {PDK_CLI, "robot-sim", "--plugin-dir", PDK_BUILD_PLUGIN_DIR,
                                      "--cell", cell, "--host", "127.0.0.1", "--port", "0"};
    // "listening on" (a port of its own) or "connecting to" (--connect-to HOST:PORT).
    args.insert(args.end(), extra.begin(), extra.end());
    auto sim = std::unique_ptr<RobotSim>(new RobotSim);
    // "robot-sim listening on 127.0.0.1:PORT", within 20 s (plugins and robot model load); it
    // logs to stderr.
    std::string line;
    if (!sim->process_.start(std::move(args), std::chrono::seconds(20), line, problem))
      return nullptr;
    sim->port_ = ChildProcess::portOf(line);
    if ((line.find("listening on") == std::string::npos &&
         line.find("connecting to") == std::string::npos) ||
        sim->port_ == 0) {
      problem = "pdk robot-sim did not start (its output: '" + line + "')";
      return nullptr;
    }
    return sim;
  }

  int port() const { return port_; }

  /// Kills the simulator at once (SIGKILL: a controller that loses power or a pulled cable, no
  /// goodbye on the link) and waits for it to end.
  void killNow() { process_.killNow(); }

 private:
  RobotSim() = default;
  ChildProcess process_;
  int port_ = 0;
};

}  // namespace pdk::test_devices
