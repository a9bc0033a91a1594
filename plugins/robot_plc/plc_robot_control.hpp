#pragma once
// PlcRobotControl: a robot arm driven through its cell PLC over Modbus TCP, as industrial cells
// run a KUKA or ABB arm under a Beckhoff or Siemens PLC.
//
// A trajectory is checked against the cell's robot model, then sent as a sequence of waypoints:
// for each, the target joints (32-bit fixed point) and the segment time are written, then a new
// move sequence number; the PLC acknowledges the number, moves the axes (busy) and reports in
// position, and the next waypoint follows. While the axes move PickingDK polls busy, in position,
// the fault code, safety ok and the e-stop, and counts up a heartbeat the PLC's watchdog watches.
// Any fault, an open safety circuit, a lost link, a waypoint that is not acknowledged or not
// reached in time ends the motion with a typed error and the halt coil set: the robot stands.
// The register map is a parameter (plc_register_map.hpp, docs/devices.md).

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>

#include "engine/params/schema.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/services/robot_control.hpp"
#include "plugins/modbus_common/modbus_link.hpp"
#include "plugins/robot_plc/plc_register_map.hpp"
#include "plugins/robot_plc/waypoints.hpp"

namespace pdk::plugins {

class PlcRobotControl : public RobotControl {
 public:
  static params::Schema schema();
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Status connect(std::stop_token stop) override;
  void disconnect() override;

  Result<JointState> jointState() override;
  Result<ExecutionResult> execute(const JointTrajectory& trajectory, std::stop_token stop) override;
  void halt() override;
  Status setSpeedOverride(double percent) override;
  Status setOutput(const std::string& name, bool on) override;

 private:
  /// What one poll of the PLC reads.
  struct PlcStatus {
    std::uint16_t acknowledge = 0;
    std::uint16_t faultCode = 0;
    std::vector<double> joints;
    bool busy = false, inPosition = false, safetyOk = false, estop = false;
  };
  Result<PlcStatus> readStatus();
  Result<std::vector<double>> readJoints();
  /// HardwareFault when the PLC reports a fault, an open safety circuit or the e-stop.
  Status checkHealthy(const PlcStatus& status, const std::string& during) const;
  /// Moves to one waypoint and waits until the PLC reports it in position.
  Status moveTo(const Waypoint& waypoint, std::size_t index, std::size_t count,
                const std::stop_token& stop);
  /// Sets the halt coil, best effort (the link may be what failed).
  void haltAxes();
  /// Waits one poll period; false when halted or stopped.
  bool sleepPoll(const std::stop_token& stop);
  std::string faultText(int code) const;
  bool connected() const;

  modbus::LinkSettings linkSettings_;
  std::unique_ptr<modbus::ModbusLink> link_;
  PlcRobotProgram program_;
  std::shared_ptr<const robot::RobotModel> model_;
  std::function<void(LogLevel, const std::string&)> log_;
  double pollPeriod_ = 0.005;
  double waypointSpacing_ = 0.05;
  double ackTimeout_ = 0.5;
  double motionMargin_ = 2.0;
  double startTolerance_ = 0.002;
  double velocityTolerance_ = 0.01;

  mutable std::mutex mutex_;  // guards connected_
  bool connected_ = false;
  std::atomic<double> override_{100.0};
  std::atomic<bool> halted_{false};
  std::uint16_t sequence_ = 0;
  std::uint16_t heartbeat_ = 0;
  std::mutex waitMutex_;
  std::condition_variable wake_;
  std::mutex executeMutex_;  // one motion at a time
};

}  // namespace pdk::plugins
