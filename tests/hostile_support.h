// Pieces of the hostile tests (issue 15): raw loopback sockets bound to a chosen source
// address (any 127.x is loopback on Linux, so an attacker on 127.0.0.2 is told apart from the
// legitimate client on 127.0.0.1 by the per-address caps), a bare HTTP/1.1 POST, the process's
// resident memory, and an in-process server with short timeouts.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include <spdlog/spdlog.h>

#include "server-sim/server.h"
#include "server_options_support.h"
#include "server_test_support.h"

namespace hostile {

using namespace std::chrono_literals;

// A blocking TCP socket from `from` to 127.0.0.1:port with a receive timeout; -1 on failure.
inline int connectFrom(const char* from, std::uint16_t port,
                       std::chrono::milliseconds recv_timeout = 5s) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  sockaddr_in src{};
  src.sin_family = AF_INET;
  ::inet_pton(AF_INET, from, &src.sin_addr);
  sockaddr_in dst{};
  dst.sin_family = AF_INET;
  dst.sin_port = htons(port);
  ::inet_pton(AF_INET, "127.0.0.1", &dst.sin_addr);
  timeval tv{static_cast<time_t>(recv_timeout.count() / 1000),
             static_cast<suseconds_t>((recv_timeout.count() % 1000) * 1000)};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&src), sizeof src) != 0 ||
      ::connect(fd, reinterpret_cast<sockaddr*>(&dst), sizeof dst) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

inline bool sendAll(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const auto n = ::send(fd, s.data() + done, s.size() - done, MSG_NOSIGNAL);
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// Reads one '\n'-terminated line (without it); "" on EOF, error or timeout.
inline std::string readLine(int fd) {
  std::string line;
  char c = 0;
  while (::recv(fd, &c, 1, 0) == 1) {
    if (c == '\n') return line;
    line.push_back(c);
  }
  return {};
}

// POSTs `body` (Connection: close) from `from`; the status code, 0 if there is no answer.
inline int httpPost(const char* from, std::uint16_t port, const std::string& target,
                    const std::string& body, std::string* response_body = nullptr) {
  const int fd = connectFrom(from, port, 10s);
  if (fd < 0) return 0;
  const std::string req = "POST " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" +
                          "Content-Type: text/xml\r\nConnection: close\r\nContent-Length: " +
                          std::to_string(body.size()) + "\r\n\r\n" + body;
  std::string out;
  if (sendAll(fd, req)) {
    char buf[4096];
    for (;;) {
      const auto n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) break;
      out.append(buf, static_cast<std::size_t>(n));
    }
  }
  ::close(fd);
  if (out.rfind("HTTP/1.1 ", 0) != 0 || out.size() < 12) return 0;
  if (response_body) {
    const auto at = out.find("\r\n\r\n");
    *response_body = at == std::string::npos ? std::string() : out.substr(at + 4);
  }
  return std::stoi(out.substr(9, 3));
}

// Resident set size of this process, bytes.
inline std::size_t rssBytes() {
  std::ifstream in("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  in >> pages >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

inline double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The server's log is off unless HOSTILE_LOG is set (then info, to see what an attack did).
inline void quietLogs() {
  spdlog::set_level(std::getenv("HOSTILE_LOG") ? spdlog::level::info : spdlog::level::off);
}

inline ghostball::server::ServerOptions serverOptions(const std::string& db) {
  return server_test::testServerOptions(db);
}

}  // namespace hostile
