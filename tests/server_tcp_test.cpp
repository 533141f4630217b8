// The reference server over real loopback TCP (no mocks): an in-process ghostball_server, the
// agents' ClientConnection as the client, raw sockets for bytes a client would never send, and
// the scripted Bot for whole games. Short clocks keep each case fast; no timing assertions.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include <spdlog/spdlog.h>

#include "server-sim/server.h"
#include "server_options_support.h"
#include "server_test_support.h"
#include "tests/support/bot.h"

using namespace server_test;
using namespace ghostball;
using ghostball::server::Bot;
using ghostball::server::BotBehaviour;
using ghostball::server::BotOptions;
using nlohmann::json;

namespace {

std::shared_ptr<Bot> bot(IoThread& io, std::uint16_t port, const std::string& name,
                         BotBehaviour b = BotBehaviour::kRandom, std::uint64_t seed = 1) {
  BotOptions o;
  o.port = std::to_string(port);
  o.name = name;
  o.behaviour = b;
  o.seed = seed;
  o.password = "pw";
  auto p = Bot::create(io.io.get_executor(), o);
  p->start();
  return p;
}

SubmitShot breakShot(const PendingShot& p) {
  SubmitShot s;
  s.game_id = p.game_id;
  s.state_id = p.state_id;
  s.shot.cue_x = 0.5;
  s.shot.cue_y = 1.8;
  s.shot.params = {0.0, 0.0, 10.0, 270.0, 5.0};
  return s;
}

}  // namespace

TEST_CASE("server: hello, register, wrong password, stages", "[server][tcp]") {
  TestServer ts("login");
  IoThread io;
  SyncClient a(io, ts.port());
  REQUIRE_FALSE(a.connect_error);
  // Before hello, a request is refused.
  auto early = a.registerAgent("alice");
  REQUIRE_FALSE(early.ok());
  CHECK(early.error().code == ErrorCode::kHelloRequired);
  REQUIRE(a.hello().ok());
  auto g = a.getShot();
  REQUIRE_FALSE(g.ok());
  CHECK(g.error().code == ErrorCode::kNotRegistered);
  auto r1 = a.registerAgent("alice", "right");
  REQUIRE(r1.ok());
  // Logging in again with the right password gives the same agent.
  SyncClient b(io, ts.port());
  REQUIRE(b.hello().ok());
  auto r2 = b.registerAgent("alice", "right");
  REQUIRE(r2.ok());
  CHECK(r2->agent_id == r1->agent_id);
  SyncClient c(io, ts.port());
  REQUIRE(c.hello().ok());
  auto bad = c.registerAgent("alice", "wrong");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().code == ErrorCode::kBadPassword);
  // Nothing pending: an empty answer, also after a short long poll.
  auto none = a.getShot(50);
  REQUIRE(none.ok());
  CHECK_FALSE(none->shot.has_value());
}

TEST_CASE("server: bad input gets its error code and the connection keeps serving",
          "[server][tcp]") {
  TestServer ts("badinput");
  RawClient raw(ts.port());
  CHECK(errorCode(raw.request("{not json")) == "bad_json");
  CHECK(errorCode(raw.request(R"({"type":"hello","id":1,"protocol":"ghostball","version":1})")) ==
        "(no error)");
  CHECK(errorCode(raw.request(R"({"type":"get_shots","id":2})")) == "unknown_type");
  CHECK(errorCode(raw.request(R"({"type":"get_shot","id":3})")) == "not_registered");
  auto reg = raw.request(
      R"({"type":"register_agent","id":4,"name":"raw","password":"pw","owner":"","config":""})");
  REQUIRE(reg.value("type", "") == "register_agent_result");
  // Huge parameters are refused by the protocol layer before they reach the physics.
  CHECK(errorCode(raw.request(
            R"({"type":"submit_shot","id":5,"game_id":1,"state_id":1,"a":0,"b":0,"theta":10,)"
            R"("phi":1e300,"v":2,"cue_x":0,"cue_y":0,"ball":16,"pocket":6,"decision":0,)"
            R"("time_spent":0})")) == "out_of_range");
  CHECK(errorCode(raw.request(
            R"({"type":"submit_shot","id":6,"game_id":99,"state_id":1,"a":0,"b":0,"theta":10,)"
            R"("phi":1,"v":2,"cue_x":0,"cue_y":0,"ball":16,"pocket":6,"decision":0,)"
            R"("time_spent":0})")) == "no_such_shot");
  auto ping = raw.request(R"({"type":"ping","id":7})");
  CHECK(ping.value("type", "") == "ping_result");
  // An over-long line: line_too_long, then the server closes this connection...
  raw.send(std::string(200'000, 'x') + "\n");
  CHECK(errorCode(json::parse(raw.readLine())) == "line_too_long");
  // ...and keeps serving everyone else.
  IoThread io;
  SyncClient other(io, ts.port());
  CHECK(other.login("other") != 0);
}

TEST_CASE("server: NaN parameters never leave the client", "[server][tcp]") {
  TestServer ts("nan");
  IoThread io;
  SyncClient a(io, ts.port());
  REQUIRE(a.login("nan") != 0);
  SubmitShot s;
  s.game_id = 1;
  s.state_id = 1;
  s.shot.params.v = std::numeric_limits<double>::quiet_NaN();
  auto r = a.submit(s);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == ErrorCode::kOutOfRange);
}

TEST_CASE("server: someone else's game, stale state, bad params, resubmission", "[server][tcp]") {
  TestServer ts("foreign");
  IoThread io;
  SyncClient a(io, ts.port()), b(io, ts.port()), c(io, ts.port());
  const auto ida = a.login("a"), idb = b.login("b"), idc = c.login("c");
  REQUIRE(ida != 0);
  REQUIRE(idb != 0);
  REQUIRE(idc != 0);
  ts.match({{"agents", {"a", "b"}}, {"games", 1}, {"noise", "1"}, {"clock", 0}});
  auto pa = a.getShot(5000);
  REQUIRE(pa.ok());
  REQUIRE(pa->shot.has_value());
  const PendingShot p = *pa->shot;
  CHECK(p.state.turn_type == rules::TurnType::kBreak);
  CHECK(p.noise_info == "1");
  // b is in the game but it is not b's turn; c is not in the game at all.
  auto rb = b.submit(breakShot(p));
  REQUIRE_FALSE(rb.ok());
  CHECK(rb.error().code == ErrorCode::kNotYourGame);
  auto rc = c.submit(breakShot(p));
  REQUIRE_FALSE(rc.ok());
  CHECK(rc.error().code == ErrorCode::kNotYourGame);
  // c sees nothing of a's game.
  auto gc = c.getShot();
  REQUIRE(gc.ok());
  CHECK_FALSE(gc->shot.has_value());
  // A stale state id.
  auto stale = breakShot(p);
  stale.state_id = p.state_id + 1000;
  auto rs = a.submit(stale);
  REQUIRE_FALSE(rs.ok());
  CHECK(rs.error().code == ErrorCode::kStaleState);
  // Behind the head string on the break: SR_BAD_PARAMS, the state stays pending.
  auto low = breakShot(p);
  low.shot.cue_y = 1.0;
  auto rl = a.submit(low);
  REQUIRE_FALSE(rl.ok());
  CHECK(rl.error().code == ErrorCode::kBadShotParams);
  // A physically impossible shot (theta 70 is rejected by the preconditions): resubmit.
  auto steep = breakShot(p);
  steep.shot.params.theta = 70.0;
  auto ri = a.submit(steep);
  REQUIRE(ri.ok());
  CHECK(ri->status == SubmitStatus::kShotImpossibleResubmit);
  auto again = a.getShot();
  REQUIRE(again.ok());
  REQUIRE(again->shot.has_value());
  CHECK(again->shot->state_id == p.state_id);
  // A real break is accepted; the old state id is stale afterwards.
  auto ok = a.submit(breakShot(p));
  REQUIRE(ok.ok());
  CHECK(ok->status == SubmitStatus::kAccepted);
  auto after = a.submit(breakShot(p));
  REQUIRE_FALSE(after.ok());
  CHECK(after.error().code == ErrorCode::kStaleState);
}

TEST_CASE("server: long poll, your_turn, concession ends the game", "[server][tcp]") {
  TestServer ts("concede");
  IoThread io;
  SyncClient a(io, ts.port()), b(io, ts.port());
  const auto ida = a.login("a"), idb = b.login("b");
  REQUIRE(ida != 0);
  REQUIRE(idb != 0);
  // a's long poll is answered when the match is created.
  auto pending = std::async(std::launch::async, [&] { return a.getShot(10'000); });
  std::this_thread::sleep_for(50ms);
  const auto mid = ts.match({{"agents", {"a", "b"}}, {"games", 2}, {"clock", 60}});
  auto pa = pending.get();
  REQUIRE(pa.ok());
  REQUIRE(pa->shot.has_value());
  CHECK(pa->shot->clocks.time_left <= 60.0);
  SubmitShot concede;
  concede.game_id = pa->shot->game_id;
  concede.state_id = pa->shot->state_id;
  concede.shot.decision = rules::Decision::kConcede;
  auto r = a.submit(concede);
  REQUIRE(r.ok());
  CHECK(r->status == SubmitStatus::kAccepted);
  auto ended = b.waitEnded(pa->shot->game_id);
  REQUIRE(ended.has_value());
  CHECK(ended->won);
  CHECK(ended->end_reason == rules::EndReason::kConceded);
  // Game 2: b breaks (alternating breaks), and was told so.
  auto pb = b.getShot(5000);
  REQUIRE(pb.ok());
  REQUIRE(pb->shot.has_value());
  CHECK(pb->shot->state.turn_type == rules::TurnType::kBreak);
  concede.game_id = pb->shot->game_id;
  concede.state_id = pb->shot->state_id;
  REQUIRE(b.submit(concede).ok());
  REQUIRE(ts.waitFinished(mid));
  auto res = ts.server.admin("results", json{{"match_id", mid}});
  REQUIRE(res.ok());
  for (const auto& row : res.value()["agents"]) {
    CHECK(row["games"] == 2);
    CHECK(row["wins"] == 1);
  }
  // A submission to a finished game is refused as terminal.
  auto late = a.submit(concede);
  REQUIRE_FALSE(late.ok());
  CHECK(late.error().code == ErrorCode::kTerminalState);
}

TEST_CASE("server: a client that never answers loses on time, others keep playing",
          "[server][tcp]") {
  TestServer ts("timeout");
  IoThread io;
  const auto slow = ts.match({{"agents", {"silent", "r1"}}, {"games", 1}, {"clock", 0.5}});
  const auto busy = ts.match({{"agents", {"r2", "r3"}}, {"games", 1}, {"clock", 600}});
  auto s = bot(io, ts.port(), "silent", BotBehaviour::kSilent);
  auto r1 = bot(io, ts.port(), "r1");
  auto r2 = bot(io, ts.port(), "r2", BotBehaviour::kRandom, 2);
  auto r3 = bot(io, ts.port(), "r3", BotBehaviour::kRandom, 3);
  REQUIRE(ts.waitFinished(slow));
  auto st = ts.status(slow);
  CHECK(st["game_list"][0]["end_reason"] == 3);
  CHECK(st["game_list"][0]["winner"] == r1->stats().agent_id);
  REQUIRE(ts.waitFinished(busy));
  CHECK(ts.status(busy)["game_list"][0]["end_reason"].get<int>() != 3);
  for (auto& b : {s, r1, r2, r3}) b->stop();
}

TEST_CASE("server: a client that disconnects mid-turn loses on time", "[server][tcp]") {
  TestServer ts("disconnect");
  IoThread io;
  const auto mid = ts.match({{"agents", {"quitter", "stayer"}}, {"games", 1}, {"clock", 0.5}});
  auto q = bot(io, ts.port(), "quitter", BotBehaviour::kDisconnect);
  auto st = bot(io, ts.port(), "stayer");
  REQUIRE(ts.waitFinished(mid));
  auto s = ts.status(mid);
  CHECK(s["game_list"][0]["end_reason"] == 3);
  CHECK(s["game_list"][0]["winner"] == st->stats().agent_id);
  st->stop();
  q->stop();
}

TEST_CASE("server: random vs random match, records and export", "[server][tcp]") {
  TestServer ts("match");
  IoThread io;
  const auto mid = ts.match({{"agents", {"x", "y"}}, {"games", 2}, {"seed", 7}});
  auto x = bot(io, ts.port(), "x", BotBehaviour::kRandom, 11);
  auto y = bot(io, ts.port(), "y", BotBehaviour::kRandom, 12);
  REQUIRE(ts.waitFinished(mid));
  auto s = ts.status(mid);
  REQUIRE(s["game_list"].size() == 2);
  const auto g0 = s["game_list"][0]["game_id"].get<std::int64_t>();
  const auto g1 = s["game_list"][1]["game_id"].get<std::int64_t>();
  auto e0 = ts.server.admin("export_game", json{{"game_id", g0}});
  auto e1 = ts.server.admin("export_game", json{{"game_id", g1}});
  REQUIRE(e0.ok());
  REQUIRE(e1.ok());
  // Alternating breaks.
  CHECK(e0.value()["player1"]["name"] == "x");
  CHECK(e1.value()["player1"]["name"] == "y");
  // Every state and shot is there, intended and executed (noisy) parameters both.
  CHECK(e0.value()["states"].size() >= 2);
  bool noisy = false;
  for (const auto& sh : e0.value()["shots"])
    if (sh["result"] == "ok" || sh["result"] == "ok_lost_turn")
      noisy = noisy || sh["executed"]["phi"] != sh["intended"]["phi"];
  CHECK(noisy);
  auto missing = ts.server.admin("export_game", json{{"game_id", 9999}});
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().code == ErrorCode::kNotFound);
  auto res = ts.server.admin("results", json{{"match_id", mid}});
  REQUIRE(res.ok());
  int wins = 0;
  for (const auto& row : res.value()["agents"]) {
    CHECK(row["games"] == 2);
    CHECK(row["shots"].get<int>() > 0);
    wins += row["wins"].get<int>();
  }
  CHECK(wins == 2);
  x->stop();
  y->stop();
}

TEST_CASE("server: win off the break mode and a round robin", "[server][tcp]") {
  TestServer ts("offbreak");
  IoThread io;
  const auto mid =
      ts.match({{"agents", {"breaker", "cons"}}, {"games", 3}, {"mode", "win_off_break"}});
  json rr{{"name", "rr"}, {"agents", {"p", "q", "r"}}, {"games", 1}};
  withBotPasswords(rr);
  auto t = ts.server.admin("create_tournament", rr);
  REQUIRE(t.ok());
  std::vector<std::shared_ptr<Bot>> bots;
  bots.push_back(bot(io, ts.port(), "breaker"));
  bots.push_back(bot(io, ts.port(), "cons", BotBehaviour::kConceder));
  bots.push_back(bot(io, ts.port(), "p", BotBehaviour::kRandom, 21));
  bots.push_back(bot(io, ts.port(), "q", BotBehaviour::kRandom, 22));
  bots.push_back(bot(io, ts.port(), "r", BotBehaviour::kRandom, 23));
  REQUIRE(ts.waitFinished(mid));
  auto s = ts.status(mid);
  for (const auto& g : s["game_list"]) {
    // The breaker breaks every game, and the conceder never gets to shoot.
    auto e = ts.server.admin("export_game", json{{"game_id", g["game_id"]}});
    REQUIRE(e.ok());
    CHECK(e.value()["player1"]["name"] == "breaker");
    for (const auto& sh : e.value()["shots"])
      CHECK(sh["agent_id"] == e.value()["player1"]["agent_id"]);
  }
  const auto tid = t.value()["tournament_id"];
  const auto until = std::chrono::steady_clock::now() + 60s;
  json res;
  while (std::chrono::steady_clock::now() < until) {
    res = ts.server.admin("results", json{{"tournament_id", tid}}).value();
    bool all = true;
    for (const auto& m : res["matches"]) all = all && m["status"] == "finished";
    if (all) break;
    std::this_thread::sleep_for(20ms);
  }
  REQUIRE(res["matches"].size() == 3);
  for (const auto& m : res["matches"]) CHECK(m["status"] == "finished");
  for (const auto& row : res["agents"]) CHECK(row["games"] == 2);
  for (auto& b : bots) b->stop();
}
