#pragma once
// Test fixture: starts tests/devices/plc_emulator.py on 127.0.0.1 with a free port, waits until it
// listens, gives the tests its test-bench registers, and kills it at the end.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <netinet/in.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "plugins/modbus_common/modbus_link.hpp"

extern char** environ;

namespace pdk::test_devices {

/// Test-bench registers of the emulator (holding registers, see docs/devices.md).
enum Rig : int {
  kRigFault = 900,       ///< write a fault code: the PLC faults and stops the axes
  kRigEstop = 901,       ///< 1: e-stop pressed, 0: released
  kRigPartAtTool = 902,  ///< 1: a part lies at the cup or magnet face
  kRigLosePart = 903,    ///< 1: the held part falls off (vacuum lost)
  kRigSupplyFault = 904, ///< 1: air or power supply of the tool lost
  kRigCutLinkMs = 905,   ///< n: the PLC drops every connection and refuses new ones for n ms
};

class PlcEmulator {
 public:
  struct Options {
    std::vector<double> home;  ///< start joints (their count is the number of axes)
    double maxSpeed = 3.0;     ///< rad/s
    int watchdogMs = 500;
    int robotOffset = 0;  ///< added to every robot address of the default map
    int toolOffset = 0;   ///< added to every tool address of the default map
    bool lowWordFirst = false;
  };

  /// The running emulator, or null with `problem` saying why it did not start.
  static std::unique_ptr<PlcEmulator> start(const Options& options, std::string& problem) {
    std::vector<std::string> args = {PDK_PYTHON3, PDK_PLC_EMULATOR, "--host", "127.0.0.1",
                                      "--port", "0", "--max-speed",
                                      std::to_string(options.maxSpeed), "--watchdog-ms",
                                      std::to_string(options.watchdogMs), "--robot-offset",
                                      std::to_string(options.robotOffset), "--tool-offset",
                                      std::to_string(options.toolOffset), "--word-order",
                                      options.lowWordFirst ? "low_first" : "high_first"};
    if (!options.home.empty()) {
      std::string home;
      for (const double q : options.home) home += (home.empty() ? "" : ",") + std::to_string(q);
      args.insert(args.end(), {"--joints", std::to_string(options.home.size()), "--home", home});
    }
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
      problem = std::string("cannot start ") + PDK_PYTHON3;
      return nullptr;
    }
    auto emulator = std::unique_ptr<PlcEmulator>(new PlcEmulator(pid));
    // "PLC emulator listening on 127.0.0.1:PORT", within 20 s (Python and pymodbus load).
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
    ::close(out[0]);
    const auto colon = line.rfind(':');
    if (line.find("listening on") == std::string::npos || colon == std::string::npos) {
      problem = "the PLC emulator did not start (its output: '" + line +
                "'); is python3-pymodbus installed?";
      return nullptr;
    }
    emulator->port_ = std::stoi(line.substr(colon + 1));
    return emulator;
  }

  ~PlcEmulator() {
    bench_.reset();
    ::kill(pid_, SIGTERM);
    for (int i = 0; i < 40; ++i) {
      if (::waitpid(pid_, nullptr, WNOHANG) == pid_) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }

  int port() const { return port_; }

  /// The test bench's own connection to the PLC.
  plugins::modbus::ModbusLink& bench() {
    if (!bench_) {
      plugins::modbus::LinkSettings s;
      s.device = "PLC emulator test bench";
      s.port = port_;
      bench_ = std::make_unique<plugins::modbus::ModbusLink>(s);
    }
    if (!bench_->isOpen()) (void)bench_->open();
    return *bench_;
  }
  /// One bench request, tried again for up to 10 s while the link is cut.
  template <class Request>
  auto retry(Request request) {
    for (int attempt = 0;; ++attempt) {
      auto result = request(bench());
      if (result || attempt >= 100) return result;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  bool setRig(Rig address, std::uint16_t value) {
    const std::uint16_t v[] = {value};
    const bool ok = retry([&](auto& link) { return link.writeRegisters(address, v, "test bench"); })
                        .has_value();
    if (address == kRigCutLinkMs) bench_->close();  // the cut drops this connection too
    return ok;
  }
  bool coil(int address) {
    auto bits = retry([&](auto& link) { return link.readCoils(address, 1, "test bench"); });
    return bits && bits->front();
  }
  bool input(int address) {
    auto bits = retry([&](auto& link) { return link.readInputs(address, 1, "test bench"); });
    return bits && bits->front();
  }
  /// An input register, -1 when the bench cannot read it.
  int inputRegister(int address) {
    auto values =
        retry([&](auto& link) { return link.readInputRegisters(address, 1, "test bench"); });
    return values ? values->front() : -1;
  }
  bool writeCoil(int address, bool on) {
    return retry([&](auto& link) { return link.writeCoil(address, on, "test bench"); }).has_value();
  }

  /// A TCP port on 127.0.0.1 where nothing listens (bound, then closed again).
  static int unusedPort() {
    const int s = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t n = sizeof a;
    ::bind(s, reinterpret_cast<sockaddr*>(&a), n);
    ::getsockname(s, reinterpret_cast<sockaddr*>(&a), &n);
    ::close(s);
    return ntohs(a.sin_port);
  }

 private:
  explicit PlcEmulator(pid_t pid) : pid_(pid) {}
  pid_t pid_;
  int port_ = 0;
  std::unique_ptr<plugins::modbus::ModbusLink> bench_;
};

}  // namespace pdk::test_devices
