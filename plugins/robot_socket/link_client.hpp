#pragma once
// The client side of the robot link: one TCP connection, a reader thread that sorts what the
// robot sends (replies by request id, streamed states, faults), and requests that wait for their
// reply no longer than their time-out. Any receive error ends the link and wakes every waiter.

#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <stop_token>
#include <thread>

#include "engine/robot_link/tcp_link.hpp"

namespace pdk::plugins {

class RobotLinkClient {
 public:
  /// How the link is made.
  struct Endpoint {
    std::string host = "127.0.0.1";
    int port = robot_link::kDefaultPort;
    bool listen = false;  ///< wait at host:port for the robot program to connect (URScript)
    std::size_t padTo = 1;  ///< 16: pad every message sent to a multiple of 16 bytes (KRL)
  };
  /// Connects (or waits for the robot program to connect) and exchanges Hello within the
  /// time-outs.
  static Result<std::unique_ptr<RobotLinkClient>> open(const Endpoint& endpoint,
                                                       double connectTimeout,
                                                       double responseTimeout,
                                                       std::stop_token stop,
                                                       const std::string& device);
  ~RobotLinkClient();

  const robot_link::HelloReply& hello() const { return hello_; }
  const std::string& device() const { return link_->device(); }

  /// A new request id.
  std::uint32_t nextRequest();
  /// Sends `message` as request `id` without waiting; its reply can be awaited unless
  /// `keepReply` is false (a stop sent from halt()).
  Status post(const robot_link::Message& message, std::uint32_t id, double timeout,
              bool keepReply = true);
  /// The next reply to request `id` within `timeout`: Timeout, or the link's error. `interrupted`
  /// is asked every 10 ms and ends the wait with Aborted.
  Result<robot_link::Message> await(std::uint32_t id, double timeout,
                                    const std::function<bool()>& interrupted = {});
  /// Drops what is left of request `id`; its later replies are ignored.
  void forget(std::uint32_t id);
  /// post(), await() and forget() in one; a Fault reply is returned as the message, not as an error.
  Result<robot_link::Message> request(const robot_link::Message& message, double timeout);

  /// The latest streamed or requested state and how many states arrived so far.
  std::pair<std::optional<robot_link::State>, std::uint64_t> latestState() const;
  /// Waits until more than `seen` states arrived, or `timeout`; false on time-out or link error.
  bool awaitState(std::uint64_t seen, double timeout);
  /// Why the link ended, if it did.
  std::optional<Error> linkError() const;
  /// Ends the link; every waiter wakes with NotConnected.
  void close();

 private:
  explicit RobotLinkClient(std::unique_ptr<robot_link::TcpLink> link);
  void read(std::stop_token stop);

  std::unique_ptr<robot_link::TcpLink> link_;
  robot_link::HelloReply hello_;
  mutable std::mutex mutex_;  // guards what follows
  std::condition_variable changed_;
  std::uint32_t lastRequest_ = 0;
  std::set<std::uint32_t> awaited_;
  std::map<std::uint32_t, std::deque<robot_link::Message>> replies_;
  std::optional<robot_link::State> state_;
  std::uint64_t states_ = 0;
  std::optional<Error> error_;
  std::jthread reader_;
};

}  // namespace pdk::plugins
