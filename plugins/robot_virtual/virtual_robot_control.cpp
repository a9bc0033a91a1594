#include "plugins/robot_virtual/virtual_robot_control.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/cell/cell.hpp"
#include "engine/core/text.hpp"
#include "plugins/robot_virtual/trajectory_check.hpp"

namespace pdk::plugins {

namespace {

const char* kFaults[] = {"drive over-current", "following error too large", "encoder signal lost",
                         "brake test failed"};

}  // namespace

params::Schema VirtualRobotControl::schema() {
  using namespace params;
  return {
      real("control_period")
          .withLabel("Control period")
          .withUnit("ms")
          .range(0.5, 100)
          .defaults(4.0)
          .withDoc("Interval at which the simulated controller advances the motion "
                   "and publishes joints and TCP to the simulated cell."),
      real("real_time_factor")
          .withLabel("Real-time factor")
          .range(0, 10)
          .defaults(0.0)
          .withDoc("Wall-clock seconds per simulated second: 0 runs as fast as possible, 1 moves "
                   "in real time (for a GUI to animate), 2 at half speed."),
      real("start_tolerance")
          .withLabel("Start tolerance")
          .withUnit("rad")
          .range(0, 0.5)
          .defaults(0.002)
          .isAdvanced()
          .withDoc("How far the first trajectory point may be from the robot's joints."),
      real("limit_tolerance")
          .withLabel("Limit tolerance")
          .withUnit("%")
          .range(0, 50)
          .defaults(1.0)
          .isAdvanced()
          .withDoc("Slack on velocity and acceleration limits before a trajectory is refused."),
      real("fault_probability")
          .withLabel("Fault probability")
          .range(0, 1)
          .defaults(0.0)
          .inGroup("Fault injection")
          .withDoc("Chance that an execution ends in an injected controller fault part-way."),
      integer("fault_at_execution")
          .withLabel("Fault at execution")
          .range(0, 1000000)
          .defaults(0)
          .inGroup("Fault injection")
          .withDoc("The n-th execution after connecting faults half-way (0: never)."),
      text("bin_vibrator_output")
          .withLabel("Bin vibrator output")
          .defaults("bin_vibrator")
          .inGroup("Outputs")
          .withDoc("Digital output wired to the bin vibrator; switching it on shakes the simulated "
                   "bin. Empty: the controller has no outputs."),
      real("bin_vibrator_speed")
          .withLabel("Bin vibrator strength")
          .withUnit("m/s")
          .range(0.01, 3)
          .defaults(0.4)
          .inGroup("Outputs")
          .withDoc("Largest upward speed the vibrating floor gives a part."),
  };
}

Status VirtualRobotControl::configure(const nlohmann::json& p, const ServiceContext& context) {
  if (!context.cell)
    return fail(ErrorCode::InvalidInput, "VirtualRobotControl needs the cell (home joints)");
  model_ = context.robot;
  simulation_ = context.simulation;
  controlPeriod_ = p.at("control_period").get<double>() * 1e-3;
  realTimeFactor_ = p.at("real_time_factor").get<double>();
  startTolerance_ = p.at("start_tolerance").get<double>();
  limitTolerance_ = p.at("limit_tolerance").get<double>() * 0.01;
  faultProbability_ = p.at("fault_probability").get<double>();
  faultAtExecution_ = p.at("fault_at_execution").get<int>();
  vibratorOutput_ = p.at("bin_vibrator_output").get<std::string>();
  vibratorSpeed_ = p.at("bin_vibrator_speed").get<double>();
  rng_.seed(context.seed * 0x9E3779B97F4A7C15ull + 0x726f626f74ull);

  home_ = context.cell->homeJoints;
  if (model_) {
    jointNames_ = model_->jointNames();
    if (home_.empty()) {
      home_.assign(model_->dof(), 0.0);
      for (std::size_t i = 0; i < home_.size(); ++i) {
        const auto& l = model_->limits()[i];
        if (l.hasPositionLimits) home_[i] = std::clamp(0.0, l.lower, l.upper);
      }
    }
    if (auto status = model_->checkJoints(home_, 1e-6); !status)
      return fail(ErrorCode::InvalidInput,
                  "cell.home_joints do not fit the robot: " + status.error().message);
  } else {
    if (home_.empty())
      return fail(ErrorCode::InvalidInput,
                  "VirtualRobotControl needs the robot model (cell.robot.urdf) or "
                  "cell.home_joints to know the robot's joints");
    jointNames_.clear();
    for (std::size_t i = 0; i < home_.size(); ++i)
      jointNames_.push_back("joint_" + std::to_string(i + 1));
  }
  return {};
}

Status VirtualRobotControl::connect(std::stop_token stop) {
  if (stop.stop_requested()) return fail(ErrorCode::Aborted, "connect cancelled");
  if (home_.empty()) return fail(ErrorCode::NotConnected, "VirtualRobotControl is not configured");
  {
    std::lock_guard lock(mutex_);
    state_ = home_;
    velocity_.assign(home_.size(), 0.0);
    connected_ = true;
  }
  executions_ = 0;
  publish(home_);
  return {};
}

void VirtualRobotControl::disconnect() {
  halt();
  std::lock_guard lock(mutex_);
  connected_ = false;
}

Result<JointState> VirtualRobotControl::jointState() {
  std::lock_guard lock(mutex_);
  if (!connected_)
    return fail(ErrorCode::NotConnected, "the virtual robot controller is not connected");
  return JointState{state_, velocity_};
}

void VirtualRobotControl::halt() {
  {
    std::lock_guard lock(waitMutex_);
    halted_ = true;
  }
  wake_.notify_all();
}

Status VirtualRobotControl::setSpeedOverride(double percent) {
  if (!std::isfinite(percent) || percent < 1 || percent > 100)
    return fail(ErrorCode::InvalidInput,
                formatText("speed override %g %% is outside 1..100 %%", percent));
  override_ = percent;
  return {};
}

Status VirtualRobotControl::setOutput(const std::string& name, bool on) {
  if (vibratorOutput_.empty()) return RobotControl::setOutput(name, on);
  if (name != vibratorOutput_)
    return fail(ErrorCode::InvalidInput, "VirtualRobotControl has no output '" + name +
                                             "'; its only output is '" + vibratorOutput_ + "'");
  {
    std::lock_guard lock(mutex_);
    if (!connected_) return fail(ErrorCode::NotConnected, "VirtualRobotControl is not connected");
  }
  if (on && simulation_) simulation_->agitate(vibratorSpeed_);
  return {};
}

void VirtualRobotControl::publish(const std::vector<double>& q) {
  if (!simulation_ || !model_) return;
  if (auto tcp = model_->tcpPose(q)) simulation_->setRobot(q, *tcp);
}

bool VirtualRobotControl::pace(std::chrono::steady_clock::time_point start, double t,
                               const std::stop_token& stop) {
  auto interrupted = [&] { return halted_.load() || stop.stop_requested(); };
  if (realTimeFactor_ <= 0) return !interrupted();
  const auto due = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                               std::chrono::duration<double>(t * realTimeFactor_));
  std::unique_lock lock(waitMutex_);
  wake_.wait_until(lock, due, interrupted);
  return !interrupted();
}

Result<ExecutionResult> VirtualRobotControl::execute(const JointTrajectory& trajectory,
                                                     std::stop_token stop) {
  std::lock_guard oneMotion(executeMutex_);
  std::vector<double> current;
  {
    std::lock_guard lock(mutex_);
    if (!connected_)
      return fail(ErrorCode::NotConnected, "the virtual robot controller is not connected");
    current = state_;
  }
  halted_ = false;
  ++executions_;

  TrajectoryLimits limits;
  limits.jointNames = jointNames_;
  if (model_) limits.limits = model_->limits();
  limits.current = current;
  limits.startTolerance = startTolerance_;
  limits.relativeTolerance = limitTolerance_;
  if (auto status = checkTrajectory(trajectory, limits); !status)
    return std::unexpected(status.error());

  const double overrideFactor = override_.load() / 100.0;
  const JointTrajectory motion = retimed(trajectory, overrideFactor);
  const double duration = motion.duration();

  // Injected faults happen part-way through the motion, where a real drive would trip.
  std::optional<double> faultAt;
  const bool drawnFault = faultProbability_ > 0 &&
                          std::uniform_real_distribution<double>(0, 1)(rng_) < faultProbability_;
  if (drawnFault) faultAt = std::uniform_real_distribution<double>(0, 1)(rng_) * duration;
  if (faultAtExecution_ > 0 && executions_ == faultAtExecution_) faultAt = 0.5 * duration;

  std::stop_callback onStop(stop, [this] {
    std::lock_guard lock(waitMutex_);
    wake_.notify_all();
  });
  const auto wallStart = std::chrono::steady_clock::now();
  std::vector<double> q = motion.points.front().positions;
  std::vector<double> previous = q;
  double t = 0;
  auto settle = [&](const std::vector<double>& at, const std::vector<double>& v) {
    std::lock_guard lock(mutex_);
    state_ = at;
    velocity_ = v;
  };
  while (true) {
    if (!pace(wallStart, t, stop)) {
      settle(q, std::vector<double>(q.size(), 0.0));
      return fail(ErrorCode::Aborted, formatText("motion halted at t=%.3fs of %.3fs%s", t, duration,
                                           halted_.load() ? " (halt)" : " (stop requested)"));
    }
    if (faultAt && t >= *faultAt) {
      settle(q, std::vector<double>(q.size(), 0.0));
      const std::size_t joint =
          std::uniform_int_distribution<std::size_t>(0, jointNames_.size() - 1)(rng_);
      const char* what = kFaults[std::uniform_int_distribution<int>(0, 3)(rng_)];
      return fail(ErrorCode::HardwareFault,
                  formatText("virtual controller fault: %s on '%s' at t=%.3fs (injected); the robot "
                       "stopped, acknowledge the fault to continue",
                       what, jointNames_[joint].c_str(), t));
    }
    if (t >= duration) break;
    const double next = std::min(t + controlPeriod_, duration);
    const double dt = next - t;
    previous = q;
    q = motion.positionsAt(next);
    std::vector<double> v(q.size());
    for (std::size_t i = 0; i < q.size(); ++i) v[i] = (q[i] - previous[i]) / dt;
    settle(q, v);
    publish(q);
    if (simulation_) simulation_->advanceClock(dt);
    t = next;
  }
  q = motion.points.back().positions;
  settle(q, std::vector<double>(q.size(), 0.0));
  publish(q);
  return ExecutionResult{duration, JointState{q, std::vector<double>(q.size(), 0.0)}};
}

}  // namespace pdk::plugins
