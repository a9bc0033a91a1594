#pragma once
// Action execution: the end-effector.

#include "engine/core/tool_command.hpp"
#include "engine/services/service.hpp"

namespace pdk {

/// Drives a gripper (vacuum, magnet, parallel jaw).
class GripperControl : public virtual Service {
 public:
  static constexpr ServiceType kType = ServiceType::GripperControl;
  ~GripperControl() override;  // defined in the engine, so its type information is too
  /// Executes a grip or release; LostPart when a grip ends without a part.
  virtual Result<ToolResult> command(const ToolCommand& command, std::stop_token stop) = 0;
  /// Current state (is a part held?); the engine polls it while carrying.
  virtual Result<ToolState> state() = 0;
  /// Emergency stop: release power or hold, whichever the tool defines as safe.
  virtual void halt() = 0;
};

}  // namespace pdk
