#include "plugins/robot_plc/plc_robot_control.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/core/text.hpp"

namespace pdk::plugins {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Reads several input registers with one request when they lie within one Modbus frame.
Result<std::vector<std::uint16_t>> readRegisterSpans(
    modbus::ModbusLink& link, const std::vector<std::pair<int, int>>& spans /* first, count */) {
  int lo = spans.front().first, hi = lo;
  for (const auto& [first, count] : spans) {
    lo = std::min(lo, first);
    hi = std::max(hi, first + count);
  }
  std::vector<std::uint16_t> out;
  if (hi - lo <= 125) {
    auto all = link.readInputRegisters(lo, hi - lo, "map (input registers)");
    if (!all) return std::unexpected(all.error());
    for (const auto& [first, count] : spans)
      out.insert(out.end(), all->begin() + (first - lo), all->begin() + (first - lo + count));
    return out;
  }
  for (const auto& [first, count] : spans) {
    auto part = link.readInputRegisters(first, count, "map (input registers)");
    if (!part) return std::unexpected(part.error());
    out.insert(out.end(), part->begin(), part->end());
  }
  return out;
}

Result<std::vector<bool>> readInputBits(modbus::ModbusLink& link, const std::vector<int>& at) {
  const auto [lo, hi] = std::minmax_element(at.begin(), at.end());
  std::vector<bool> out;
  if (*hi - *lo < 2000) {
    auto all = link.readInputs(*lo, *hi - *lo + 1, "map (discrete inputs)");
    if (!all) return std::unexpected(all.error());
    for (const int a : at) out.push_back((*all)[static_cast<std::size_t>(a - *lo)]);
    return out;
  }
  for (const int a : at) {
    auto one = link.readInputs(a, 1, "map (discrete inputs)");
    if (!one) return std::unexpected(one.error());
    out.push_back(one->front());
  }
  return out;
}

}  // namespace

params::Schema PlcRobotControl::schema() {
  using namespace params;
  Schema s = modbus::linkSchema();
  for (auto& d : plcRobotProgramSchema()) s.push_back(std::move(d));
  Schema motion = {
      real("poll_period")
          .withLabel("Poll period")
          .withUnit("ms")
          .range(1, 1000)
          .defaults(5.0)
          .inGroup("Motion")
          .withDoc("How often the PLC's status is read while the axes move."),
      real("waypoint_spacing")
          .withLabel("Waypoint spacing")
          .withUnit("ms")
          .range(1, 10000)
          .defaults(50.0)
          .inGroup("Motion")
          .withDoc("A trajectory goes to the PLC as waypoints at least this far apart in time; "
                   "the PLC moves linearly between them."),
      real("ack_timeout")
          .withLabel("Acknowledge time-out")
          .withUnit("ms")
          .range(1, 60000)
          .defaults(500.0)
          .inGroup("Motion")
          .withDoc("How long the PLC may take to acknowledge a move request."),
      real("motion_timeout_margin")
          .withLabel("Motion time-out margin")
          .withUnit("s")
          .range(0, 600)
          .defaults(2.0)
          .inGroup("Motion")
          .withDoc("How much longer than planned (at the override) a waypoint may take before "
                   "the motion counts as stuck and is halted."),
      real("start_tolerance")
          .withLabel("Start tolerance")
          .withUnit("rad")
          .range(0, 0.5)
          .defaults(0.002)
          .inGroup("Motion")
          .isAdvanced()
          .withDoc("How far the first trajectory point may be from the robot's joints."),
      real("limit_tolerance")
          .withLabel("Velocity tolerance")
          .withUnit("%")
          .range(0, 50)
          .defaults(1.0)
          .inGroup("Motion")
          .isAdvanced()
          .withDoc("Slack on the joints' velocity limits before a trajectory is refused."),
  };
  for (auto& d : motion) s.push_back(std::move(d));
  return s;
}

Status PlcRobotControl::configure(const nlohmann::json& p, const ServiceContext& context) {
  if (!context.robot)
    return fail(ErrorCode::InvalidInput,
                "PlcRobotControl needs the cell's robot model (cell.robot.urdf) for the joints "
                "and their limits");
  disconnect();
  model_ = context.robot;
  log_ = context.log;
  linkSettings_ = modbus::linkSettings(p, "PlcRobotControl");
  program_ = plcRobotProgram(p);
  pollPeriod_ = p.at("poll_period").get<double>() * 1e-3;
  waypointSpacing_ = p.at("waypoint_spacing").get<double>() * 1e-3;
  ackTimeout_ = p.at("ack_timeout").get<double>() * 1e-3;
  motionMargin_ = p.at("motion_timeout_margin").get<double>();
  startTolerance_ = p.at("start_tolerance").get<double>();
  velocityTolerance_ = p.at("limit_tolerance").get<double>() * 0.01;
  return {};
}

bool PlcRobotControl::connected() const {
  std::lock_guard lock(mutex_);
  return connected_;
}

Status PlcRobotControl::connect(std::stop_token stop) {
  if (!model_) return fail(ErrorCode::NotConnected, "PlcRobotControl is not configured");
  disconnect();
  auto link = std::make_unique<modbus::ModbusLink>(linkSettings_);
  if (auto opened = link->open(stop); !opened) return opened;
  // The first status read checks that the register map fits the PLC program.
  link_ = std::move(link);
  auto status = readStatus();
  if (!status) {
    link_->close();
    return std::unexpected(status.error());
  }
  sequence_ = status->acknowledge;
  const std::uint16_t percent[] = {static_cast<std::uint16_t>(std::lround(override_.load()))};
  if (auto written = link_->writeRegisters(program_.map.speedOverride, percent,
                                           "map.speed_override");
      !written) {
    link_->close();
    return written;
  }
  std::lock_guard lock(mutex_);
  connected_ = true;
  return {};
}

void PlcRobotControl::disconnect() {
  if (!connected()) return;
  halt();
  std::lock_guard oneMotion(executeMutex_);
  std::lock_guard lock(mutex_);
  connected_ = false;
  link_->close();
}

Result<PlcRobotControl::PlcStatus> PlcRobotControl::readStatus() {
  const auto& m = program_.map;
  const int dof = static_cast<int>(model_->dof());
  auto registers =
      readRegisterSpans(*link_, {{m.acknowledge, 1}, {m.faultCode, 1}, {m.actualJoints, 2 * dof}});
  if (!registers) return std::unexpected(registers.error());
  auto bits = readInputBits(*link_, {m.busy, m.inPosition, m.safetyOk, m.estop});
  if (!bits) return std::unexpected(bits.error());
  PlcStatus s;
  s.acknowledge = (*registers)[0];
  s.faultCode = (*registers)[1];
  s.joints = modbus::decodeFixed(std::span(*registers).subspan(2), program_.countsPerUnit,
                                 program_.wordOrder);
  s.busy = (*bits)[0];
  s.inPosition = (*bits)[1];
  s.safetyOk = (*bits)[2];
  s.estop = (*bits)[3];
  return s;
}

Result<std::vector<double>> PlcRobotControl::readJoints() {
  auto registers = link_->readInputRegisters(program_.map.actualJoints,
                                             2 * static_cast<int>(model_->dof()),
                                             "map.actual_joints");
  if (!registers) return std::unexpected(registers.error());
  return modbus::decodeFixed(*registers, program_.countsPerUnit, program_.wordOrder);
}

Result<JointState> PlcRobotControl::jointState() {
  if (!connected())
    return fail(ErrorCode::NotConnected, "PlcRobotControl is not connected to its PLC");
  auto q = readJoints();
  if (!q) return std::unexpected(q.error());
  return JointState{*q, std::vector<double>(q->size(), 0.0)};
}

std::string PlcRobotControl::faultText(int code) const {
  const auto it = program_.faultTexts.find(code);
  return it != program_.faultTexts.end() ? it->second : "not in the fault list (fault_texts)";
}

Status PlcRobotControl::checkHealthy(const PlcStatus& s, const std::string& during) const {
  if (s.estop)
    return fail(ErrorCode::HardwareFault,
                link_->where() + ": emergency stop pressed" + during +
                    "; the robot stands. Make the cell safe, release the e-stop, acknowledge the "
                    "fault on the PLC, then reset");
  if (!s.safetyOk)
    return fail(ErrorCode::HardwareFault,
                link_->where() + ": safety circuit open" + during +
                    " (a door or light curtain); the robot stands. Close the guard, acknowledge "
                    "on the PLC, then reset");
  if (s.faultCode != 0)
    return fail(ErrorCode::HardwareFault,
                formatText("%s: PLC fault %d (%s)%s; the robot stands. Clear the cause, "
                           "acknowledge the fault on the PLC (fault reset), then reset",
                           link_->where().c_str(), s.faultCode, faultText(s.faultCode).c_str(),
                           during.c_str()));
  return {};
}

void PlcRobotControl::halt() {
  {
    std::lock_guard lock(waitMutex_);
    halted_ = true;
  }
  wake_.notify_all();
  if (connected()) haltAxes();
}

void PlcRobotControl::haltAxes() {
  if (auto status = link_->writeCoil(program_.map.halt, true, "map.halt"); !status && log_)
    log_(LogLevel::Error, "PlcRobotControl could not set the halt coil: " +
                              status.error().message +
                              "; the PLC's watchdog stops the axes when the heartbeat stalls");
}

bool PlcRobotControl::sleepPoll(const std::stop_token& stop) {
  std::unique_lock lock(waitMutex_);
  wake_.wait_for(lock, std::chrono::duration<double>(pollPeriod_),
                 [&] { return halted_.load() || stop.stop_requested(); });
  return !halted_.load() && !stop.stop_requested();
}

Status PlcRobotControl::setSpeedOverride(double percent) {
  if (!std::isfinite(percent) || percent < 1 || percent > 100)
    return fail(ErrorCode::InvalidInput,
                formatText("speed override %g %% is outside 1..100 %%", percent));
  override_ = percent;
  if (!connected()) return {};
  const std::uint16_t value[] = {static_cast<std::uint16_t>(std::lround(percent))};
  return link_->writeRegisters(program_.map.speedOverride, value, "map.speed_override");
}

Status PlcRobotControl::setOutput(const std::string& name, bool on) {
  const auto it = program_.outputs.find(name);
  if (it == program_.outputs.end()) {
    if (program_.outputs.empty()) return RobotControl::setOutput(name, on);
    std::string names;
    for (const auto& [n, coil] : program_.outputs) names += (names.empty() ? "'" : ", '") + n + "'";
    return fail(ErrorCode::InvalidInput,
                "PlcRobotControl has no output '" + name + "'; its outputs are " + names);
  }
  if (!connected())
    return fail(ErrorCode::NotConnected, "PlcRobotControl is not connected to its PLC");
  return link_->writeCoil(it->second, on, "outputs." + name);
}

Result<ExecutionResult> PlcRobotControl::execute(const JointTrajectory& trajectory,
                                                 std::stop_token stop) {
  std::lock_guard oneMotion(executeMutex_);
  if (!connected())
    return fail(ErrorCode::NotConnected, "PlcRobotControl is not connected to its PLC");
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "motion cancelled before it began");
  halted_ = false;
  auto status = readStatus();
  if (!status) return std::unexpected(status.error());
  if (auto healthy = checkHealthy(*status, " before the motion"); !healthy)
    return std::unexpected(healthy.error());
  if (auto checked =
          checkTrajectory(trajectory, *model_, status->joints, startTolerance_, velocityTolerance_);
      !checked)
    return std::unexpected(checked.error());
  const auto waypoints = thinWaypoints(trajectory, waypointSpacing_);
  if (auto cleared = link_->writeCoil(program_.map.halt, false, "map.halt"); !cleared)
    return std::unexpected(cleared.error());

  const auto start = Clock::now();
  for (std::size_t k = 0; k < waypoints.size(); ++k)
    if (auto moved = moveTo(waypoints[k], k, waypoints.size(), stop); !moved)
      return std::unexpected(moved.error());
  auto q = readJoints();
  if (!q) return std::unexpected(q.error());
  return ExecutionResult{since(start), JointState{*q, std::vector<double>(q->size(), 0.0)}};
}

Status PlcRobotControl::moveTo(const Waypoint& waypoint, std::size_t index, std::size_t count,
                               const std::stop_token& stop) {
  const auto& m = program_.map;
  const std::string during = formatText(" during the motion (waypoint %zu of %zu)", index + 1, count);
  // A failed request leaves the axes to the halt coil or, with the link gone, the PLC's watchdog.
  auto lost = [&](const Error& e) {
    haltAxes();
    return fail(e.code, e.message + during +
                            "; the robot was halted (the PLC's watchdog stops it when the link "
                            "is gone). Restore the link, then reset");
  };
  std::vector<std::uint16_t> target;
  if (!modbus::encodeFixed(waypoint.positions, program_.countsPerUnit, program_.wordOrder, target))
    return fail(ErrorCode::InvalidInput,
                "a joint value does not fit the PLC's 32-bit joint registers at joint_scale " +
                    formatText("%g", program_.countsPerUnit));
  const double segmentMs = std::ceil(waypoint.segmentSeconds * 1e3);
  if (segmentMs > 65535)
    return fail(ErrorCode::InvalidInput,
                "two trajectory points are more than 65.5 s apart; the PLC's segment time "
                "register cannot hold that");
  const std::uint16_t segment[] = {static_cast<std::uint16_t>(segmentMs)};
  sequence_ = static_cast<std::uint16_t>(sequence_ + 1);
  if (sequence_ == 0) sequence_ = 1;  // 0 is the PLC's value before any request
  const std::uint16_t sequence[] = {sequence_};
  if (auto s = link_->writeRegisters(m.targetJoints, target, "map.target_joints"); !s)
    return lost(s.error());
  if (auto s = link_->writeRegisters(m.segmentTime, segment, "map.segment_time"); !s)
    return lost(s.error());
  if (auto s = link_->writeRegisters(m.moveSequence, sequence, "map.move_sequence"); !s)
    return lost(s.error());

  const auto requested = Clock::now();
  const double budget = waypoint.segmentSeconds * 100.0 / override_.load() + motionMargin_;
  bool acknowledged = false;
  auto acknowledgedAt = requested;
  while (true) {
    if (!sleepPoll(stop)) {
      haltAxes();
      return fail(ErrorCode::Aborted, std::string("motion ") +
                                          (halted_.load() ? "halted" : "stopped on request") +
                                          during + "; the robot stands");
    }
    const std::uint16_t beat[] = {++heartbeat_};
    if (auto s = link_->writeRegisters(m.heartbeat, beat, "map.heartbeat"); !s)
      return lost(s.error());
    auto status = readStatus();
    if (!status) return lost(status.error());
    if (auto healthy = checkHealthy(*status, during); !healthy) {
      haltAxes();
      return healthy;
    }
    if (!acknowledged) {
      acknowledged = status->acknowledge == sequence_;
      if (!acknowledged && since(requested) > ackTimeout_) {
        haltAxes();
        return fail(ErrorCode::Timeout,
                    formatText("%s did not acknowledge move request %u within %.0f ms%s; the "
                               "robot was halted. Check that the PLC program runs and that "
                               "map.move_sequence and map.acknowledge fit it",
                               link_->where().c_str(), sequence_, ackTimeout_ * 1e3,
                               during.c_str()));
      }
      if (!acknowledged) continue;
      acknowledgedAt = Clock::now();
    }
    if (!status->busy && status->inPosition) return {};
    if (!status->busy && since(acknowledgedAt) > ackTimeout_) {
      haltAxes();
      return fail(ErrorCode::HardwareFault,
                  link_->where() + ": the axes stopped short of the target without a fault "
                                   "code" + during + " (halt coil set by someone else, or the "
                                   "PLC refused the target); check the PLC, then reset");
    }
    if (since(requested) > budget) {
      haltAxes();
      return fail(ErrorCode::Timeout,
                  formatText("%s: the axes did not reach the target within %.1f s%s; the robot "
                             "was halted. Check the PLC's axis enable and override",
                             link_->where().c_str(), budget, during.c_str()));
    }
  }
}

}  // namespace pdk::plugins
