#pragma once
// Aravis's fake GigE Vision camera (arv-fake-gv-camera-0.8 of aravis-tools) as a test device:
// started on 127.0.0.1 with a serial and a packet loss ratio, waited for until discovery finds
// it, paused, resumed, killed and restarted. Only one can listen on 127.0.0.1 at a time: the
// tests that use it hold one ctest resource lock, and a lock file against test runs of other
// build folders on the same machine.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "plugins/capture_genicam/aravis_camera.hpp"

extern char** environ;

namespace pdk::capture_genicam::test {

/// Holds /tmp/pdk-arv-fake-gv-camera.lock while it lives: one fake camera on this machine.
class MachineLock {
 public:
  /// Waits up to `patience` for the lock; `held()` says whether it came.
  explicit MachineLock(std::chrono::seconds patience) {
    fd_ = ::open("/tmp/pdk-arv-fake-gv-camera.lock", O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    const auto giveUp = std::chrono::steady_clock::now() + patience;
    while (fd_ >= 0 && !held_) {
      held_ = ::flock(fd_, LOCK_EX | LOCK_NB) == 0;
      if (held_ || std::chrono::steady_clock::now() > giveUp) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  ~MachineLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  MachineLock(const MachineLock&) = delete;
  MachineLock& operator=(const MachineLock&) = delete;
  bool held() const { return held_; }

 private:
  int fd_ = -1;
  bool held_ = false;
};

class FakeCamera {
 public:
  explicit FakeCamera(std::string serial) : serial_(std::move(serial)) {}
  ~FakeCamera() { kill(); }
  FakeCamera(const FakeCamera&) = delete;
  FakeCamera& operator=(const FakeCamera&) = delete;

  const std::string& serial() const { return serial_; }
  static const char* address() { return "127.0.0.1"; }

  /// Starts the camera, serving `genicamFile` instead of its own description when given,
  /// dropping `lossPerThousand` of every 1000 stream packets, and waits until
  /// discovery finds it; a test failure (and false) when it does not within 10 s.
  bool start(int lossPerThousand = 0, const std::string& genicamFile = "") {
    kill();
    lossPerThousand_ = lossPerThousand;
    genicamFile_ = genicamFile;
    const std::string program = PDK_ARV_FAKE_GV_CAMERA;
    if (program.empty() || program.find("NOTFOUND") != std::string::npos) {
      ADD_FAILURE() << "arv-fake-gv-camera-0.8 was not found when the tests were configured; "
                       "install aravis-tools (scripts/install-deps.sh) and configure again";
      return false;
    }
    std::vector<std::string> args{program, "-i", address(), "-s", serial_};
    if (lossPerThousand > 0) {
      args.push_back("-r");
      args.push_back(std::to_string(lossPerThousand));
    }
    if (!genicamFile.empty()) {
      args.push_back("-g");
      args.push_back(genicamFile);
    }
    std::vector<char*> argv;
    for (auto& arg : args) argv.push_back(arg.data());
    argv.push_back(nullptr);
    // Its console output is of no use to the tests.
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    const int error = posix_spawn(&pid_, program.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) {
      pid_ = -1;
      ADD_FAILURE() << "cannot start " << program << ": " << std::strerror(error);
      return false;
    }
    const auto giveUp = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (std::chrono::steady_clock::now() < giveUp) {
      for (const auto& device : discoverCameras())
        if (device.serial == serial_) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ADD_FAILURE() << "the fake camera " << serial_ << " did not answer discovery within 10 s";
    return false;
  }

  /// Puts the camera back to running without packet loss, after a test paused, killed or
  /// degraded it.
  void restoreNormal() {
    resume();
    if (pid_ <= 0 || lossPerThousand_ != 0 || !genicamFile_.empty()) start(0);
  }

  /// Kills the camera at once (as a power cut would) and waits for it to end.
  void kill() {
    if (pid_ <= 0) return;
    resume();
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

  /// Freezes the camera: it answers nothing and streams nothing until resume().
  void pause() {
    if (pid_ > 0) ::kill(pid_, SIGSTOP);
  }
  void resume() {
    if (pid_ > 0) ::kill(pid_, SIGCONT);
  }

 private:
  std::string serial_;
  pid_t pid_ = -1;
  int lossPerThousand_ = 0;
  std::string genicamFile_;
};

}  // namespace pdk::capture_genicam::test
