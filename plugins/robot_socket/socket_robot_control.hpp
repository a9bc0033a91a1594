#pragma once
// SocketRobotControl: streams trajectories over TCP to a small program on the robot controller
// (resources/robot_programs: URScript for Universal Robots, KRL with EthernetKRL for KUKA) or to
// `pdk robot-sim`, by the robot link protocol (engine/robot_link, docs/devices.md).
//
// connect() opens the link and exchanges hello (the robot's joints must be the cell's). A
// trajectory goes as Move chunks of time-stamped waypoints, each acknowledged; while the robot
// moves it streams its state, and the motion ends with motion done or a fault. Every call is
// bounded by a time-out. A lost link, a state stream that stalls past state_timeout, a malformed
// or oversized message or a robot fault ends the motion with a typed error; a stop is sent where
// the link still carries one, and the robot program halts the robot when its link drops. The
// next connect() opens a new link.

#include <atomic>
#include <memory>
#include <mutex>

#include "engine/params/schema.hpp"
#include "engine/robot/robot_model.hpp"
#include "engine/services/robot_control.hpp"
#include "plugins/robot_socket/link_client.hpp"

namespace pdk::plugins {

class SocketRobotControl : public RobotControl {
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
  /// A digital input of the robot controller (the robot program names them).
  Result<bool> readInput(const std::string& name);
  /// The latest state the robot reported (flags, TCP), requested when no motion streams it.
  Result<robot_link::State> robotState();

 private:
  /// The link, or NotConnected naming why it ended.
  Result<std::shared_ptr<RobotLinkClient>> client() const;
  /// The error of a Fault reply.
  Error faultError(const robot_link::Fault& fault, const std::string& during) const;
  /// Ends a motion that failed: a stop where the link still carries one, then the link closes.
  Error abandon(RobotLinkClient& client, const Error& cause, const std::string& during);
  Result<ExecutionResult> stream(RobotLinkClient& client, const JointTrajectory& trajectory,
                                 const std::stop_token& stop);
  std::string where() const;

  std::string host_ = "127.0.0.1";
  int port_ = robot_link::kDefaultPort;
  bool listen_ = false;
  std::size_t padTo_ = 1;
  double connectTimeout_ = 1.0;
  double responseTimeout_ = 0.5;
  double stateTimeout_ = 0.5;
  double motionMargin_ = 2.0;
  std::shared_ptr<const robot::RobotModel> model_;
  std::function<void(LogLevel, const std::string&)> log_;

  mutable std::mutex mutex_;  // guards client_
  std::shared_ptr<RobotLinkClient> client_;
  std::atomic<double> override_{100.0};
  std::atomic<bool> halted_{false};
  std::atomic<bool> moving_{false};
  std::uint32_t motion_ = 0;
  std::mutex executeMutex_;  // one motion at a time
};

}  // namespace pdk::plugins
