#include "plugins/robot_socket/link_client.hpp"

#include <chrono>

#include "engine/core/text.hpp"
#include "engine/version.hpp"

namespace pdk::plugins {

using namespace robot_link;

namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point after(double seconds) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

}  // namespace

namespace {

/// Waits at the endpoint for the robot program to connect.
Result<std::unique_ptr<TcpLink>> accept(const RobotLinkClient::Endpoint& at, double timeout,
                                        const std::stop_token& stop, const std::string& device) {
  auto listener = TcpListener::listen(at.host, at.port);
  if (!listener)
    return fail(listener.error().code, device + ": " + listener.error().message);
  const auto deadline = after(timeout);
  while (true) {
    if (stop.stop_requested()) return fail(ErrorCode::Aborted, device + ": connect cancelled");
    auto link = (*listener)->accept(0.05);
    if (link) {
      (*link)->rename(device);
      return std::move(*link);
    }
    if (Clock::now() >= deadline)
      return fail(ErrorCode::Timeout,
                  formatText("%s: no robot program connected within %.0f ms; start the "
                             "PickingDK robot program and check that its PickingDK address and "
                             "port are this machine's and 'port'",
                             device.c_str(), timeout * 1e3));
  }
}

}  // namespace

Result<std::unique_ptr<RobotLinkClient>> RobotLinkClient::open(const Endpoint& at,
                                                               double connectTimeout,
                                                               double responseTimeout,
                                                               std::stop_token stop,
                                                               const std::string& device) {
  auto link = at.listen ? accept(at, connectTimeout, stop, device)
                        : TcpLink::connect(at.host, at.port, connectTimeout, stop, device);
  if (!link) return std::unexpected(link.error());
  (*link)->setPadding(at.padTo);
  // Hello is answered before anything else, so it is read here, before the reader thread runs.
  if (auto sent = (*link)->send(Hello{"PickingDK " PDK_VERSION_STRING}, 1, responseTimeout); !sent)
    return std::unexpected(sent.error());
  auto reply = (*link)->receiveMessage(responseTimeout, [&] { return stop.stop_requested(); });
  if (!reply) {
    const auto& e = reply.error();
    if (e.code == ErrorCode::Timeout)
      return fail(ErrorCode::Timeout,
                  e.message + " after hello; the robot program does not answer. Check that it "
                              "is the PickingDK robot link program (protocol version " +
                      std::to_string(kProtocolVersion) + ") and that it runs");
    return std::unexpected(e);
  }
  if (const auto* fault = std::get_if<Fault>(&reply->second))
    return fail(ErrorCode::HardwareFault, device + ": the robot refused the connection: " +
                                              fault->text);
  const auto* hello = std::get_if<HelloReply>(&reply->second);
  if (!hello)
    return fail(ErrorCode::FormatError,
                device + ": the robot answered hello with a " +
                    std::string(toString(reply->first.type)) + " message; is it the PickingDK "
                                                               "robot link program?");
  auto client = std::unique_ptr<RobotLinkClient>(new RobotLinkClient(std::move(*link)));
  client->hello_ = *hello;
  client->lastRequest_ = 1;
  client->reader_ = std::jthread([c = client.get()](std::stop_token s) { c->read(s); });
  return client;
}

RobotLinkClient::RobotLinkClient(std::unique_ptr<TcpLink> link) : link_(std::move(link)) {}

RobotLinkClient::~RobotLinkClient() {
  close();
  reader_.request_stop();
  if (reader_.joinable()) reader_.join();
}

void RobotLinkClient::close() {
  link_->shutdown();
  std::lock_guard lock(mutex_);
  if (!error_) error_ = Error{ErrorCode::NotConnected, link_->device() + ": the link is closed; connect again"};
  changed_.notify_all();
}

void RobotLinkClient::read(std::stop_token stop) {
  while (!stop.stop_requested()) {
    auto received = link_->receiveMessage(0.2, [&] { return stop.stop_requested(); });
    if (!received) {
      if (received.error().code == ErrorCode::Timeout) continue;
      if (received.error().code == ErrorCode::Aborted) return;
      std::lock_guard lock(mutex_);
      if (!error_) error_ = received.error();
      changed_.notify_all();
      return;
    }
    auto& [header, message] = *received;
    std::lock_guard lock(mutex_);
    if (auto* state = std::get_if<State>(&message)) {
      state_ = *state;
      ++states_;
    }
    if (header.request != 0 && awaited_.contains(header.request))
      replies_[header.request].push_back(std::move(message));
    else if (header.request == 0 && std::holds_alternative<Fault>(message))
      replies_[0].push_back(std::move(message));  // a fault outside any request
    changed_.notify_all();
  }
}

std::uint32_t RobotLinkClient::nextRequest() {
  std::lock_guard lock(mutex_);
  if (++lastRequest_ == 0) lastRequest_ = 2;  // 0 is for unsolicited messages, 1 was hello
  return lastRequest_;
}

Status RobotLinkClient::post(const Message& message, std::uint32_t id, double timeout,
                             bool keepReply) {
  {
    std::lock_guard lock(mutex_);
    if (error_) return std::unexpected(*error_);
    if (keepReply) awaited_.insert(id);
  }
  return link_->send(message, id, timeout);
}

void RobotLinkClient::forget(std::uint32_t id) {
  std::lock_guard lock(mutex_);
  awaited_.erase(id);
  replies_.erase(id);
}

Result<Message> RobotLinkClient::await(std::uint32_t id, double timeout,
                                       const std::function<bool()>& interrupted) {
  const auto deadline = after(timeout);
  std::unique_lock lock(mutex_);
  while (true) {
    auto& queue = replies_[id];
    if (!queue.empty()) {
      auto message = std::move(queue.front());
      queue.pop_front();
      return message;
    }
    if (error_) return std::unexpected(*error_);
    if (interrupted) {
      lock.unlock();
      const bool stop = interrupted();
      lock.lock();
      if (stop) return fail(ErrorCode::Aborted, "wait interrupted");
    }
    if (Clock::now() >= deadline)
      return fail(ErrorCode::Timeout,
                  formatText("%s: no answer within %.0f ms", link_->device().c_str(),
                             timeout * 1e3));
    changed_.wait_until(lock, interrupted ? std::min(deadline, after(0.01)) : deadline);
  }
}

Result<Message> RobotLinkClient::request(const Message& message, double timeout) {
  const auto id = nextRequest();
  if (auto sent = post(message, id, timeout); !sent) {
    forget(id);
    return std::unexpected(sent.error());
  }
  auto reply = await(id, timeout);
  forget(id);
  return reply;
}

std::pair<std::optional<State>, std::uint64_t> RobotLinkClient::latestState() const {
  std::lock_guard lock(mutex_);
  return {state_, states_};
}

bool RobotLinkClient::awaitState(std::uint64_t seen, double timeout) {
  std::unique_lock lock(mutex_);
  return changed_.wait_until(lock, after(timeout), [&] { return states_ > seen || error_; }) &&
         !error_;
}

std::optional<Error> RobotLinkClient::linkError() const {
  std::lock_guard lock(mutex_);
  return error_;
}

}  // namespace pdk::plugins
