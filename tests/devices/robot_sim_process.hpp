#pragma once
// Test fixture: starts `pdk robot-sim` on 127.0.0.1 with a free port as a child process, waits
// until it prints the port it listens on, and stops it (SIGTERM, then SIGKILL) at the end.

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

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
    int out[2];
    if (::pipe(out) != 0) {
      problem = "pipe failed";
      return nullptr;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(out[1]);
    if (spawned != 0) {
      ::close(out[0]);
      problem = std::string("cannot start ") + PDK_CLI;
      return nullptr;
    }
    auto sim = std::unique_ptr<RobotSim>(new RobotSim(pid));
    // "robot-sim listening on 127.0.0.1:PORT", within 20 s (plugins and robot model load).
    std::string line;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (line.find('\n') == std::string::npos && std::chrono::steady_clock::now() < deadline) {
      pollfd p{out[0], POLLIN, 0};
      if (::poll(&p, 1, 200) <= 0) continue;
      char buffer[256];
      const auto n = ::read(out[0], buffer, sizeof buffer);
      if (n <= 0) break;
      line.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(out[0]);  // later lines go nowhere; robot-sim logs to stderr
    const auto colon = line.rfind(':');
    if ((line.find("listening on") == std::string::npos &&
         line.find("connecting to") == std::string::npos) ||
        colon == std::string::npos) {
      problem = "pdk robot-sim did not start (its output: '" + line + "')";
      return nullptr;
    }
    sim->port_ = std::stoi(line.substr(colon + 1));
    return sim;
  }

  ~RobotSim() {
    if (pid_ < 0) return;
    ::kill(pid_, SIGTERM);
    for (int i = 0; i < 60; ++i) {
      if (::waitpid(pid_, nullptr, WNOHANG) == pid_) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }

  int port() const { return port_; }

  /// Kills the simulator at once (SIGKILL: a controller that loses power or a pulled cable, no
  /// goodbye on the link) and waits for it to end.
  void killNow() {
    if (pid_ < 0) return;
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  explicit RobotSim(pid_t pid) : pid_(pid) {}
  pid_t pid_;
  int port_ = 0;
};

}  // namespace pdk::test_devices
