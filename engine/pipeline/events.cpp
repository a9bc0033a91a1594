#include "engine/pipeline/events.hpp"

namespace pdk::pipeline {

std::string_view toString(CycleState state) {
  switch (state) {
    case CycleState::Idle: return "idle";
    case CycleState::Running: return "running";
    case CycleState::Paused: return "paused";
    case CycleState::Stopping: return "stopping";
    case CycleState::Faulted: return "faulted";
  }
  return "idle";
}

std::string_view toString(Activity activity) {
  switch (activity) {
    case Activity::None: return "none";
    case Activity::Capturing: return "capturing";
    case Activity::Localizing: return "localizing";
    case Activity::Grasping: return "grasping";
    case Activity::Planning: return "planning";
    case Activity::Moving: return "moving";
    case Activity::Picking: return "picking";
    case Activity::Dropping: return "dropping";
  }
  return "none";
}

std::string_view toString(EventType type) {
  switch (type) {
    case EventType::StateChanged: return "state_changed";
    case EventType::CycleStarted: return "cycle_started";
    case EventType::ActivityChanged: return "activity_changed";
    case EventType::FrameCaptured: return "frame_captured";
    case EventType::PosesFound: return "poses_found";
    case EventType::GraspChosen: return "grasp_chosen";
    case EventType::TrajectoryPlanned: return "trajectory_planned";
    case EventType::StepExecuted: return "step_executed";
    case EventType::Fault: return "fault";
    case EventType::CycleFinished: return "cycle_finished";
    case EventType::Log: return "log";
    case EventType::DeviceState: return "device_state";
  }
  return "log";
}

std::string_view toString(DeviceLink link) {
  switch (link) {
    case DeviceLink::NotConnected: return "not_connected";
    case DeviceLink::Connecting: return "connecting";
    case DeviceLink::Connected: return "connected";
    case DeviceLink::Lost: return "lost";
  }
  return "not_connected";
}

}  // namespace pdk::pipeline
