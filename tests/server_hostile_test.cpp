// Hostile clients against a real in-process server over loopback TCP (issue 15, deliverables 5
// and 7): each case is an attack that hurt the server before the work per client was bounded.
// Attackers connect from 127.0.0.2, the legitimate agents from 127.0.0.1. Loops are bounded;
// the time limits are generous multiples of what the legitimate work takes alone.
#include <catch2/catch.hpp>

#include <atomic>
#include <thread>
#include <vector>

#include "hostile_support.h"
#include "tests/support/bot.h"

using namespace server_test;
using namespace hostile;
using namespace ghostball;
using nlohmann::json;

namespace {

struct Legit {
  IoThread io;
  std::vector<std::shared_ptr<server::Bot>> bots;
  ~Legit() {
    for (auto& b : bots) b->stop();
  }
  void play(std::uint16_t port, const std::string& a, const std::string& b) {
    for (const auto& name : {a, b}) {
      server::BotOptions o;
      o.port = std::to_string(port);
      o.name = name;
      o.password = "pw";
      o.seed = name.size();
      bots.push_back(server::Bot::create(io.io.get_executor(), o));
      bots.back()->start();
    }
  }
};

std::string status(server::Server& s, std::int64_t match) {
  auto r = s.admin("match_status", json{{"match_id", match}});
  return r ? r.value()["status"].get<std::string>() : std::string("?");
}

bool waitFinished(server::Server& s, std::int64_t match, std::chrono::seconds limit) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < until) {
    if (status(s, match) == "finished") return true;
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

std::int64_t createMatch(server::Server& s, const std::string& a, const std::string& b, int games) {
  // New agents get the legitimate bots' password (no agent is claimable).
  auto r = s.admin("create_match", json{{"agents", {a, b}},
                                        {"games", games},
                                        {"clock", 30},
                                        {"seed", 3},
                                        {"credentials", {{a, "pw"}, {b, "pw"}}}});
  REQUIRE(r.ok());
  return r.value()["match_id"].get<std::int64_t>();
}

std::string hello() {
  return R"({"type":"hello","id":1,"protocol":"ghostball","version":1})";
}

std::string registerLine(int id, const std::string& name, const std::string& password) {
  return json{{"type", "register_agent"}, {"id", id},     {"name", name},
              {"password", password},     {"owner", "x"}, {"config", ""}}
             .dump() +
         "\n";
}

std::string adminLine(int id, const std::string& command, json args) {
  return json{{"type", "admin"}, {"id", id}, {"command", command}, {"args", std::move(args)}}
             .dump() +
         "\n";
}

}  // namespace

TEST_CASE(
    "hostile: a burst of bad register_agents is refused without hashing and does not "
    "stall a match",
    "[hostile]") {
  auto o = serverOptions(tempDb("hostile-register"));
  o.kdf = server::KdfCost::interactive();  // the real cost: ~0.2 s per check
  server::Server s(o);
  quietLogs();
  REQUIRE_FALSE(s.start());
  {
    IoThread vio;
    SyncClient victim(vio, s.port());
    REQUIRE(victim.login("victim", "right") != 0);
  }
  const auto match = createMatch(s, "legit1", "legit2", 3);
  Legit legit;
  legit.play(s.port(), "legit1", "legit2");

  // 8 connections x 12 pipelined wrong passwords for the victim: 96 Argon2 checks (~19 s of a
  // core) if each were run.
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<int> fds;
  for (int c = 0; c < 8; ++c) {
    const int fd = connectFrom("127.0.0.2", s.port());
    REQUIRE(fd >= 0);
    std::string burst = hello() + "\n";
    for (int i = 0; i < 12; ++i)
      burst += registerLine(10 + i, "victim", "guess" + std::to_string(c * 100 + i));
    REQUIRE(sendAll(fd, burst));
    fds.push_back(fd);
  }
  int bad_password = 0, refused = 0, answers = 0;
  for (int fd : fds) {
    readLine(fd);  // hello_result
    for (int i = 0; i < 12; ++i) {
      const auto line = readLine(fd);
      if (line.empty()) break;
      ++answers;
      const auto code = errorCode(json::parse(line));
      if (code == "bad_password") ++bad_password;
      if (code == "overloaded") ++refused;
    }
    ::close(fd);
  }
  const double burst_s = secondsSince(t0);
  CHECK(answers == 96);
  CHECK(bad_password + refused == 96);
  CHECK(bad_password <= 3);  // the rest never reached Argon2
  CHECK(burst_s < 3.0);
  // The match meanwhile: three random games take well under a second alone.
  CHECK(waitFinished(s, match, 10s));
  CHECK(secondsSince(t0) < 10.0);
  // The real owner is locked out for at most the per-agent cap (2 s) from 127.0.0.1.
  std::this_thread::sleep_for(2100ms);
  IoThread io;
  SyncClient owner(io, s.port());
  CHECK(owner.login("victim", "right") != 0);
  s.stop();
}

TEST_CASE("hostile: an idle unregistered connection is closed at the register deadline",
          "[hostile]") {
  auto o = serverOptions(tempDb("hostile-deadline"));
  o.register_deadline = 300ms;
  server::Server s(o);
  quietLogs();
  REQUIRE_FALSE(s.start());
  const int fd = connectFrom("127.0.0.2", s.port(), 3s);
  REQUIRE(fd >= 0);
  REQUIRE(sendAll(fd, hello() + "\n"));
  CHECK(json::parse(readLine(fd))["type"] == "hello_result");
  const auto t0 = std::chrono::steady_clock::now();
  // Pings keep the line timeout at bay, not the register deadline.
  REQUIRE(sendAll(fd, R"({"type":"ping","id":2})"
                      "\n"));
  CHECK(json::parse(readLine(fd))["type"] == "ping_result");
  const auto closing = readLine(fd);
  REQUIRE_FALSE(closing.empty());
  CHECK(errorCode(json::parse(closing)) == "timeout");
  CHECK(readLine(fd).empty());  // EOF
  CHECK(secondsSince(t0) < 2.0);
  ::close(fd);
  s.stop();
}

TEST_CASE("hostile: an admin session outlives the register deadline", "[hostile]") {
  auto o = serverOptions(tempDb("hostile-admin-deadline"));
  o.register_deadline = 300ms;
  server::Server s(o);
  quietLogs();
  REQUIRE_FALSE(s.start());
  const int fd = connectFrom("127.0.0.2", s.port(), 3s);
  REQUIRE(fd >= 0);
  REQUIRE(sendAll(fd, json{{"type", "hello"},
                           {"id", 1},
                           {"protocol", "ghostball"},
                           {"version", 1},
                           {"admin_token", s.adminToken()}}
                              .dump() +
                          "\n"));
  CHECK(json::parse(readLine(fd))["type"] == "hello_result");
  // Past the deadline (what closes an unregistered agent's connection) it still answers.
  std::this_thread::sleep_for(900ms);
  REQUIRE(sendAll(fd, R"({"type":"ping","id":2})"
                      "\n"));
  CHECK(json::parse(readLine(fd))["type"] == "ping_result");
  ::close(fd);
  s.stop();
}

TEST_CASE("hostile: an idle-socket flood from one address does not lock out an agent",
          "[hostile]") {
  auto o = serverOptions(tempDb("hostile-idle"));
  o.connections.per_address = 32;
  o.connections.total = 128;
  server::Server s(o);
  quietLogs();
  REQUIRE_FALSE(s.start());
  std::vector<int> fds;
  for (int i = 0; i < 300; ++i) {
    const int fd = connectFrom("127.0.0.2", s.port(), 1s);
    if (fd >= 0) fds.push_back(fd);
  }
  CHECK(fds.size() == 300);  // the kernel accepts them all; the server keeps 32
  IoThread io;
  SyncClient agent(io, s.port());
  REQUIRE_FALSE(agent.connect_error);
  CHECK(agent.login("legit", "pw") != 0);
  // The 33rd connection from the flooding address was told why and closed.
  const auto refused = readLine(fds.back());
  CHECK(errorCode(json::parse(refused.empty() ? "{}" : refused)) == "overloaded");
  for (int fd : fds) ::close(fd);
  s.stop();
}

TEST_CASE(
    "hostile: a connection pipelining export_game without reading is cut, memory stays "
    "bounded",
    "[hostile]") {
  auto o = serverOptions(tempDb("hostile-pipeline"));
  o.session.write_timeout = 1s;
  server::Server s(o);
  quietLogs();
  REQUIRE_FALSE(s.start());
  const auto match = createMatch(s, "p1", "p2", 1);
  {
    Legit legit;
    legit.play(s.port(), "p1", "p2");
    REQUIRE(waitFinished(s, match, 20s));
  }
  auto exported = s.admin("export_game", json{{"game_id", 1}});
  REQUIRE(exported.ok());
  const std::size_t game_bytes = exported.value().dump().size();
  const std::size_t rss0 = rssBytes();

  // 8 clients sending export_game requests for as long as the server takes them, none of
  // them reading: without bounds, GB of answers.
  std::vector<std::thread> attackers;
  std::atomic<int> cut{0};
  for (int c = 0; c < 8; ++c) {
    attackers.emplace_back([&] {
      const int fd = connectFrom("127.0.0.2", s.port(), 2s);
      if (fd < 0) return;
      std::string batch;
      for (int i = 0; i < 200; ++i)
        batch += adminLine(100 + i, "export_game", json{{"game_id", 1}});
      sendAll(fd, hello() + "\n");
      const auto until = std::chrono::steady_clock::now() + 10s;
      // Until a send blocks for 2 s (the server stopped reading) or the connection fails.
      while (std::chrono::steady_clock::now() < until && sendAll(fd, batch)) {
      }
      std::this_thread::sleep_for(1500ms);  // still not reading: the write deadline (1 s) passes
      // Now read: a connection the server cut ends after what the kernel had buffered.
      std::size_t got = 0;
      char buf[65536];
      const auto until2 = std::chrono::steady_clock::now() + 8s;
      while (std::chrono::steady_clock::now() < until2) {
        const auto n = ::recv(fd, buf, sizeof buf, 0);
        if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) {
          ++cut;
          break;
        }
        if (n > 0) got += static_cast<std::size_t>(n);
      }
      ::close(fd);
    });
  }
  std::size_t peak = rss0;
  for (int i = 0; i < 200; ++i) {
    peak = std::max(peak, rssBytes());
    std::this_thread::sleep_for(50ms);
  }
  for (auto& t : attackers) t.join();
  peak = std::max(peak, rssBytes());
  CHECK(cut.load() == 8);
  INFO("export " << game_bytes << " bytes, RSS " << (rss0 >> 20) << " -> " << (peak >> 20)
                 << " MiB");
  CHECK(peak < rss0 + (96u << 20));
  // And the server still serves.
  IoThread io;
  SyncClient agent(io, s.port());
  CHECK(agent.login("after", "pw") != 0);
  s.stop();
}

// At the cap the server stops reading the connection: the rest wait in the socket and are served
// in turn (nothing refused, nothing parsed ahead).
TEST_CASE("hostile: requests in flight per connection are capped, the rest wait unread",
          "[hostile]") {
  auto o = serverOptions(tempDb("hostile-inflight"));
  o.max_in_flight = 4;
  server::Server s(o);
  quietLogs();
  REQUIRE_FALSE(s.start());
  const int fd = connectFrom("127.0.0.2", s.port());
  REQUIRE(fd >= 0);
  // An admin session (the token in its hello): 40 pipelined admin requests, all of them served.
  std::string lines = json{{"type", "hello"},
                           {"id", 1},
                           {"protocol", "ghostball"},
                           {"version", 1},
                           {"admin_token", s.adminToken()}}
                          .dump() +
                      "\n";
  for (int i = 0; i < 40; ++i) lines += adminLine(10 + i, "results", json::object());
  REQUIRE(sendAll(fd, lines));
  readLine(fd);
  int overloaded = 0, answered = 0;
  for (int i = 0; i < 40; ++i) {
    const auto line = readLine(fd);
    if (line.empty()) break;
    ++answered;
    if (errorCode(json::parse(line)) == "overloaded") ++overloaded;
  }
  CHECK(answered == 40);
  CHECK(overloaded == 0);
  ::close(fd);
  s.stop();
}

TEST_CASE(
    "hostile: a big create_tournament does not stall a running match, over 64 agents is "
    "bad_request",
    "[hostile]") {
  server::Server s(serverOptions(tempDb("hostile-tournament")));
  quietLogs();
  REQUIRE_FALSE(s.start());
  std::vector<std::string> names;
  for (int i = 0; i < 65; ++i) {
    std::string name = "t";  // appended, not "t" + ...: GCC 12 warns falsely on that
    name += std::to_string(i);
    names.push_back(std::move(name));
  }
  auto too_big = s.admin("create_tournament", json{{"agents", names}, {"games", 1}});
  REQUIRE_FALSE(too_big.ok());
  CHECK(too_big.error().code == protocol::ErrorCode::kBadRequest);

  const auto match = createMatch(s, "m1", "m2", 4);
  Legit legit;
  legit.play(s.port(), "m1", "m2");
  names.pop_back();  // 64 agents: 2016 matches
  const auto t0 = std::chrono::steady_clock::now();
  std::thread admin([&] {
    auto r = s.admin("create_tournament", json{{"agents", names}, {"games", 1}});
    CHECK(r.ok());
  });
  const bool finished = waitFinished(s, match, 20s);
  const double match_s = secondsSince(t0);
  admin.join();
  CHECK(finished);
  CHECK(match_s < 8.0);
  s.stop();
}

TEST_CASE("hostile: a graceful stop does not wait for queued password checks", "[hostile]") {
  auto o = serverOptions(tempDb("hostile-stop"));
  o.kdf = server::KdfCost::interactive();
  server::Server s(o);
  quietLogs();
  REQUIRE_FALSE(s.start());
  // New agents (no backoff applies) from several connections: 1 check running, 16 queued.
  std::vector<int> fds;
  for (int c = 0; c < 4; ++c) {
    const int fd = connectFrom("127.0.0.2", s.port());
    REQUIRE(fd >= 0);
    std::string lines = hello() + "\n";
    for (int i = 0; i < 5; ++i)
      lines += registerLine(10 + i, "new" + std::to_string(c * 10 + i), "p");
    REQUIRE(sendAll(fd, lines));
    fds.push_back(fd);
  }
  std::this_thread::sleep_for(100ms);
  const auto t0 = std::chrono::steady_clock::now();
  s.stop();
  CHECK(secondsSince(t0) < 1.5);  // 17 checks in a row would take > 3 s
  for (int fd : fds) ::close(fd);
}

// A client that keeps sending requests the server must refuse (here admin without the token) is
// cut after 16 in a row, and its address is refused at accept for a moment: reconnecting at once
// to send more costs an accept, not a session and its parsing (flood_bench's export_game
// pipeliners: 27x a match's time before, about 1x after). Other addresses are served.
TEST_CASE("hostile: refused requests in a row cut the connection and hold off its address",
          "[hostile]") {
  server::Server s(serverOptions(tempDb("hostile-refused")));
  quietLogs();
  REQUIRE_FALSE(s.start());
  const int fd = connectFrom("127.0.0.2", s.port());
  REQUIRE(fd >= 0);
  std::string lines = hello() + "\n";
  for (int i = 0; i < 40; ++i) lines += adminLine(10 + i, "export_game", json{{"game_id", 1}});
  REQUIRE(sendAll(fd, lines));
  int forbidden = 0, answers = 0;
  readLine(fd);  // hello_result
  for (std::string line; !(line = readLine(fd)).empty();) {
    ++answers;
    if (errorCode(json::parse(line)) == "forbidden") ++forbidden;
  }
  ::close(fd);
  CHECK(forbidden == 16);    // then the connection closed
  CHECK(answers == 16 + 1);  // and the last line says why (overloaded)
  // The same address at once: refused at accept (an overloaded line, then the close).
  const int again = connectFrom("127.0.0.2", s.port());
  REQUIRE(again >= 0);
  sendAll(again, hello() + "\n");
  const std::string refused = readLine(again);
  ::close(again);
  CHECK(errorCode(json::parse(refused.empty() ? std::string("{}") : refused)) == "overloaded");
  // Another address is served as usual.
  const int other = connectFrom("127.0.0.1", s.port());
  REQUIRE(other >= 0);
  REQUIRE(sendAll(other, hello() + "\n"));
  CHECK(json::parse(readLine(other)).value("type", "") == "hello_result");
  ::close(other);
  s.stop();
}
