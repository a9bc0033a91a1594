#pragma once
// Events the pipeline emits to observers (monitor, CLI, recorder, Python).

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/error.hpp"
#include "engine/core/frame.hpp"
#include "engine/core/grasp.hpp"
#include "engine/core/joint.hpp"
#include "engine/core/object_pose.hpp"

namespace pdk::pipeline {

/// The cycle state machine: Idle -> Running <-> Paused; Running -> Stopping -> Idle;
/// any -> Faulted on a fault that needs the operator; Faulted -> Idle on reset.
enum class CycleState { Idle, Running, Paused, Stopping, Faulted };

/// What the cell is doing right now (the monitor's top bar).
enum class Activity { None, Capturing, Localizing, Grasping, Planning, Moving, Picking, Dropping };

/// The link of a device service (one that talks to hardware: plugin::isDevice).
enum class DeviceLink { NotConnected, Connecting, Connected, Lost };

/// Kinds of event.
enum class EventType {
  StateChanged,      ///< `state` holds the new state
  CycleStarted,
  ActivityChanged,   ///< `activity` holds what the cell does now
  FrameCaptured,     ///< `frame`
  PosesFound,        ///< `poses`
  GraspChosen,       ///< `grasp`
  TrajectoryPlanned, ///< `trajectory`, `step`
  StepExecuted,      ///< `step`, `seconds` (duration on the robot's clock)
  Fault,             ///< `error`, `message` says what the operator can do
  CycleFinished,     ///< `message` holds the outcome
  Log,               ///< `message`
  DeviceState        ///< `device`, `deviceName`, `link`; `message` in plain words, `error` if any
};

std::string_view toString(CycleState state);
std::string_view toString(Activity activity);
std::string_view toString(EventType type);
std::string_view toString(DeviceLink link);

/// One event; only the fields its type names are set.
struct Event {
  EventType type = EventType::Log;
  int cycle = 0;
  double simTime = 0;  ///< seconds on the cell clock
  CycleState state = CycleState::Idle;
  Activity activity = Activity::None;
  std::string message;
  std::string step;
  double seconds = 0;
  std::shared_ptr<const Frame> frame;
  std::vector<ObjectPose> poses;
  std::optional<Grasp> grasp;
  std::shared_ptr<const JointTrajectory> trajectory;
  std::optional<Error> error;
  std::string device;      ///< DeviceState: the service key ("robot_control", "capture3d", ...)
  std::string deviceName;  ///< DeviceState: "<plugin> at <address>"
  DeviceLink link = DeviceLink::NotConnected;
};

/// Receives events; called on the engine's thread, so GUI observers must queue them.
using EventObserver = std::function<void(const Event&)>;

}  // namespace pdk::pipeline
