#include "engine/robot_link/tcp_link.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "engine/core/text.hpp"

namespace pdk::robot_link {

namespace {

using Clock = std::chrono::steady_clock;

Clock::time_point after(double seconds) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(std::max(0.0, seconds)));
}

int msUntil(Clock::time_point deadline, int most) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(left, 0, most));
}

void setNonBlocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

void tune(int fd) {
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);  // small messages, no delay
  ::setsockopt(fd, SOL_SOCKET, SO_KEEPALIVE, &one, sizeof one);
}

}  // namespace

Result<std::unique_ptr<TcpLink>> TcpLink::connect(const std::string& host, int port,
                                                  double timeoutSeconds, std::stop_token stop,
                                                  std::string device) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &found); rc != 0)
    return pdk::fail(ErrorCode::NotFound, device + ": cannot resolve host '" + host +
                                              "' (" + ::gai_strerror(rc) + "); check 'host'");
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    ::freeaddrinfo(found);
    return pdk::fail(ErrorCode::Internal, device + ": socket() failed: " + std::strerror(errno));
  }
  setNonBlocking(fd);
  int rc = ::connect(fd, found->ai_addr, found->ai_addrlen);
  ::freeaddrinfo(found);
  auto refuse = [&](ErrorCode code, const std::string& why) {
    ::close(fd);
    return pdk::fail(code, device + ": " + why);
  };
  if (rc != 0 && errno != EINPROGRESS)
    return refuse(ErrorCode::NotFound, std::string("cannot connect (") + std::strerror(errno) +
                                           "); check that the robot controller is on, its "
                                           "program runs, and 'host' and 'port'");
  const auto deadline = after(timeoutSeconds);
  while (rc != 0) {
    if (stop.stop_requested()) return refuse(ErrorCode::Aborted, "connect cancelled");
    pollfd p{fd, POLLOUT, 0};
    const int ready = ::poll(&p, 1, msUntil(deadline, 20));
    if (ready > 0) {
      int error = 0;
      socklen_t n = sizeof error;
      ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &n);
      if (error != 0)
        return refuse(ErrorCode::NotFound,
                      std::string("nothing accepts the connection (") + std::strerror(error) +
                          "); check that the robot controller is on, its program runs, and "
                          "'host' and 'port'");
      rc = 0;
    } else if (Clock::now() >= deadline) {
      return refuse(ErrorCode::Timeout,
                    formatText("no answer to the connection within %.0f ms; check the network "
                               "and 'host', or raise 'connect_timeout'",
                               timeoutSeconds * 1e3));
    }
  }
  tune(fd);
  return std::make_unique<TcpLink>(fd, std::move(device));
}

TcpLink::TcpLink(int fd, std::string device) : fd_(fd), device_(std::move(device)) {
  setNonBlocking(fd_);
  tune(fd_);
}

TcpLink::~TcpLink() {
  if (fd_ >= 0) ::close(fd_);
}

void TcpLink::shutdown() {
  open_ = false;
  ::shutdown(fd_, SHUT_RDWR);
}

std::unexpected<Error> TcpLink::fail(ErrorCode code, const std::string& what) const {
  return pdk::fail(code, device_ + ": " + what);
}

Status TcpLink::send(const Message& message, std::uint32_t request, double timeoutSeconds) {
  auto bytes = encode(message, request, kProtocolVersion, padTo_);
  if (!bytes) return fail(bytes.error().code, bytes.error().message);
  return sendRaw(*bytes, timeoutSeconds);
}

Status TcpLink::sendRaw(std::span<const std::uint8_t> bytes, double timeoutSeconds) {
  std::lock_guard lock(sendMutex_);
  if (!open_) return fail(ErrorCode::NotConnected, "the link is closed; connect again");
  const auto deadline = after(timeoutSeconds);
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const auto n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      open_ = false;
      return fail(ErrorCode::NotConnected,
                  std::string("the link was lost (") + std::strerror(errno) + ")");
    }
    if (Clock::now() >= deadline) {
      open_ = false;  // half a message went out: the stream cannot be used any more
      return fail(ErrorCode::Timeout,
                  formatText("the peer took no data for %.0f ms; the link is closed",
                             timeoutSeconds * 1e3));
    }
    pollfd p{fd_, POLLOUT, 0};
    ::poll(&p, 1, msUntil(deadline, 10));
  }
  return {};
}

Result<Frame> TcpLink::receive(double timeoutSeconds, const std::function<bool()>& interrupted) {
  const auto deadline = after(timeoutSeconds);
  while (true) {
    auto frame = framer_.next();
    if (!frame) {  // the stream in cannot be read any more; a last message out may still go
      return std::unexpected(Error{frame.error().code, device_ + ": " + frame.error().message});
    }
    if (*frame) return std::move(**frame);
    if (!open_) return fail(ErrorCode::NotConnected, "the link is closed; connect again");
    if (interrupted && interrupted()) return fail(ErrorCode::Aborted, "wait interrupted");
    std::uint8_t buffer[16384];
    const auto n = ::recv(fd_, buffer, sizeof buffer, 0);
    if (n > 0) {
      framer_.append(std::span(buffer, static_cast<std::size_t>(n)));
      continue;
    }
    if (n == 0) {
      open_ = false;
      return fail(ErrorCode::NotConnected, "the peer closed the link");
    }
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
      open_ = false;
      return fail(ErrorCode::NotConnected,
                  std::string("the link was lost (") + std::strerror(errno) + ")");
    }
    if (Clock::now() >= deadline)
      return fail(ErrorCode::Timeout,
                  formatText("no message within %.0f ms", timeoutSeconds * 1e3));
    pollfd p{fd_, POLLIN, 0};
    ::poll(&p, 1, msUntil(deadline, interrupted ? 10 : 1000));
  }
}

Result<std::pair<Header, Message>> TcpLink::receiveMessage(
    double timeoutSeconds, const std::function<bool()>& interrupted) {
  auto frame = receive(timeoutSeconds, interrupted);
  if (!frame) return std::unexpected(frame.error());
  auto message = decode(*frame);
  if (!message) {
    return std::unexpected(Error{message.error().code, device_ + ": " + message.error().message});
  }
  return std::pair{frame->header, std::move(*message)};
}

Result<std::unique_ptr<TcpListener>> TcpListener::listen(const std::string& host, int port) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::inet_pton(AF_INET, host.c_str(), &address.sin_addr) != 1)
    return pdk::fail(ErrorCode::InvalidParameter,
                     "'" + host + "' is no IPv4 address; give 127.0.0.1 (loopback only) or the "
                                  "address of one of this machine's interfaces");
  if (port < 0 || port > 65535)
    return pdk::fail(ErrorCode::InvalidParameter,
                     "port " + std::to_string(port) + " is outside 0..65535");
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
      ::listen(fd, 4) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    return pdk::fail(ErrorCode::NotFound, "cannot listen on " + host + ":" +
                                              std::to_string(port) + " (" + why +
                                              "); choose another port or address");
  }
  socklen_t n = sizeof address;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &n);
  setNonBlocking(fd);
  return std::unique_ptr<TcpListener>(new TcpListener(fd, ntohs(address.sin_port)));
}

TcpListener::~TcpListener() { ::close(fd_); }

Result<std::unique_ptr<TcpLink>> TcpListener::accept(double timeoutSeconds) {
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, static_cast<int>(timeoutSeconds * 1e3)) <= 0)
    return pdk::fail(ErrorCode::Timeout, "no connection");
  sockaddr_in peer{};
  socklen_t n = sizeof peer;
  const int fd = ::accept4(fd_, reinterpret_cast<sockaddr*>(&peer), &n, SOCK_CLOEXEC);
  if (fd < 0) return pdk::fail(ErrorCode::Timeout, "no connection");
  char name[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &peer.sin_addr, name, sizeof name);
  return std::make_unique<TcpLink>(fd, std::string("client ") + name + ":" +
                                           std::to_string(ntohs(peer.sin_port)));
}

}  // namespace pdk::robot_link
