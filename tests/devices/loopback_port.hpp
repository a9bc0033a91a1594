#pragma once
// Test fixtures: a TCP port on 127.0.0.1 where nothing listens, for "device not found" tests.

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace pdk::test_devices {

/// A port the system hands out on 127.0.0.1, bound and closed again (1 if it hands out none).
inline int unusedLoopbackPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  int port = 1;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0)
    port = ntohs(address.sin_port);
  ::close(fd);
  return port;
}

}  // namespace pdk::test_devices
