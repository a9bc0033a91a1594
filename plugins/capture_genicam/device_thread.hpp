#pragma once
// One thread per device that runs its calls in order, and a caller that waits for a call no
// longer than its deadline or its stop token allow. A camera that stops answering blocks only
// its own thread (Aravis retries a GVCP request for seconds); the caller gets Timeout or Aborted
// on time, and the call it gave up on is told so through its own stop token and still runs to
// its end on the device thread before the next one starts.

#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>

#include "engine/core/error.hpp"

namespace pdk::capture_genicam {

using Clock = std::chrono::steady_clock;

class DeviceThread {
 public:
  DeviceThread();
  /// Runs the calls still queued, then joins the thread.
  ~DeviceThread();
  DeviceThread(const DeviceThread&) = delete;
  DeviceThread& operator=(const DeviceThread&) = delete;

  /// Runs `body` on the device thread and waits for its result until `deadline` (Timeout with
  /// `timeoutMessage`) or until `stop` is requested (Aborted with `abortMessage`). The stop token
  /// `body` receives is requested when the caller stops waiting. Exceptions become Internal.
  template <class T>
  Result<T> call(std::function<Result<T>(std::stop_token)> body, Clock::time_point deadline,
                 std::stop_token stop, const std::string& timeoutMessage,
                 const std::string& abortMessage);

  /// Queues `job` without waiting for it.
  void post(std::function<void()> job);

 private:
  void run();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> jobs_;
  bool closing_ = false;
  std::thread thread_;
};

template <class T>
Result<T> DeviceThread::call(std::function<Result<T>(std::stop_token)> body,
                             Clock::time_point deadline, std::stop_token stop,
                             const std::string& timeoutMessage, const std::string& abortMessage) {
  struct Shared {
    std::mutex mutex;
    std::condition_variable done;
    std::optional<Result<T>> result;
    std::stop_source givenUp;
  };
  auto shared = std::make_shared<Shared>();
  post([shared, body = std::move(body)] {
    Result<T> result = fail(ErrorCode::Internal, "device call did not run");
    try {
      result = body(shared->givenUp.get_token());
    } catch (const std::exception& e) {
      result = fail(ErrorCode::Internal, std::string("device call failed: ") + e.what());
    } catch (...) {
      result = fail(ErrorCode::Internal, "device call failed");
    }
    std::lock_guard lock(shared->mutex);
    shared->result = std::move(result);
    shared->done.notify_all();
  });
  // Registered before the lock is taken: it runs at once when the stop is already requested.
  std::stop_callback wakeOnStop(stop, [shared] {
    std::lock_guard lock(shared->mutex);
    shared->done.notify_all();
  });
  std::unique_lock lock(shared->mutex);
  while (!shared->result) {
    if (stop.stop_requested()) {
      shared->givenUp.request_stop();
      return fail(ErrorCode::Aborted, abortMessage);
    }
    if (shared->done.wait_until(lock, deadline) == std::cv_status::timeout && !shared->result) {
      shared->givenUp.request_stop();
      return fail(ErrorCode::Timeout, timeoutMessage);
    }
  }
  return std::move(*shared->result);
}

}  // namespace pdk::capture_genicam
