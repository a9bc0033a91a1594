#include "engine/core/error.hpp"

namespace pdk {

std::string_view toString(ErrorCode code) {
  switch (code) {
    case ErrorCode::InvalidInput: return "invalid_input";
    case ErrorCode::InvalidParameter: return "invalid_parameter";
    case ErrorCode::NotFound: return "not_found";
    case ErrorCode::Timeout: return "timeout";
    case ErrorCode::Aborted: return "aborted";
    case ErrorCode::HardwareFault: return "hardware_fault";
    case ErrorCode::NotConnected: return "not_connected";
    case ErrorCode::Unreachable: return "unreachable";
    case ErrorCode::Collision: return "collision";
    case ErrorCode::PlanningFailed: return "planning_failed";
    case ErrorCode::LostPart: return "lost_part";
    case ErrorCode::FormatError: return "format_error";
    case ErrorCode::LimitExceeded: return "limit_exceeded";
    case ErrorCode::AbiMismatch: return "abi_mismatch";
    case ErrorCode::DuplicateName: return "duplicate_name";
    case ErrorCode::PluginError: return "plugin_error";
    case ErrorCode::Unsupported: return "unsupported";
    case ErrorCode::Internal: return "internal";
  }
  return "internal";
}

std::string Error::describe() const { return std::string(toString(code)) + ": " + message; }

}  // namespace pdk
