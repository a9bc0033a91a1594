#pragma once
// Test fixture: starts tests/devices/plc_emulator.py on 127.0.0.1 with a free port, waits until it
// listens, gives the tests its test-bench registers, and kills it at the end.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "plugins/modbus_common/modbus_link.hpp"
#include "tests/devices/child_process.hpp"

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
    auto emulator = std::unique_ptr<PlcEmulator>(new PlcEmulator);
    // "PLC emulator listening on 127.0.0.1:PORT", within 20 s (Python and pymodbus load).
    std::string line;
    if (!emulator->process_.start(std::move(args), std::chrono::seconds(20), line, problem))
      return nullptr;
    emulator->port_ = ChildProcess::portOf(line);
    if (line.find("listening on") == std::string::npos || emulator->port_ == 0) {
      problem = "the PLC emulator did not start (its output: '" + line +
                "'); is python3-pymodbus installed?";
      return nullptr;
    }
    return emulator;
  }

  ~PlcEmulator() {
    bench_.reset();
    process_.stop(std::chrono::milliseconds(2000));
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

 private:
  PlcEmulator() = default;
  ChildProcess process_;
  int port_ = 0;
  std::unique_ptr<plugins::modbus::ModbusLink> bench_;
};

}  // namespace pdk::test_devices
