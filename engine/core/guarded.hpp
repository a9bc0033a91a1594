#pragma once
// Keeps exceptions inside a plugin: a service call wrapped in guarded() returns an error instead.

#include <exception>
#include <string>

#include "engine/core/error.hpp"

namespace pdk {

/// Runs `body` (returning Result<T>), turning any exception into an Internal error that names
/// the service and the call: "VirtualCapture: capture failed: <what>".
template <class T, class Body>
Result<T> guarded(const std::string& service, const char* what, const Body& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    return fail(ErrorCode::Internal, service + ": " + what + " failed: " + e.what());
  } catch (...) {
    return fail(ErrorCode::Internal, service + ": " + what + " failed");
  }
}

}  // namespace pdk
