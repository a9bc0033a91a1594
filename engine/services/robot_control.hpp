#pragma once
// Action execution: the robot controller.

#include "engine/core/joint.hpp"
#include "engine/services/service.hpp"

namespace pdk {

/// Outcome of a trajectory execution.
struct ExecutionResult {
  double durationSeconds = 0;  ///< time the motion took on the controller's clock
  JointState finalState;
};

/// Drives a robot arm.
class RobotControl : public virtual Service {
 public:
  static constexpr ServiceType kType = ServiceType::RobotControl;
  ~RobotControl() override;  // defined in the engine, so its type information is too
  /// Current joint state; NotConnected before connect().
  virtual Result<JointState> jointState() = 0;
  /// Executes a trajectory and returns when it is done; Aborted when stopped,
  /// HardwareFault when the controller faults.
  virtual Result<ExecutionResult> execute(const JointTrajectory& trajectory,
                                          std::stop_token stop) = 0;
  /// Emergency stop: halts motion at once, from any thread.
  virtual void halt() = 0;
  /// Speed override in percent (1..100), as on a teach pendant.
  virtual Status setSpeedOverride(double percent) = 0;
  /// Switches a digital output of the controller (a bin vibrator, a light, a valve), as robot
  /// controllers expose their I/O. NotSupported unless the controller has outputs; InvalidInput
  /// naming the outputs it has when `name` is not one of them.
  virtual Status setOutput(const std::string& name, bool on);
};

}  // namespace pdk
