// Shared pieces of the server and protocol tests: an io_context run by one background thread for
// the duration of a test, a synchronous ClientConnection wrapper, a raw line socket for bytes
// ClientConnection refuses to send, and a temporary database path.
#pragma once

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/connect.hpp>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>

#include "protocol/client_connection.h"
#include "protocol/messages.h"

namespace server_test {

namespace asio = boost::asio;
using namespace ghostball::protocol;
using namespace std::chrono_literals;

struct IoThread {
  asio::io_context io;
  asio::executor_work_guard<asio::io_context::executor_type> work = asio::make_work_guard(io);
  std::thread thread{[this] { io.run(); }};
  ~IoThread() {
    work.reset();
    io.stop();
    thread.join();
  }
};

inline std::string tempDb(const std::string& tag) {
  static int n = 0;
  auto p = std::filesystem::temp_directory_path() /
           ("ghostball-test-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(++n) +
            ".db");
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(p.string() + suffix);
  return p.string();
}

template <class T, class F>
Result<T> await(F&& start) {
  auto p = std::make_shared<std::promise<Result<T>>>();
  auto fut = p->get_future();
  start([p](Result<T> r) { p->set_value(std::move(r)); });
  if (fut.wait_for(30s) != std::future_status::ready)
    return Error{ErrorCode::kTimeout, "test: no answer within 30 s"};
  return fut.get();
}

// A ClientConnection driven synchronously from the test thread.
struct SyncClient {
  std::shared_ptr<ClientConnection> conn;
  std::mutex m;
  std::vector<Message> notices;

  SyncClient(IoThread& io, std::uint16_t port, ClientOptions o = {})
      : conn(ClientConnection::create(io.io.get_executor(), o)) {
    conn->setNoticeHandler([this](const Message& msg) {
      std::lock_guard<std::mutex> lock(m);
      notices.push_back(msg);
    });
    auto p = std::make_shared<std::promise<std::optional<Error>>>();
    conn->connect("127.0.0.1", std::to_string(port),
                  [p](std::optional<Error> e) { p->set_value(std::move(e)); });
    connect_error = p->get_future().get();
  }
  ~SyncClient() { conn->close(); }
  std::optional<Error> connect_error;

  Result<HelloResult> hello() {
    return await<HelloResult>([&](auto cb) { conn->hello(Hello{}, cb); });
  }
  Result<RegisterAgentResult> registerAgent(const std::string& name,
                                            const std::string& password = "pw") {
    RegisterAgent r;
    r.name = name;
    r.password = password;
    return await<RegisterAgentResult>([&](auto cb) { conn->registerAgent(r, cb); });
  }
  // hello + register; the agent id.
  std::int64_t login(const std::string& name, const std::string& password = "pw") {
    if (!hello()) return 0;
    auto r = registerAgent(name, password);
    return r ? r->agent_id : 0;
  }
  Result<GetShotResult> getShot(std::int64_t wait_ms = 0) {
    return await<GetShotResult>([&](auto cb) { conn->getShot(GetShot{0, wait_ms}, cb); });
  }
  Result<SubmitShotResult> submit(SubmitShot s) {
    return await<SubmitShotResult>([&](auto cb) { conn->submitShot(s, cb); });
  }
  Result<AdminResult> admin(const std::string& command, nlohmann::json args) {
    return await<AdminResult>([&](auto cb) {
      conn->admin(Admin{0, command, std::move(args)}, cb);
    });
  }
  // Waits for a game_ended notice for `game_id`.
  std::optional<GameEnded> waitEnded(std::int64_t game_id, std::chrono::seconds limit = 30s) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < until) {
      {
        std::lock_guard<std::mutex> lock(m);
        for (const auto& n : notices)
          if (const auto* e = std::get_if<GameEnded>(&n); e && e->game_id == game_id) return *e;
      }
      std::this_thread::sleep_for(5ms);
    }
    return std::nullopt;
  }
};

// A blocking socket speaking raw lines, for input ClientConnection would never send.
struct RawClient {
  asio::io_context io;
  asio::ip::tcp::socket sock{io};
  asio::streambuf buf;
  explicit RawClient(std::uint16_t port) {
    sock.connect({asio::ip::make_address("127.0.0.1"), port});
  }
  void send(const std::string& line) { asio::write(sock, asio::buffer(line)); }
  // The next line, or "" at EOF / error.
  std::string readLine() {
    boost::system::error_code ec;
    asio::read_until(sock, buf, '\n', ec);
    if (ec && buf.size() == 0) return {};
    std::istream is(&buf);
    std::string line;
    std::getline(is, line);
    return line;
  }
  nlohmann::json request(const std::string& line) {
    send(line + "\n");
    for (;;) {
      auto l = readLine();
      if (l.empty()) return nullptr;
      auto j = nlohmann::json::parse(l);
      if (j.value("type", "") == "your_turn" || j.value("type", "") == "game_ended") continue;
      return j;
    }
  }
};

inline std::string errorCode(const nlohmann::json& j) {
  if (j.is_object() && j.value("type", "") == "error") return j["error"]["code"];
  return "(no error)";
}

}  // namespace server_test
