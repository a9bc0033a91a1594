// `pdk robot-sim --cell CELL [--host H] [--port P] ...`: the virtual robot (VirtualRobotControl,
// loaded from the plugins like any pipeline's robot) behind the robot link protocol, served on
// TCP, so SocketRobotControl, a test or a monitor talks to it as to a robot program on a real
// controller. Prints "robot-sim listening on HOST:PORT" once it listens; stops on Ctrl-C or
// SIGTERM, halting the robot.

#include <csignal>
#include <fstream>
#include <iostream>
#include <thread>

#include "app/cli/cli_common.hpp"
#include "engine/archive/archive.hpp"
#include "engine/cell/cell.hpp"
#include "engine/cell/cell_json.hpp"
#include "engine/params/schema.hpp"
#include "engine/robot/urdf_loader.hpp"
#include "engine/robot_link/robot_server.hpp"
#include "engine/sim/simulated_cell.hpp"

namespace pdk::cli {

namespace {

struct SimOptions {
  std::string cell;
  std::string host = "127.0.0.1";
  int port = robot_link::kDefaultPort;
  double realTimeFactor = 1.0;
  double statePeriodMs = 8.0;
  std::vector<std::string> inputs;
  int faultAtMotion = 0;
  robot_link::ServerOptions hooks;
  int version = robot_link::kProtocolVersion;
  bool pad = false;
  std::string connectTo;  ///< HOST:PORT: connect out to PickingDK instead of listening
};

std::atomic<bool> stopRequested{false};

extern "C" void onSignal(int) { stopRequested = true; }

/// The cell of a folder (its cell.json), a cell.json file or a .pdk archive.
struct CellSource {
  cell::Cell cell;
  std::filesystem::path dataDir;
  std::shared_ptr<void> keep;  ///< an unpacked archive's folder
};

CellSource loadCell(const std::filesystem::path& path) {
  if (path.extension() == ".pdk") {
    auto loaded = orThrow(archive::openArchive(path));
    return {loaded.cell, loaded.dataDir, loaded.folderOwner};
  }
  const auto file = std::filesystem::is_directory(path) ? path / "cell.json" : path;
  std::ifstream in(file);
  if (!in)
    throw CommandError{{ErrorCode::NotFound, "cannot read the cell '" + file.string() +
                                                 "'; give a cell folder, its cell.json or a "
                                                 ".pdk archive"}};
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw CommandError{{ErrorCode::FormatError, file.string() + ": " + e.what()}};
  }
  return {orThrow(cell::cellFromJson(json)), file.parent_path(), nullptr};
}

void run(const SimOptions& o, const CommonOptions& common) {
  const auto source = loadCell(o.cell);
  if (source.cell.robot.urdf.empty())
    throw CommandError{{ErrorCode::InvalidInput,
                        o.cell + ": the cell has no robot (cell.robot.urdf) to simulate"}};
  const std::shared_ptr<const robot::RobotModel> model =
      orThrow(robot::loadRobotModel(source.cell, source.dataDir));

  auto registry = loadPlugins(common);
  const auto* impl = registry->find(ServiceType::RobotControl, "VirtualRobotControl");
  if (!impl)
    throw CommandError{{ErrorCode::NotFound,
                        "the plugin with VirtualRobotControl (robot_virtual) was not found; "
                        "check --plugin-dir"}};
  auto service = orThrow(registry->create(ServiceType::RobotControl, "VirtualRobotControl"));
  auto robot = std::dynamic_pointer_cast<RobotControl>(service);
  ServiceContext context;
  context.cell = &source.cell;
  context.dataDir = source.dataDir;
  context.robot = model;
  context.simulation = std::make_shared<sim::SimulatedCell>();
  context.log = [](LogLevel, const std::string& line) { std::cerr << "robot-sim: " << line << "\n"; };
  const auto params = params::withDefaults(
      impl->schema, {{"real_time_factor", o.realTimeFactor},
                     {"control_period", std::min(4.0, o.statePeriodMs)},
                     {"fault_at_execution", o.faultAtMotion}});
  orThrow(robot->configure(params, context));
  orThrow(robot->connect({}));

  auto options = o.hooks;
  options.controller = "pdk robot-sim (VirtualRobotControl, cell " + source.cell.name + ")";
  options.statePeriod = o.statePeriodMs * 1e-3;
  options.version = static_cast<std::uint16_t>(o.version);
  options.padTo = o.pad ? 16 : 1;
  for (const auto& input : o.inputs) {
    const auto eq = input.find('=');
    if (eq == std::string::npos || (input.substr(eq + 1) != "0" && input.substr(eq + 1) != "1"))
      throw CommandError{{ErrorCode::InvalidParameter,
                          "--input '" + input + "' is not NAME=0 or NAME=1"}};
    options.inputs[input.substr(0, eq)] = input.substr(eq + 1) == "1";
  }
  robot_link::RobotServer server(robot, model, model->jointNames(), options);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::jthread serving;
  if (!o.connectTo.empty()) {
    const auto colon = o.connectTo.rfind(':');
    int port = 0;
    try {
      port = colon == std::string::npos ? 0 : std::stoi(o.connectTo.substr(colon + 1));
    } catch (const std::exception&) {
    }
    if (port <= 0 || port > 65535)
      throw CommandError{{ErrorCode::InvalidParameter,
                          "--connect-to '" + o.connectTo + "' is not HOST:PORT"}};
    const std::string host = o.connectTo.substr(0, colon);
    std::cout << "robot-sim connecting to " << host << ":" << port << std::endl;
    serving = std::jthread([&, host, port](std::stop_token stop) {
      server.serveOutgoing(host, port, stop);
    });
  } else {
    orThrow(server.listen(o.host, o.port));
    std::cout << "robot-sim listening on " << o.host << ":" << server.port() << std::endl;
    serving = std::jthread([&](std::stop_token stop) { server.serve(stop); });
  }
  while (!stopRequested) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  serving.request_stop();
  serving.join();
  robot->disconnect();
  if (!common.quiet) std::cout << "robot-sim stopped; the robot was halted" << std::endl;
}

}  // namespace

void addRobotSimCommand(CLI::App& app, CommonOptions& common) {
  auto* cmd = app.add_subcommand(
      "robot-sim", "Serve the virtual robot over the robot link protocol (SocketRobotControl)");
  auto o = std::make_shared<SimOptions>();
  cmd->add_option("--cell", o->cell, "Cell folder, cell.json or .pdk archive (robot, home joints)")
      ->required();
  cmd->add_option("--host", o->host, "Address to listen on; 127.0.0.1 (default) is loopback only");
  cmd->add_option("--port", o->port, "TCP port; 0 picks a free one (printed)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--connect-to", o->connectTo,
                  "Connect out to PickingDK at HOST:PORT (SocketRobotControl with connection "
                  "'listen', as the URScript program does) instead of listening");
  cmd->add_option("--real-time-factor", o->realTimeFactor,
                  "Wall-clock seconds per motion second (1: real time, 0.25: four times faster)")
      ->check(CLI::Range(0.01, 10.0));
  cmd->add_option("--state-period", o->statePeriodMs, "Milliseconds between streamed states")
      ->check(CLI::Range(1.0, 1000.0));
  cmd->add_option("--input", o->inputs, "A digital input and its value, NAME=0 or NAME=1 (repeatable)");
  cmd->add_flag("--pad-to-16", o->pad,
                "Pad every message to a multiple of 16 bytes, as the KUKA program does");
  auto* faults = "Fault injection (tests)";
  cmd->add_option("--fault-at-motion", o->faultAtMotion,
                  "The n-th motion ends half-way in a controller fault")
      ->group(faults);
  cmd->add_option("--drop-link-at-motion", o->hooks.dropLinkAtMotion,
                  "Close the client's link during the n-th motion (the robot halts)")
      ->group(faults);
  cmd->add_option("--garbage-at-motion", o->hooks.garbageAtMotion,
                  "Send bytes that are no message during the n-th motion")
      ->group(faults);
  cmd->add_option("--oversized-at-motion", o->hooks.oversizedAtMotion,
                  "Announce a message beyond the size limit during the n-th motion")
      ->group(faults);
  cmd->add_option("--stall-at-motion", o->hooks.stallAtMotion,
                  "Send nothing for --stall-seconds during the n-th motion")
      ->group(faults);
  cmd->add_option("--stall-seconds", o->hooks.stallSeconds, "How long a stall lasts")
      ->group(faults);
  cmd->add_option("--protocol-version", o->version,
                  "Protocol version written in every message sent (to test a version mismatch)")
      ->check(CLI::Range(0, 65535))
      ->group(faults);
  cmd->callback([o, &common] { run(*o, common); });
}

}  // namespace pdk::cli
