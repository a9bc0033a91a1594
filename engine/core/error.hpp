#pragma once
// Error values returned by every engine and plugin call: no exception crosses a plugin boundary.

#include <expected>
#include <string>
#include <string_view>

namespace pdk {

/// What kind of failure happened; the pipeline chooses its fault reaction from this.
enum class ErrorCode {
  InvalidInput,      ///< caller passed data that cannot be used (empty cloud, bad file)
  InvalidParameter,  ///< a parameter value broke its schema
  NotFound,          ///< a file, plugin, entry or object does not exist
  Timeout,           ///< a hardware or compute call ran past its time limit
  Aborted,           ///< cancelled through a stop_token or an emergency stop
  HardwareFault,     ///< the device reported a fault (robot, camera, gripper)
  NotConnected,      ///< a hardware call before connect() or after a lost link
  Unreachable,       ///< no inverse-kinematics solution for a pose
  Collision,         ///< a state or motion would collide
  PlanningFailed,    ///< the planner found no path within its budget
  LostPart,          ///< the gripper lost or never got the part
  FormatError,       ///< malformed archive, JSON or data file
  LimitExceeded,     ///< a size, count or ratio limit was exceeded
  AbiMismatch,       ///< a plugin was built against another SDK ABI
  DuplicateName,     ///< two registrations claim the same name
  PluginError,       ///< a plugin misbehaved (threw during registration, ...)
  Unsupported,       ///< the implementation cannot do what was asked
  Internal           ///< a bug: should never reach a user
};

/// Stable lower-case name of an error code, as printed in logs and JSON reports.
std::string_view toString(ErrorCode code);

/// A typed error with a message that says what went wrong and what to do.
struct Error {
  ErrorCode code = ErrorCode::Internal;
  std::string message;

  /// "code: message", the one-line form the CLI prints.
  std::string describe() const;
};

/// A value or an error.
template <class T>
using Result = std::expected<T, Error>;

/// Success or an error.
using Status = std::expected<void, Error>;

/// Shorthand for returning an error from a function that returns Result<T> or Status.
inline std::unexpected<Error> fail(ErrorCode code, std::string message) {
  return std::unexpected<Error>(Error{code, std::move(message)});
}

}  // namespace pdk
