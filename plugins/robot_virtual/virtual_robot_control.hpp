#pragma once
// VirtualRobotControl: a simulated robot controller.
//
// Holds the joint state (it starts at the cell's home joints), checks every trajectory as a
// controller would (joints, start state, position, velocity and acceleration limits), re-times it
// by the speed override and steps through it on the simulated clock at the control period,
// publishing joints and TCP to the SimulatedCell each period so the virtual gripper and the GUI
// see the robot move. real_time_factor paces the stepping against the wall clock (0: as fast as
// possible). halt() and the stop token stop the motion within one control period. Controller
// faults can be injected by probability or at the n-th execution. One digital output drives the
// cell's bin vibrator: switched on, it shakes the simulated pile.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <random>

#include "engine/params/schema.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/services/robot_control.hpp"
#include "engine/sim/simulated_cell.hpp"

namespace pdk::plugins {

class VirtualRobotControl : public RobotControl {
 public:
  static params::Schema schema();
  Status configure(const nlohmann::json& params, const ServiceContext& context) override;
  Status connect(std::stop_token stop) override;
  void disconnect() override;

  Result<JointState> jointState() override;
  Result<ExecutionResult> execute(const JointTrajectory& trajectory, std::stop_token stop) override;
  void halt() override;
  Status setSpeedOverride(double percent) override;
  /// The bin vibrator's output: switching it on shakes the SimulatedCell's pile.
  Status setOutput(const std::string& name, bool on) override;

  /// Number of execute() calls since connect(), counted for fault_at_execution.
  int executions() const { return executions_; }

 private:
  void publish(const std::vector<double>& q);
  /// Waits until the simulated time `t` is due on the wall clock; false when halted or stopped.
  bool pace(std::chrono::steady_clock::time_point start, double t, const std::stop_token& stop);

  std::shared_ptr<const robot::RobotModel> model_;
  std::shared_ptr<sim::SimulatedCell> simulation_;
  std::vector<std::string> jointNames_;
  std::vector<double> home_;
  double controlPeriod_ = 0.004;
  double realTimeFactor_ = 0;
  double startTolerance_ = 0.002;
  double limitTolerance_ = 0.01;
  double faultProbability_ = 0;
  int faultAtExecution_ = 0;
  std::string vibratorOutput_;
  double vibratorSpeed_ = 0.4;
  std::mt19937_64 rng_{1};

  mutable std::mutex mutex_;  // guards state_ and connected_
  std::vector<double> state_;
  std::vector<double> velocity_;
  bool connected_ = false;
  std::atomic<double> override_{100.0};
  std::atomic<bool> halted_{false};
  std::mutex waitMutex_;
  std::condition_variable wake_;
  std::mutex executeMutex_;  // one motion at a time
  int executions_ = 0;
};

}  // namespace pdk::plugins
