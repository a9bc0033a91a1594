#include "plugins/gripper_modbus/modbus_gripper.hpp"

#include <chrono>

#include "engine/cell/cell.hpp"
#include "engine/core/text.hpp"

namespace pdk::plugins {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

params::Schema ModbusGripper::schema() {
  using namespace params;
  Schema s = modbus::linkSchema();
  Schema tool = {
      choice("tool", {"from_cell", "vacuum", "magnet"})
          .withLabel("Tool type")
          .defaults("from_cell")
          .withDoc("Vacuum cup or magnet; from_cell uses the kind of the cell's tool."),
      toolMapSchema(),
      real("grip_timeout")
          .withLabel("Grip check time")
          .withUnit("s")
          .range(0.01, 60)
          .defaults(1.0)
          .withDoc("A grip fails (lost part) when the part present / vacuum ok input does not "
                   "come within this time after switching on."),
      real("blow_off_time")
          .withLabel("Blow-off time")
          .withUnit("s")
          .range(0, 10)
          .defaults(0.2)
          .withDoc("Length of the blow-off pulse on release (0: none)."),
      real("poll_period")
          .withLabel("Poll period")
          .withUnit("ms")
          .range(1, 1000)
          .defaults(10.0)
          .isAdvanced()
          .withDoc("How often the inputs are read during a grip."),
      real("monitor_period")
          .withLabel("Carry check period")
          .withUnit("ms")
          .range(1, 1000)
          .defaults(20.0)
          .isAdvanced()
          .withDoc("How often the part present input is read while a part is carried."),
  };
  for (auto& d : tool) s.push_back(std::move(d));
  return s;
}

ModbusGripper::~ModbusGripper() { disconnect(); }

Status ModbusGripper::configure(const nlohmann::json& p, const ServiceContext& context) {
  disconnect();
  const auto tool = p.at("tool").get<std::string>();
  if (tool == "from_cell") {
    if (!context.cell)
      return fail(ErrorCode::InvalidInput,
                  "ModbusGripper: tool is from_cell but there is no cell; set tool to vacuum or "
                  "magnet");
    if (context.cell->tool.kind == cell::ToolKind::ParallelJaw)
      return fail(ErrorCode::InvalidInput,
                  "ModbusGripper drives vacuum and magnet tools, the cell's tool is a "
                  "parallel-jaw gripper; set tool to vacuum or magnet if the cell is wrong");
    magnet_ = context.cell->tool.kind == cell::ToolKind::Magnet;
  } else {
    magnet_ = tool == "magnet";
  }
  map_ = toolMap(p.at("map"));
  if (map_.on < 0 || map_.partPresent < 0)
    return fail(ErrorCode::InvalidParameter,
                "ModbusGripper needs map.on (a coil) and map.part_present (a discrete input); -1 "
                "is only allowed for the optional off, blow_off, supply_ok and vacuum_level");
  linkSettings_ = modbus::linkSettings(p, "ModbusGripper");
  gripTimeout_ = p.at("grip_timeout").get<double>();
  blowOffTime_ = p.at("blow_off_time").get<double>();
  pollPeriod_ = p.at("poll_period").get<double>() * 1e-3;
  monitorPeriod_ = p.at("monitor_period").get<double>() * 1e-3;
  log_ = context.log;
  return {};
}

bool ModbusGripper::isConnected() const {
  std::lock_guard lock(mutex_);
  return connected_;
}

Status ModbusGripper::connect(std::stop_token stop) {
  disconnect();
  auto link = std::make_unique<modbus::ModbusLink>(linkSettings_);
  if (auto opened = link->open(stop); !opened) return opened;
  link_ = std::move(link);
  // The first reads check the map against the device and pick up the tool's present state: a
  // reconnect while a part is held must not forget it.
  auto inputs = readInputs();
  if (!inputs) {
    link_->close();
    return std::unexpected(inputs.error());
  }
  auto on = link_->readCoils(map_.on, 1, "map.on");
  if (!on) {
    link_->close();
    return std::unexpected(on.error());
  }
  {
    std::lock_guard lock(mutex_);
    connected_ = true;
    onCommanded_ = on->front();
    carrying_ = onCommanded_ && inputs->partPresent;
  }
  halted_ = false;
  monitor_ = std::jthread([this](std::stop_token s) { watchCarriedPart(s); });
  return {};
}

void ModbusGripper::disconnect() {
  if (monitor_.joinable()) {
    monitor_.request_stop();
    monitor_.join();
  }
  std::lock_guard lock(mutex_);
  if (!connected_) return;
  connected_ = false;
  link_->close();  // the outputs stay as they are: a held part stays held
}

Result<ModbusGripper::Inputs> ModbusGripper::readInputs() {
  Inputs in;
  auto present = link_->readInputs(map_.partPresent, 1, "map.part_present");
  if (!present) return std::unexpected(present.error());
  in.partPresent = present->front();
  if (map_.supplyOk >= 0) {
    auto supply = link_->readInputs(map_.supplyOk, 1, "map.supply_ok");
    if (!supply) return std::unexpected(supply.error());
    in.supplyOk = supply->front();
  }
  if (!magnet_ && map_.vacuumLevel >= 0) {
    auto level = link_->readInputRegisters(map_.vacuumLevel, 1, "map.vacuum_level");
    if (!level) return std::unexpected(level.error());
    in.vacuumKpa = static_cast<std::int16_t>(level->front()) * map_.kpaPerCount;
  }
  return in;
}

ToolState ModbusGripper::toolState(const Inputs& in) const {
  ToolState s;
  s.holding = onCommanded_ && in.partPresent;
  s.vacuumKpa = in.vacuumKpa;
  return s;
}

Status ModbusGripper::checkSupply(const Inputs& in) const {
  if (in.supplyOk) return {};
  return fail(ErrorCode::HardwareFault,
              link_->where() + ": the " + toolName() + "'s " +
                  (magnet_ ? "power supply" : "compressed-air supply") +
                  " is lost (map.supply_ok reads 0); check the supply, then reset");
}

Status ModbusGripper::switchTool(bool on) {
  if (map_.off >= 0 && on)
    if (auto s = link_->writeCoil(map_.off, false, "map.off"); !s) return s;
  if (auto s = link_->writeCoil(map_.on, on, "map.on"); !s) return s;
  {
    std::lock_guard lock(mutex_);
    onCommanded_ = on;
  }
  if (map_.off >= 0 && !on) return link_->writeCoil(map_.off, true, "map.off");
  return {};
}

bool ModbusGripper::pause(double seconds, const std::stop_token& stop) {
  std::stop_callback onStop(stop, [this] {
    std::lock_guard inner(waitMutex_);
    wake_.notify_all();
  });
  std::unique_lock lock(waitMutex_);
  wake_.wait_for(lock, std::chrono::duration<double>(seconds),
                 [&] { return halted_.load() || stop.stop_requested(); });
  return !halted_.load() && !stop.stop_requested();
}

void ModbusGripper::halt() {
  {
    std::lock_guard lock(waitMutex_);
    halted_ = true;
  }
  wake_.notify_all();
  if (log_)
    log_(LogLevel::Warning, "ModbusGripper halted: the " + toolName() +
                                " keeps its outputs as they are, a held part stays held");
}

Result<ToolResult> ModbusGripper::command(const ToolCommand& command, std::stop_token stop) {
  if (!isConnected())
    return fail(ErrorCode::NotConnected, "ModbusGripper is not connected to its bus coupler");
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, toolName() + " command cancelled");
  halted_ = false;
  return command.action == ToolAction::Grip ? grip(stop) : release(stop);
}

Result<ToolResult> ModbusGripper::grip(const std::stop_token& stop) {
  {
    std::lock_guard lock(mutex_);
    if (carrying_)
      return fail(ErrorCode::InvalidInput,
                  "the " + toolName() + " already holds a part; release it before the next grip");
  }
  auto inputs = readInputs();
  if (!inputs) return std::unexpected(inputs.error());
  if (auto supply = checkSupply(*inputs); !supply) return std::unexpected(supply.error());
  const auto start = Clock::now();
  if (map_.blowOff >= 0)
    if (auto s = link_->writeCoil(map_.blowOff, false, "map.blow_off"); !s)
      return std::unexpected(s.error());
  if (auto s = switchTool(true); !s) return std::unexpected(s.error());
  while (true) {
    inputs = readInputs();
    if (!inputs) return std::unexpected(inputs.error());
    if (inputs->partPresent) break;
    if (auto supply = checkSupply(*inputs); !supply) {
      (void)switchTool(false);
      return std::unexpected(supply.error());
    }
    if (since(start) > gripTimeout_) {
      (void)switchTool(false);
      return fail(ErrorCode::LostPart,
                  magnet_ ? formatText("%s: no part at the magnet within %.2f s (map.part_present "
                                       "stayed 0); the magnet is off again",
                                       link_->where().c_str(), gripTimeout_)
                          : formatText("%s: vacuum did not build up within %.2f s (vacuum ok, "
                                       "map.part_present, stayed 0 at %.1f kPa): no part under "
                                       "the cup or it leaks; the vacuum is off again",
                                       link_->where().c_str(), gripTimeout_,
                                       inputs->vacuumKpa));
    }
    // Stopped or halted while gripping: the outputs stay, whatever the cup holds stays held.
    if (!pause(pollPeriod_, stop))
      return fail(ErrorCode::Aborted, toolName() + " grip " +
                                          (halted_.load() ? "halted" : "stopped on request") +
                                          "; the tool stays on");
  }
  std::lock_guard lock(mutex_);
  carrying_ = true;
  return ToolResult{toolState(*inputs), since(start)};
}

Result<ToolResult> ModbusGripper::release(const std::stop_token& stop) {
  const auto start = Clock::now();
  if (auto s = switchTool(false); !s) return std::unexpected(s.error());
  {
    std::lock_guard lock(mutex_);
    carrying_ = false;
  }
  if (map_.blowOff >= 0 && blowOffTime_ > 0) {
    if (auto s = link_->writeCoil(map_.blowOff, true, "map.blow_off"); !s)
      return std::unexpected(s.error());
    (void)pause(blowOffTime_, stop);  // a stop cuts the pulse short, it always ends
    if (auto s = link_->writeCoil(map_.blowOff, false, "map.blow_off"); !s)
      return std::unexpected(s.error());
  }
  auto inputs = readInputs();
  if (!inputs) return std::unexpected(inputs.error());
  std::lock_guard lock(mutex_);
  return ToolResult{toolState(*inputs), since(start)};
}

void ModbusGripper::noteLoss(const Inputs& in) {
  std::lock_guard lock(mutex_);
  if (!carrying_ || in.partPresent) return;
  carrying_ = false;
  if (log_)
    log_(LogLevel::Warning,
         link_->where() + ": the " + toolName() + " lost its part while carrying (" +
             (magnet_ ? "part present" : formatText("vacuum ok went off at %.1f kPa",
                                                    in.vacuumKpa)) +
             ")");
}

void ModbusGripper::watchCarriedPart(std::stop_token stop) {
  std::mutex m;
  std::condition_variable_any tick;
  while (!stop.stop_requested()) {
    {
      std::unique_lock lock(m);
      tick.wait_for(lock, stop, std::chrono::duration<double>(monitorPeriod_), [] { return false; });
    }
    if (stop.stop_requested()) return;
    bool carrying;
    {
      std::lock_guard lock(mutex_);
      carrying = carrying_;
    }
    if (!carrying) continue;
    // A link failure here is left to the next state() or command, which reports it.
    if (auto in = readInputs(); in) noteLoss(*in);
  }
}

Result<ToolState> ModbusGripper::state() {
  if (!isConnected())
    return fail(ErrorCode::NotConnected, "ModbusGripper is not connected to its bus coupler");
  auto inputs = readInputs();
  if (!inputs)
    return fail(inputs.error().code,
                inputs.error().message + "; the " + toolName() +
                    " keeps its outputs as they were: a held part stays held");
  noteLoss(*inputs);
  std::lock_guard lock(mutex_);
  return toolState(*inputs);
}

}  // namespace pdk::plugins
