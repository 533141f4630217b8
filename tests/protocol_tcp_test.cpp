// The protocol over real loopback TCP (no mocks): a small server built on Listener/Session and
// the agents' ClientConnection, plus raw blocking sockets playing misbehaving peers. Checks id
// matching, long polls, notices, every deadline (silent and trickling peers, a silent server, a
// peer that never reads), disconnects mid-line, the line cap, bad lines and reconnecting.
#include <catch2/catch.hpp>

#include <sys/socket.h>
#include <sys/time.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/read_until.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>

#include "protocol/client_connection.h"
#include "protocol/listener.h"
#include "protocol/messages.h"
#include "protocol/session.h"
#include "server_test_support.h"

using namespace ghostball::protocol;
using namespace std::chrono_literals;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

constexpr auto kWait = 10s;  // generous upper bound for anything that should happen

using server_test::IoThread;

// What the test server saw, shared with the test thread.
struct ServerLog {
  std::mutex m;
  std::condition_variable cv;
  std::vector<CloseReason> closes;
  int messages = 0;

  void closed(const CloseReason& r) {
    std::lock_guard<std::mutex> lock(m);
    closes.push_back(r);
    cv.notify_all();
  }
  CloseReason waitClose() {
    std::unique_lock<std::mutex> lock(m);
    REQUIRE(cv.wait_for(lock, kWait, [&] { return !closes.empty(); }));
    return closes.front();
  }
  bool anyClosed() {
    std::lock_guard<std::mutex> lock(m);
    return !closes.empty();
  }
  int messageCount() {
    std::lock_guard<std::mutex> lock(m);
    return messages;
  }
};

// The test server's handler: a miniature of the real server's request handling.
class TestHandler : public SessionHandler {
 public:
  explicit TestHandler(std::shared_ptr<ServerLog> log, bool silent)
      : log_(std::move(log)), silent_(silent) {}

  void onMessage(Session& s, json j) override {
    {
      std::lock_guard<std::mutex> lock(log_->m);
      ++log_->messages;
    }
    if (silent_) return;
    auto decoded = fromJson(j);
    if (!decoded) {
      s.send(toJson(Message(errorFor(j, decoded.error()))));
      return;
    }
    Message& m = decoded.value();
    if (auto* h = std::get_if<Hello>(&m)) {
      if (auto e = helloMismatch(*h)) {
        s.send(toJson(Message(ErrorResponse{h->id, *e})));
      } else {
        s.send(
            toJson(Message(HelloResult{h->id, std::string(kProtocolName), kProtocolVersion,
                                       "test-server", std::int64_t(s.options().max_line_bytes)})));
      }
    } else if (auto* r = std::get_if<RegisterAgent>(&m)) {
      if (r->password == "wrong") {
        s.send(toJson(Message(ErrorResponse{r->id, {ErrorCode::kBadPassword, "Bad password"}})));
      } else {
        s.send(toJson(Message(RegisterAgentResult{r->id, 42})));
      }
    } else if (auto* p = std::get_if<Ping>(&m)) {
      s.send(toJson(Message(PingResult{p->id})));
    } else if (auto* g = std::get_if<GetShot>(&m)) {
      // A long poll: nothing becomes pending, so answer "no shot" when the wait is over.
      auto timer = std::make_shared<asio::steady_timer>(s.executor());
      timer->expires_after(std::chrono::milliseconds(g->wait_ms));
      timer->async_wait([timer, session = s.shared_from_this(), id = g->id](auto) {
        session->send(toJson(Message(GetShotResult{id, std::nullopt})));
      });
    } else if (auto* sub = std::get_if<SubmitShot>(&m)) {
      if (sub->shot.params.phi > 360.0) {
        s.send(toJson(Message(ErrorResponse{
            sub->id, {ErrorCode::kBadShotParams, "Bad shot information received!"}})));
      } else {
        s.send(toJson(Message(SubmitShotResult{sub->id, SubmitStatus::kAccepted})));
      }
    } else if (auto* a = std::get_if<Admin>(&m)) {
      if (a->command == "push") {
        s.send(toJson(Message(YourTurn{1, 2})));
        s.send(toJson(Message(AdminResult{a->id, json::object()})));
      } else if (a->command == "kick") {
        s.send(toJson(Message(AdminResult{a->id, json::object()})));
        s.close(CloseCause::kLocalClose, "kicked");
      } else if (a->command == "flood") {
        // Serialised once: under the sanitizers dumping 64 MiB would take longer than the
        // deadlines under test.
        const std::string blob(a->args.at("bytes").get<std::size_t>(), 'x');
        const std::string line = encodeLine(AdminResult{a->id, blob});
        for (int i = 0; i < a->args.at("count").get<int>(); ++i) s.sendLine(line);
      } else if (a->command == "silence") {
        // no answer
      } else {
        s.send(toJson(Message(ErrorResponse{a->id, {ErrorCode::kUnknownCommand, a->command}})));
      }
    } else {
      s.send(
          toJson(Message(ErrorResponse{messageId(m), {ErrorCode::kBadRequest, "not a request"}})));
    }
  }

  void onClose(Session&, const CloseReason& reason) override { log_->closed(reason); }

 private:
  std::shared_ptr<ServerLog> log_;
  bool silent_;
};

struct TestServer {
  std::shared_ptr<ServerLog> log = std::make_shared<ServerLog>();
  std::shared_ptr<Listener> listener;

  TestServer(asio::io_context& io, SessionOptions options = {}, bool silent = false) {
    auto l = Listener::create(io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0), options,
                              [log = log, silent](const tcp::endpoint&) {
                                return std::make_shared<TestHandler>(log, silent);
                              });
    REQUIRE(l.ok());
    listener = l.value();
    listener->start();
  }
  ~TestServer() { listener->stop(); }
  std::string port() const { return std::to_string(listener->localEndpoint().port()); }
  unsigned short portNumber() const { return listener->localEndpoint().port(); }
};

template <class T>
struct Waiter {
  std::shared_ptr<std::promise<T>> promise = std::make_shared<std::promise<T>>();
  std::future<T> future = promise->get_future();
  std::function<void(T)> callback() {
    return [p = promise](T v) { p->set_value(std::move(v)); };
  }
  T get() {
    REQUIRE(future.wait_for(kWait) == std::future_status::ready);
    return future.get();
  }
};

std::shared_ptr<ClientConnection> connectClient(IoThread& t, const TestServer& server,
                                                ClientOptions options = {}) {
  auto c = ClientConnection::create(t.io.get_executor(), options);
  Waiter<std::optional<Error>> w;
  c->connect("127.0.0.1", server.port(), w.callback());
  const auto e = w.get();
  REQUIRE_FALSE(e.has_value());
  return c;
}

// A blocking socket playing a raw peer; reads give up after 10 s.
struct RawPeer {
  asio::io_context io;
  tcp::socket socket{io};
  asio::streambuf buf;

  explicit RawPeer(unsigned short port) {
    socket.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    timeval tv{10, 0};
    ::setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  void write(const std::string& bytes) { asio::write(socket, asio::buffer(bytes)); }
  std::string readLine() {
    boost::system::error_code ec;
    const auto n = asio::read_until(socket, buf, '\n', ec);
    REQUIRE_FALSE(ec);
    std::string line(asio::buffers_begin(buf.data()), asio::buffers_begin(buf.data()) + n - 1);
    buf.consume(n);
    return line;
  }
  // Everything until the peer closes; `ec` tells how it closed (eof: cleanly, with a FIN).
  std::string readAll(boost::system::error_code& ec) {
    std::string out(asio::buffers_begin(buf.data()), asio::buffers_end(buf.data()));
    buf.consume(buf.size());
    char chunk[4096];
    for (;;) {
      const auto n = socket.read_some(asio::buffer(chunk), ec);
      out.append(chunk, n);
      if (ec) return out;
    }
  }
};

json errorOf(const std::string& line) {
  auto j = parseJsonLine(line);
  REQUIRE(j.ok());
  REQUIRE(j.value().at("type") == "error");
  return j.value();
}

}  // namespace

TEST_CASE("protocol tcp: hello, register, requests matched by id, long polls", "[protocol][tcp]") {
  IoThread t;
  TestServer server(t.io);
  auto c = connectClient(t, server);

  Waiter<Result<HelloResult>> hello;
  c->hello(Hello{0, "ghostball", 1, "test", ""}, hello.callback());
  auto h = hello.get();
  REQUIRE(h.ok());
  CHECK(h->version == kProtocolVersion);
  CHECK(h->max_line_bytes == std::int64_t(kDefaultMaxLineBytes));
  CHECK(h->id == 1);  // the connection numbers its requests

  Waiter<Result<RegisterAgentResult>> reg;
  c->registerAgent(RegisterAgent{0, "greedy", "pw", "", ""}, reg.callback());
  CHECK(reg.get()->agent_id == 42);
  Waiter<Result<RegisterAgentResult>> bad;
  c->registerAgent(RegisterAgent{0, "greedy", "wrong", "", ""}, bad.callback());
  auto b = bad.get();
  REQUIRE_FALSE(b.ok());
  CHECK(b.error().code == ErrorCode::kBadPassword);
  CHECK(b.error().message == "Bad password");

  // A long poll and a ping in flight together: the ping is answered first, each by its id.
  std::atomic<int> order{0};
  int poll_done = 0, ping_done = 0;
  Waiter<Result<GetShotResult>> poll;
  const auto started = Clock::now();
  c->getShot(GetShot{0, 300}, [&, cb = poll.callback()](Result<GetShotResult> r) {
    poll_done = ++order;
    cb(std::move(r));
  });
  Waiter<Result<PingResult>> ping;
  c->ping([&, cb = ping.callback()](Result<PingResult> r) {
    ping_done = ++order;
    cb(std::move(r));
  });
  CHECK(ping.get().ok());
  auto p = poll.get();
  REQUIRE(p.ok());
  CHECK_FALSE(p->shot.has_value());
  CHECK(Clock::now() - started >= 250ms);
  CHECK(ping_done == 1);
  CHECK(poll_done == 2);

  // Many requests of two kinds in flight at once: each gets its own answer.
  constexpr int kN = 200;
  std::atomic<int> ok{0}, wrong{0};
  std::vector<Waiter<bool>> done(kN);
  for (int i = 0; i < kN; ++i) {
    if (i % 2) {
      c->ping([&, cb = done[i].callback()](Result<PingResult> r) {
        (r.ok() ? ok : wrong)++;
        cb(true);
      });
    } else {
      SubmitShot s;
      s.game_id = 1;
      s.state_id = i;
      s.shot.params.phi = i % 4 ? 10.0 : 400.0;  // every fourth is refused by the "rules"
      c->submitShot(s, [&, i, cb = done[i].callback()](Result<SubmitShotResult> r) {
        const bool expect_ok = i % 4 != 0;
        if (r.ok() == expect_ok && (expect_ok ? r->status == SubmitStatus::kAccepted
                                              : r.error().code == ErrorCode::kBadShotParams)) {
          ++ok;
        } else {
          ++wrong;
        }
        cb(true);
      });
    }
  }
  for (auto& d : done) d.get();
  CHECK(ok == kN);
  CHECK(wrong == 0);
  CHECK(c->lateResponses() == 0);
}

TEST_CASE("protocol tcp: version mismatch, server errors and local validation", "[protocol][tcp]") {
  IoThread t;
  TestServer server(t.io);
  auto c = connectClient(t, server);

  Waiter<Result<HelloResult>> hello;
  c->hello(Hello{0, "ghostball", 2, "", ""}, hello.callback());
  auto h = hello.get();
  REQUIRE_FALSE(h.ok());
  CHECK(h.error().code == ErrorCode::kVersionMismatch);

  Waiter<Result<AdminResult>> admin;
  c->admin(Admin{0, "no_such_command", json::object()}, admin.callback());
  CHECK(admin.get().error().code == ErrorCode::kUnknownCommand);

  // NaN never leaves the process.
  const int before = server.log->messageCount();
  SubmitShot s;
  s.shot.params.v = std::nan("");
  Waiter<Result<SubmitShotResult>> sub;
  c->submitShot(s, sub.callback());
  auto r = sub.get();
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kOutOfRange);
  Waiter<Result<PingResult>> ping;
  c->ping(ping.callback());
  CHECK(ping.get().ok());
  CHECK(server.log->messageCount() == before + 1);  // only the ping arrived

  // A line the server would refuse (its cap is known from hello) fails locally.
  Waiter<Result<HelloResult>> hello2;
  c->hello(Hello{}, hello2.callback());
  REQUIRE(hello2.get().ok());
  Waiter<Result<AdminResult>> big;
  c->admin(Admin{0, "x", json{{"blob", std::string(70'000, 'y')}}}, big.callback());
  CHECK(big.get().error().code == ErrorCode::kLineTooLong);
  Waiter<Result<PingResult>> ping2;
  c->ping(ping2.callback());
  CHECK(ping2.get().ok());
}

TEST_CASE("protocol tcp: pushed notices arrive in order with responses", "[protocol][tcp]") {
  IoThread t;
  TestServer server(t.io);
  auto c = ClientConnection::create(t.io.get_executor());
  std::vector<std::string> events;  // touched on the connection's strand only
  Waiter<bool> notice_seen;
  c->setNoticeHandler([&, cb = notice_seen.callback()](const Message& m) {
    events.emplace_back(messageType(m));
    if (const auto* y = std::get_if<YourTurn>(&m)) {
      CHECK(y->game_id == 1);
      CHECK(y->state_id == 2);
    }
    cb(true);
  });
  Waiter<std::optional<Error>> conn;
  c->connect("127.0.0.1", server.port(), conn.callback());
  REQUIRE_FALSE(conn.get().has_value());
  Waiter<Result<AdminResult>> admin;
  c->admin(Admin{0, "push", json::object()}, [&, cb = admin.callback()](Result<AdminResult> r) {
    events.emplace_back("admin_result");
    cb(std::move(r));
  });
  CHECK(admin.get().ok());
  notice_seen.get();
  REQUIRE(events.size() == 2);
  CHECK(events[0] == "your_turn");
  CHECK(events[1] == "admin_result");
}

TEST_CASE("protocol tcp: a silent peer times out on the server", "[protocol][tcp][deadline]") {
  IoThread t;
  SessionOptions opts;
  opts.read_timeout = 200ms;
  TestServer server(t.io, opts);

  SECTION("silent from the start") {
    RawPeer peer(server.portNumber());
    const auto started = Clock::now();
    boost::system::error_code ec;
    const std::string got = peer.readAll(ec);
    const auto elapsed = Clock::now() - started;
    CHECK(ec == asio::error::eof);  // closed cleanly, after telling us why
    CHECK(elapsed >= 150ms);
    CHECK(elapsed < 5s);
    CHECK(errorOf(got.substr(0, got.find('\n'))).at("error").at("code") == "timeout");
    const auto reason = server.log->waitClose();
    CHECK(reason.cause == CloseCause::kReadTimeout);
  }
  SECTION("trickling bytes without ever finishing a line") {
    RawPeer peer(server.portNumber());
    for (int i = 0; i < 12 && !server.log->anyClosed(); ++i) {
      boost::system::error_code ec;
      asio::write(peer.socket, asio::buffer("{", 1), ec);
      std::this_thread::sleep_for(50ms);
    }
    CHECK(server.log->waitClose().cause == CloseCause::kReadTimeout);
  }
  SECTION("a live peer that keeps sending lines is not timed out") {
    RawPeer peer(server.portNumber());
    for (int i = 0; i < 6; ++i) {
      peer.write("{\"type\":\"ping\",\"id\":" + std::to_string(i) + "}\n");
      CHECK(peer.readLine() == "{\"id\":" + std::to_string(i) + ",\"type\":\"ping_result\"}");
      std::this_thread::sleep_for(100ms);  // 600 ms in all, 3× the read timeout
    }
    CHECK_FALSE(server.log->anyClosed());
  }
}

TEST_CASE("protocol tcp: a silent server — request deadlines and the idle deadline",
          "[protocol][tcp][deadline]") {
  IoThread t;
  TestServer server(t.io, SessionOptions{}, /*silent=*/true);
  ClientOptions copts;
  copts.request_timeout = 200ms;
  copts.keepalive_interval = 100ms;
  copts.idle_timeout = 600ms;
  auto c = ClientConnection::create(t.io.get_executor(), copts);
  Waiter<CloseReason> closed;
  c->setCloseHandler(closed.callback());
  Waiter<std::optional<Error>> conn;
  c->connect("127.0.0.1", server.port(), conn.callback());
  REQUIRE_FALSE(conn.get().has_value());

  const auto started = Clock::now();
  Waiter<Result<PingResult>> ping;
  c->ping(ping.callback());
  auto r = ping.get();
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kTimeout);
  CHECK(Clock::now() - started >= 180ms);

  // A long poll outlives the request timeout (its deadline is wait_ms + request_timeout), but
  // not the connection's idle deadline.
  Waiter<Result<GetShotResult>> poll;
  c->getShot(GetShot{0, 5000}, poll.callback());
  const auto reason = closed.get();
  CHECK(reason.cause == CloseCause::kReadTimeout);
  auto p = poll.get();
  REQUIRE_FALSE(p.ok());
  CHECK(p.error().code == ErrorCode::kTimeout);
  CHECK(Clock::now() - started < 5s);
  CHECK_FALSE(c->connected());
  // The server heard the keep-alive pings while the agent was waiting.
  CHECK(server.log->messageCount() >= 3);
}

TEST_CASE("protocol tcp: a peer that disconnects mid-line", "[protocol][tcp]") {
  IoThread t;
  TestServer server(t.io);
  {
    RawPeer peer(server.portNumber());
    peer.write("{\"type\":\"ping\",\"id\":1}\n");
    CHECK(peer.readLine() == R"({"id":1,"type":"ping_result"})");
    peer.write("{\"type\":\"pi");
    peer.socket.close();
  }
  const auto reason = server.log->waitClose();
  CHECK(reason.cause == CloseCause::kPeerClosed);
  CHECK(reason.partial_line_bytes == 11);
  CHECK_THAT(reason.message, Catch::Matchers::Contains("mid-line"));
  CHECK(server.log->messageCount() == 1);

  // The server keeps serving others.
  auto c = connectClient(t, server);
  Waiter<Result<PingResult>> ping;
  c->ping(ping.callback());
  CHECK(ping.get().ok());
}

TEST_CASE("protocol tcp: a line over the cap is answered, then the connection closes",
          "[protocol][tcp]") {
  IoThread t;
  TestServer server(t.io);
  RawPeer peer(server.portNumber());
  peer.write("{\"type\":\"ping\",\"id\":1}\n");
  CHECK(peer.readLine() == R"({"id":1,"type":"ping_result"})");
  std::string huge = R"({"type":"admin","id":2,"command":"x","args":{"blob":")";
  huge += std::string(100 * 1024, 'z') + "\"}}\n";
  peer.write(huge);
  boost::system::error_code ec;
  const std::string got = peer.readAll(ec);
  CHECK(ec == asio::error::eof);  // a FIN after the error line, not a reset
  const auto err = errorOf(got.substr(0, got.find('\n')));
  CHECK(err.at("error").at("code") == "line_too_long");
  CHECK(err.at("id").is_null());
  CHECK(server.log->waitClose().cause == CloseCause::kLineTooLong);
  CHECK(server.log->messageCount() == 1);
}

TEST_CASE("protocol tcp: bad lines get errors and the connection lives on", "[protocol][tcp]") {
  IoThread t;
  SessionOptions opts;
  opts.max_bad_lines = 4;
  TestServer server(t.io, opts);
  RawPeer peer(server.portNumber());
  peer.write("not json\n");
  peer.write("{\"type\":\"nope\",\"id\":5}\n");
  peer.write("\xff\xfe\n");
  peer.write("{\"type\":\"get_shot\",\"id\":6,\"wait_ms\":1e400}\n");
  peer.write("{\"type\":\"ping\",\"id\":7}\n");
  const auto e1 = errorOf(peer.readLine());
  CHECK(e1.at("error").at("code") == "bad_json");
  CHECK(e1.at("id").is_null());
  const auto e2 = errorOf(peer.readLine());
  CHECK(e2.at("error").at("code") == "unknown_type");
  CHECK(e2.at("id") == 5);  // a parsable line's id is echoed
  CHECK(errorOf(peer.readLine()).at("error").at("code") == "bad_encoding");
  CHECK(errorOf(peer.readLine()).at("error").at("code") == "out_of_range");
  CHECK(peer.readLine() == R"({"id":7,"type":"ping_result"})");

  // Four undecodable lines in a row end the connection.
  for (int i = 0; i < 4; ++i) peer.write("garbage\n");
  boost::system::error_code ec;
  const std::string rest = peer.readAll(ec);
  CHECK(ec == asio::error::eof);
  CHECK(rest.find("bad lines in a row") != std::string::npos);
  CHECK(server.log->waitClose().cause == CloseCause::kTooManyBadLines);
}

TEST_CASE("protocol tcp: a peer that never reads hits the write deadline or the queue cap",
          "[protocol][tcp][deadline]") {
  IoThread t;
  SessionOptions opts;
  CloseCause expected = CloseCause::kWriteTimeout;
  SECTION("write deadline") {
    opts.write_timeout = 300ms;
    opts.max_write_queue_bytes = 256u << 20;
  }
  SECTION("queue cap") {
    opts.write_timeout = 10s;
    opts.max_write_queue_bytes = 8u << 20;
    expected = CloseCause::kWriteQueueFull;
  }
  TestServer server(t.io, opts);
  RawPeer peer(server.portNumber());
  const auto started = Clock::now();
  peer.write(R"({"type":"admin","id":1,"command":"flood","args":{"count":64,"bytes":1048576}})"
             "\n");
  // ...and never read.
  const auto reason = server.log->waitClose();
  CHECK(reason.cause == expected);
  CHECK(Clock::now() - started < 5s);
}

TEST_CASE("protocol tcp: close, reconnect and connect failures", "[protocol][tcp]") {
  IoThread t;
  TestServer server(t.io);
  auto c = ClientConnection::create(t.io.get_executor());
  // The close hook may run after this test's body (the final close drains on the io thread),
  // so it owns what it touches.
  struct Closes {
    std::mutex m;
    std::vector<CloseReason> reasons;
    std::promise<void> first;
  };
  auto closes = std::make_shared<Closes>();
  c->setCloseHandler([closes](const CloseReason& r) {
    std::lock_guard<std::mutex> lock(closes->m);
    closes->reasons.push_back(r);
    if (closes->reasons.size() == 1) closes->first.set_value();
  });

  Waiter<std::optional<Error>> conn;
  c->connect("127.0.0.1", server.port(), conn.callback());
  REQUIRE_FALSE(conn.get().has_value());
  CHECK(c->connected());
  Waiter<std::optional<Error>> again;
  c->connect("127.0.0.1", server.port(), again.callback());
  CHECK(again.get()->code == ErrorCode::kBusy);

  // The server drops us: the close hook runs, then the same object reconnects.
  Waiter<Result<AdminResult>> kick;
  c->admin(Admin{0, "kick", json::object()}, kick.callback());
  CHECK(kick.get().ok());
  REQUIRE(closes->first.get_future().wait_for(kWait) == std::future_status::ready);
  {
    std::lock_guard<std::mutex> lock(closes->m);
    CHECK(closes->reasons.at(0).cause == CloseCause::kPeerClosed);
  }
  Waiter<std::optional<Error>> reconn;
  c->connect("127.0.0.1", server.port(), reconn.callback());
  REQUIRE_FALSE(reconn.get().has_value());
  Waiter<Result<PingResult>> ping;
  c->ping(ping.callback());
  CHECK(ping.get().ok());

  // A local close cancels what is pending.
  Waiter<Result<GetShotResult>> poll;
  c->getShot(GetShot{0, 5000}, poll.callback());
  Waiter<Result<PingResult>> ping2;
  c->ping(ping2.callback());
  CHECK(ping2.get().ok());  // the long poll is surely on the server now
  c->close();
  auto p = poll.get();
  REQUIRE_FALSE(p.ok());
  CHECK(p.error().code == ErrorCode::kCancelled);
  Waiter<Result<PingResult>> ping3;
  c->ping(ping3.callback());
  CHECK(ping3.get().error().code == ErrorCode::kConnectionClosed);

  // Nothing listening on a port: connect_failed.
  unsigned short dead_port;
  {
    asio::io_context io;
    tcp::acceptor a(io, tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
    dead_port = a.local_endpoint().port();
  }
  auto d = ClientConnection::create(t.io.get_executor());
  Waiter<std::optional<Error>> fail;
  d->connect("127.0.0.1", std::to_string(dead_port), fail.callback());
  const auto e = fail.get();
  REQUIRE(e.has_value());
  CHECK(e->code == ErrorCode::kConnectFailed);
}

TEST_CASE("protocol client: backoff grows to its cap with jitter", "[protocol]") {
  Backoff b(100ms, 1000ms, 42);
  for (int i = 0; i < 40; ++i) {
    const auto d = b.next();
    const auto ceiling = std::min<std::int64_t>(1000, 100LL << std::min(i, 20));
    CHECK(d.count() >= 0);
    CHECK(d.count() <= ceiling);
  }
  CHECK(b.attempts() == 40);
  b.reset();
  CHECK(b.next() <= 100ms);
}
