#pragma once
// Commands to and state of an end-effector.

#include <cstdint>

namespace pdk {

/// What the gripper must do.
enum class ToolAction { Grip, Release };

/// A command for GripperControl.
struct ToolCommand {
  ToolAction action = ToolAction::Grip;
  double opening = 0;  ///< parallel jaws: target opening in metres (0 = fully closed)
  double force = 0;    ///< parallel jaws: gripping force in N (0 = default)
};

/// What the gripper reports.
struct ToolState {
  bool holding = false;         ///< a part is held (vacuum reached, magnet loaded, jaws blocked)
  std::int64_t heldObjectId = -1;  ///< simulation only: which part is held
  double vacuumKpa = 0;         ///< vacuum tools: measured vacuum
  double opening = 0;           ///< jaw tools: measured opening in metres
};

/// Outcome of a tool command.
struct ToolResult {
  ToolState state;
  double durationSeconds = 0;  ///< time the command took
};

}  // namespace pdk
