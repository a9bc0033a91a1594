#pragma once
// Test fixtures' child process: a program started with its stdout piped, whose first line (the
// address it listens on) is read within a time limit, and which is stopped at the end (SIGTERM,
// then SIGKILL).

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace pdk::test_devices {

class ChildProcess {
 public:
  ChildProcess() = default;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() { stop(); }

  /// Starts `args` (the program's path first) and reads its first line of output within `wait`
  /// into `firstLine`; later output goes nowhere. False with `problem` when it cannot start.
  bool start(std::vector<std::string> args, std::chrono::seconds wait, std::string& firstLine,
             std::string& problem) {
    int out[2];
    if (::pipe(out) != 0) {
      problem = "pipe failed";
      return false;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int spawned = posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(out[1]);
    if (spawned != 0) {
      ::close(out[0]);
      pid_ = -1;
      problem = "cannot start " + args.front();
      return false;
    }
    firstLine.clear();
    const auto deadline = std::chrono::steady_clock::now() + wait;
    while (firstLine.find('\n') == std::string::npos &&
           std::chrono::steady_clock::now() < deadline) {
      pollfd p{out[0], POLLIN, 0};
      if (::poll(&p, 1, 200) <= 0) continue;
      char buffer[256];
      const auto n = ::read(out[0], buffer, sizeof buffer);
      if (n <= 0) break;
      firstLine.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(out[0]);
    return true;
  }

  /// The port at the end of a "... listening on HOST:PORT" line, or 0.
  static int portOf(const std::string& line) {
    const auto colon = line.rfind(':');
    if (colon == std::string::npos) return 0;
    try {
      return std::stoi(line.substr(colon + 1));
    } catch (const std::exception&) {
      return 0;
    }
  }

  /// SIGTERM, then SIGKILL after `grace`; waits for the end.
  void stop(std::chrono::milliseconds grace = std::chrono::milliseconds(3000)) {
    if (pid_ < 0) return;
    ::kill(pid_, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + grace;
    while (std::chrono::steady_clock::now() < deadline) {
      if (::waitpid(pid_, nullptr, WNOHANG) == pid_) {
        pid_ = -1;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    killNow();
  }

  /// SIGKILL at once (a controller losing power: no goodbye on the link); waits for the end.
  void killNow() {
    if (pid_ < 0) return;
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

 private:
  pid_t pid_ = -1;
};

}  // namespace pdk::test_devices
