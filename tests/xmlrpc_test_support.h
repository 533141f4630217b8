// Shared by the XML-RPC tests: child processes (ghostball-server, ghostball-agent) with their
// output in files, port files, a blocking HTTP client with a read deadline, and an HTTP proxy
// that records every request and response passing between an agent and the server.
#pragma once

#include <signal.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "cli/child_process.h"

namespace xmlrpc_test {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace bhttp = beast::http;
using tcp = asio::ip::tcp;
using namespace std::chrono_literals;

inline std::filesystem::path tempDir(const std::string& tag) {
  static int n = 0;
  auto p =
      std::filesystem::temp_directory_path() /
      ("ghostball-xmlrpc-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(++n));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

// A child process; stdout and stderr go to files written afresh, in `cwd` when given. Stopped
// (SIGTERM, then SIGKILL) on destruction.
struct Child : ghostball::process::ChildProcess {
  Child(const std::vector<std::string>& argv, const std::string& out, const std::string& err,
        const std::string& cwd = "")
      : ChildProcess(argv, files(out, err, cwd)) {}
  int terminate() { return stop(); }

 private:
  static ghostball::process::ChildIo files(const std::string& out, const std::string& err,
                                           const std::string& cwd) {
    ghostball::process::ChildIo io;
    io.stdout_path = out;
    io.stderr_path = err;
    io.truncate = true;
    io.cwd = cwd;
    return io;
  }
};

inline int readPortFile(const std::string& path, std::chrono::milliseconds limit = 10s) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < until) {
    std::ifstream in(path);
    int port = 0;
    if (in >> port && port > 0) return port;
    std::this_thread::sleep_for(10ms);
  }
  return 0;
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A blocking HTTP/1.1 client whose reads give up after 10 s (a hung server fails the test).
struct HttpClient {
  asio::io_context io;
  tcp::socket socket{io};
  beast::flat_buffer buffer;

  explicit HttpClient(int port) {
    socket.connect(
        tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
    timeval tv{10, 0};
    ::setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  bhttp::response<bhttp::string_body> post(const std::string& body,
                                           const std::string& target = "/api.pl",
                                           bhttp::verb verb = bhttp::verb::post) {
    bhttp::request<bhttp::string_body> req{verb, target, 11};
    req.set(bhttp::field::host, "127.0.0.1");
    req.set(bhttp::field::content_type, "text/xml");
    req.keep_alive(true);
    req.body() = body;
    req.prepare_payload();
    bhttp::write(socket, req);
    bhttp::response_parser<bhttp::string_body> parser;
    parser.body_limit(16u << 20);
    bhttp::read(socket, buffer, parser);
    return parser.release();
  }
};

// Sits between an XML-RPC client and the server, one request at a time, and keeps every
// (request body, response body) pair in order.
class RecordingProxy {
 public:
  struct Exchange {
    std::string target;
    std::string request;
    std::string response;
  };

  explicit RecordingProxy(int upstream_port) : upstream_(upstream_port) {
    acceptor_.open(tcp::v4());
    acceptor_.bind(tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
    acceptor_.listen();
    port_ = acceptor_.local_endpoint().port();
    thread_ = std::thread([this] { run(); });
  }
  ~RecordingProxy() {
    stop_ = true;
    // A blocking accept() is woken by a connection, not by closing the acceptor.
    beast::error_code ec;
    asio::io_context io;
    tcp::socket wake(io);
    wake.connect(
        tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port_)), ec);
    thread_.join();
  }
  int port() const { return port_; }
  std::vector<Exchange> exchanges() {
    std::lock_guard<std::mutex> lock(mu_);
    return log_;
  }

 private:
  void run() {
    while (!stop_) {
      tcp::socket client(io_);
      beast::error_code ec;
      acceptor_.accept(client, ec);
      if (ec) return;
      serve(client);
    }
  }
  void serve(tcp::socket& client) {
    beast::error_code ec;
    tcp::socket up(io_);
    up.connect(
        tcp::endpoint(asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(upstream_)),
        ec);
    if (ec) return;
    beast::flat_buffer cbuf, ubuf;
    while (!stop_) {
      bhttp::request<bhttp::string_body> req;
      bhttp::read(client, cbuf, req, ec);
      if (ec) return;
      bhttp::write(up, req, ec);
      if (ec) return;
      bhttp::response<bhttp::string_body> res;
      bhttp::read(up, ubuf, res, ec);
      if (ec) return;
      {
        std::lock_guard<std::mutex> lock(mu_);
        log_.push_back({std::string(req.target()), req.body(), res.body()});
      }
      bhttp::write(client, res, ec);
      if (ec) return;
    }
  }

  int upstream_;
  asio::io_context io_;
  tcp::acceptor acceptor_{io_};
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::mutex mu_;
  std::vector<Exchange> log_;
  std::thread thread_;
};

}  // namespace xmlrpc_test
