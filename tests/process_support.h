// Shared pieces of the tests that drive the real executables (ghostball, ghostball-server,
// ghostball-agent) as child processes over loopback: run a shell command and capture what it
// prints (cli/child_process.h, the one child-process helper), and find a free loopback port for a
// server to listen on.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <string>

#include "cli/child_process.h"

namespace test_support {

using Run = ghostball::process::Captured;
using ghostball::process::capture;

// `command`'s standard output and error together, as a user at a terminal would read them.
inline Run run(const std::string& command) {
  return capture(command + " 2>&1");
}

// A loopback port nobody listens on right now (bound to port 0 and released), 0 on failure.
// Another process could take it before the caller binds it; the tests run one server at a time.
inline std::uint16_t freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return 0;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  std::uint16_t port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0)
    port = ntohs(a.sin_port);
  ::close(fd);
  return port;
}

}  // namespace test_support
