#pragma once
// The robot link over TCP, on POSIX sockets with poll(): every call is bounded by a time-out, a
// peer that closes or resets the connection is NotConnected, and what the framer refuses
// (wire.hpp) ends the link. Sends are serialized, so several threads may send on one link.

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <stop_token>
#include <string>

#include "engine/robot_link/messages.hpp"

namespace pdk::robot_link {

class TcpLink {
 public:
  /// Connects within `timeoutSeconds`; NotFound when nothing listens or the host is unknown,
  /// Timeout when nothing answers, Aborted when `stop` is requested. `device` names the link in
  /// every message ("SocketRobotControl at 127.0.0.1:30010").
  static Result<std::unique_ptr<TcpLink>> connect(const std::string& host, int port,
                                                  double timeoutSeconds, std::stop_token stop,
                                                  std::string device);
  /// Takes an accepted socket.
  TcpLink(int fd, std::string device);
  ~TcpLink();
  TcpLink(const TcpLink&) = delete;
  TcpLink& operator=(const TcpLink&) = delete;

  /// Sends one message within `timeoutSeconds`. After a receive error the link still sends, so
  /// a last Stop or Fault can go out before shutdown().
  Status send(const Message& message, std::uint32_t request, double timeoutSeconds);
  /// Sends bytes as they are (the test hooks of the robot simulator).
  Status sendRaw(std::span<const std::uint8_t> bytes, double timeoutSeconds);
  /// The next frame within `timeoutSeconds`: Timeout when none came, NotConnected when the peer
  /// closed the link, FormatError / Unsupported / LimitExceeded from the framer. `interrupted` is
  /// asked every 10 ms; when it says true the wait ends with Aborted.
  Result<Frame> receive(double timeoutSeconds, const std::function<bool()>& interrupted = {});
  /// receive() and decode() in one.
  Result<std::pair<Header, Message>> receiveMessage(double timeoutSeconds,
                                                    const std::function<bool()>& interrupted = {});

  /// Shuts the socket down (both directions); any blocked receive returns. Safe from any thread.
  void shutdown();
  bool isOpen() const { return open_.load(); }
  /// 16: every message sent is padded to a multiple of 16 bytes (robot programs on fixed
  /// 16-byte records); 1: no padding.
  void setPadding(std::size_t padTo) { padTo_ = padTo; }
  const std::string& device() const { return device_; }
  /// Names the link anew (before other threads use it).
  void rename(std::string device) { device_ = std::move(device); }

 private:
  std::unexpected<Error> fail(ErrorCode code, const std::string& what) const;
  int fd_ = -1;
  std::string device_;
  std::atomic<bool> open_{true};
  std::size_t padTo_ = 1;
  std::mutex sendMutex_;
  Framer framer_;
};

/// A listening TCP socket.
class TcpListener {
 public:
  /// Binds to `host` (an IPv4 address, "127.0.0.1" for loopback only, "0.0.0.0" for every
  /// interface) and `port` (0: any free port); InvalidParameter / NotFound naming the address.
  static Result<std::unique_ptr<TcpListener>> listen(const std::string& host, int port);
  ~TcpListener();
  int port() const { return port_; }
  /// The next connection within `timeoutSeconds`; Timeout when none came.
  Result<std::unique_ptr<TcpLink>> accept(double timeoutSeconds);

 private:
  TcpListener(int fd, int port) : fd_(fd), port_(port) {}
  int fd_ = -1;
  int port_ = 0;
};

}  // namespace pdk::robot_link
