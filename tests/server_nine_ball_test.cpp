// 9-ball through a real server over loopback TCP (issue 16): the scripted clients of the
// server tests play FastFiz's 9-ball rules (spec §10.5, docs/rules.md N1–N19) against the real
// referee — the third foul in a row loses, a push-out is offered after the break and answered
// both ways — and `ghostball match --game nine` plays whole games between real agent processes.
// Every state the server hands out must parse in the GameState codec, round-trip to the same
// text and agree with the structured state beside it.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "physics/constants.h"
#include "process_support.h"
#include "rules/game.h"
#include "rules/game_codec.h"
#include "server-sim/db.h"
#include "server-sim/game_store.h"
#include "server-sim/records.h"
#include "server-sim/verify_match.h"
#include "server_options_support.h"
#include "server_test_support.h"

using namespace server_test;
using namespace ghostball;
using nlohmann::json;
using rules::TurnType;

namespace {

// The checks every handed-out 9-ball state must pass: FastFiz's own text (spec §12, gametype 2
// and the two foul counters) parses, formats back to the same text, and is the state the
// structured JSON carries.
void checkHandedOut(const PendingShot& p) {
  INFO("state_info: " << p.state_info);
  CHECK(p.state.game_type == rules::GameType::kNineBall);
  CHECK(rules::isLegalTurnType(rules::GameType::kNineBall, p.state.turn_type));
  const auto parsed = rules::parseGameState(p.state_info);
  REQUIRE(parsed.ok());
  CHECK(rules::formatGameState(parsed.value()) == p.state_info);
  CHECK(parsed.value().game_type == rules::GameType::kNineBall);
  CHECK(parsed.value().turn_type == p.state.turn_type);
  CHECK(parsed.value().fouls == p.state.fouls);
  CHECK(parsed.value().fouls_opp == p.state.fouls_opp);
  CHECK(parsed.value().cur_player_started == p.state.cur_player_started);
  CHECK(parsed.value().table == p.state.table);
}

// The state `c` is to play, after checking it; fails the test when there is none.
PendingShot turnOf(SyncClient& c) {
  auto r = c.getShot(5000);
  REQUIRE(r.ok());
  REQUIRE(r->shot.has_value());
  checkHandedOut(*r->shot);
  return *r->shot;
}

// A soft shot from (x, y) to the east that reaches neither a ball nor a rail: in 9-ball a foul
// (the lowest ball is not hit first, spec §10.5), never a scratch.
SubmitShot missEverything(const PendingShot& p, double x = 0.3, double y = 1.9) {
  SubmitShot s;
  s.game_id = p.game_id;
  s.state_id = p.state_id;
  s.shot.cue_x = x;
  s.shot.cue_y = y;
  s.shot.params = {0.0, 0.0, 10.0, 0.0, 0.3};
  return s;
}

SubmitShot decision(const PendingShot& p, rules::Decision d) {
  SubmitShot s;
  s.game_id = p.game_id;
  s.state_id = p.state_id;
  s.shot.decision = d;
  return s;
}

// Which of the two has a state to play: 0 (a), 1 (b); fails when neither or both.
int whoIsToMove(SyncClient& a, SyncClient& b) {
  auto ra = a.getShot(0), rb = b.getShot(0);
  REQUIRE(ra.ok());
  REQUIRE(rb.ok());
  REQUIRE(ra->shot.has_value() != rb->shot.has_value());
  return ra->shot ? 0 : 1;
}

}  // namespace

TEST_CASE("server: in 9-ball the third foul in a row loses, over loopback", "[server][tcp][nine]") {
  const std::string db = tempDb("nine-fouls");
  TestServer ts("nine-fouls", db);
  IoThread io;
  SyncClient a(io, ts.port()), b(io, ts.port());
  const auto ida = a.login("a"), idb = b.login("b");
  REQUIRE(ida != 0);
  REQUIRE(idb != 0);
  const auto mid = ts.match({{"agents", {"a", "b"}},
                             {"games", 1},
                             {"game", "nine"},
                             {"noise", 0},
                             {"clock", 0},
                             {"seed", 3}});
  CHECK(ts.status(mid)["game"] == "nine");
  // a breaks and fouls, b fouls from ball in hand, ...: the counters climb one each turn, and
  // a's third foul gives b the game (N12, N13).
  const int expected_fouls[5][2] = {{0, 0}, {0, 1}, {1, 1}, {1, 2}, {2, 2}};
  std::int64_t game_id = 0;
  for (int turn = 0; turn < 5; ++turn) {
    SyncClient& shooter = turn % 2 == 0 ? a : b;
    const PendingShot p = turnOf(shooter);
    game_id = p.game_id;
    INFO("turn " << turn);
    CHECK(p.state.turn_type == (turn == 0 ? TurnType::kBreak : TurnType::kBallInHand));
    CHECK(p.state.fouls == expected_fouls[turn][0]);
    CHECK(p.state.fouls_opp == expected_fouls[turn][1]);
    auto r = shooter.submit(missEverything(p));
    REQUIRE(r.ok());
    CHECK(r->status == SubmitStatus::kAccepted);
  }
  const auto lost = a.waitEnded(game_id);
  const auto won = b.waitEnded(game_id);
  REQUIRE(lost.has_value());
  REQUIRE(won.has_value());
  CHECK_FALSE(lost->won);
  CHECK(won->won);
  CHECK(won->end_reason == rules::EndReason::kLost);  // a's own shot ended it
  REQUIRE(ts.waitFinished(mid));
  // The records: a 9-ball game of five fouls, ending in b's won state.
  auto e = ts.server.admin("export_game", json{{"game_id", game_id}});
  REQUIRE(e.ok());
  CHECK(e.value()["game"] == "nine");
  CHECK(e.value()["winner"] == idb);
  REQUIRE(e.value()["shots"].size() == 5);
  for (const auto& s : e.value()["shots"]) CHECK(s["foul"] == true);
  const auto last =
      rules::parseGameState(e.value()["states"].back()["state_info"].get<std::string>());
  REQUIRE(last.ok());
  CHECK(last.value().turn_type == TurnType::kWin);
  CHECK(last.value().game_type == rules::GameType::kNineBall);
  // Anyone holding the file re-derives the 9-ball rack and re-judges every shot.
  server::GameStore store(db);
  const server::VerifyReport v = server::verifyMatch(store, mid);
  INFO(v.message);
  CHECK(v.outcome == server::VerifyReport::Outcome::kAgree);
  CHECK(v.shots == 5);
}

TEST_CASE("server: a 9-ball push-out after the break, handed back and played on, over loopback",
          "[server][tcp][nine]") {
  TestServer ts("nine-push");
  IoThread io;
  SyncClient a(io, ts.port()), b(io, ts.port());
  REQUIRE(a.login("a") != 0);
  REQUIRE(b.login("b") != 0);
  const auto mid = ts.match({{"agents", {"a", "b"}},
                             {"games", 2},
                             {"game", "nine"},
                             {"noise", 0},
                             {"clock", 0},
                             {"seed", 11}});
  SyncClient* client[2] = {&a, &b};
  // Game 1 (a breaks): the pushed-to player hands the table back. Game 2 (b breaks): it plays on.
  for (int game = 0; game < 2; ++game) {
    INFO("game " << game + 1);
    SyncClient& breaker = *client[game];
    const PendingShot rack = turnOf(breaker);
    REQUIRE(rack.state.turn_type == TurnType::kBreak);
    // 9-ball's diamond (spec §9) has the 1 on the foot spot, straight down the table from here.
    SubmitShot brk;
    brk.game_id = rack.game_id;
    brk.state_id = rack.state_id;
    brk.shot.cue_x = physics::kTableWidth / 2.0;
    brk.shot.cue_y = 1.9;
    brk.shot.params = {0.0, 0.0, 5.0, 270.0, 7.0};
    REQUIRE(breaker.submit(brk).ok());
    // A legal break: whoever is to shoot next has the first shot, where a push-out is allowed.
    const int pusher = whoIsToMove(a, b);
    const PendingShot first = turnOf(*client[pusher]);
    REQUIRE(first.state.turn_type == TurnType::kNineBallFirstShot);
    SubmitShot push = missEverything(first);
    push.shot.decision = rules::Decision::kNineBallPushOut;
    REQUIRE(client[pusher]->submit(push).ok());
    // The push-out waived the contact rule (N15): no foul, and the other player answers it.
    SyncClient& answerer = *client[1 - pusher];
    const PendingShot answer = turnOf(answerer);
    REQUIRE(answer.state.turn_type == TurnType::kNineBallPushOut);
    CHECK(answer.state.fouls == 0);
    CHECK(answer.state.fouls_opp == 0);
    // A re-rack is no answer to a push-out (N19): refused, the state stays pending.
    auto refused = answerer.submit(decision(answer, rules::Decision::kRerack));
    REQUIRE_FALSE(refused.ok());
    CHECK(refused.error().code == ErrorCode::kBadShotParams);
    const bool hand_back = game == 0;
    auto r = answerer.submit(decision(
        answer, hand_back ? rules::Decision::kNineBallPushOut : rules::Decision::kKeepShooting));
    REQUIRE(r.ok());
    CHECK(r->status == SubmitStatus::kAccepted);
    // Handed back, the pusher shoots; played on, the answerer does; either way a normal turn.
    const int next = hand_back ? pusher : 1 - pusher;
    CHECK(whoIsToMove(a, b) == next);
    const PendingShot normal = turnOf(*client[next]);
    CHECK(normal.state.turn_type == TurnType::kNormal);
    CHECK(normal.state.table == answer.state.table);
    REQUIRE(client[next]->submit(decision(normal, rules::Decision::kConcede)).ok());
    REQUIRE(client[1 - next]->waitEnded(normal.game_id).has_value());
  }
  REQUIRE(ts.waitFinished(mid));
}

TEST_CASE("ghostball match --game nine: agent processes play 9-ball legally to the end",
          "[server][e2e][nine]") {
  const std::filesystem::path db = tempDb("nine-e2e");
  const auto r = test_support::run(std::string(GHOSTBALL_CLI_EXE) +
                                   " match --game nine --games 2 --p1 greedy --p2 random"
                                   " --clock 120 --timeout 240 --seed 5 --db " +
                                   db.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(r.output.find("of nine-ball") != std::string::npos);
  server::Db records(db.string());
  const json res = server::results(records, std::nullopt, std::nullopt);
  REQUIRE(res["matches"].size() == 1);
  CHECK(res["matches"][0]["game"] == "nine");
  CHECK(res["matches"][0]["games_done"] == 2);
  for (std::int64_t game_id : {1, 2}) {
    INFO("game " << game_id);
    const auto e = server::exportGame(records, game_id);
    REQUIRE(e.has_value());
    CHECK((*e)["game"] == "nine");
    CHECK((*e)["status"] == "finished");
    CHECK_FALSE((*e)["winner"].is_null());
    for (const auto& s : (*e)["states"]) {
      const std::string text = s["state_info"].get<std::string>();
      const auto parsed = rules::parseGameState(text);
      REQUIRE(parsed.ok());
      CHECK(rules::formatGameState(parsed.value()) == text);
      CHECK(parsed.value().game_type == rules::GameType::kNineBall);
      CHECK(rules::isLegalTurnType(rules::GameType::kNineBall, parsed.value().turn_type));
    }
    // Legal play: nothing the referee refused as bad parameters.
    for (const auto& s : (*e)["shots"]) CHECK(s["result"] != "bad_params");
  }
}

TEST_CASE("records: the game of a match and of a tournament's matches is kept", "[server][nine]") {
  const std::string path = tempDb("nine-records");
  server::GameStore store(path);
  server::AgentProvisioning provisioning;
  provisioning.kdf = server::KdfCost::minimal();
  json args{{"agents", {"p", "q"}}, {"game", "nine"}};
  const auto match_id =
      server::createMatch(store.db(), server::matchSpecFromJson(args), provisioning);
  const auto loaded = store.loadMatch(match_id);
  REQUIRE(loaded.has_value());
  CHECK(loaded->setup.game == rules::GameType::kNineBall);
  CHECK(server::newGame(loaded->setup, 0).state.game_type == rules::GameType::kNineBall);
  CHECK(store.matchStatus(match_id).value()["game"] == "nine");
  // A tournament's every match plays the game it was given; the default is 8-ball.
  const auto tournament = server::createTournament(
      store.db(), "nines",
      {server::parseAgentRef("p"), server::parseAgentRef("q"), server::parseAgentRef("r")},
      server::matchSpecFromJson(json{{"agents", {"p", "q"}}, {"game", "nine"}}), provisioning);
  const json res = server::results(store.db(), std::nullopt, tournament);
  REQUIRE(res["matches"].size() == 3);
  for (const auto& m : res["matches"]) CHECK(m["game"] == "nine");
  const auto eight = server::createMatch(
      store.db(), server::matchSpecFromJson(json{{"agents", {"p", "q"}}}), provisioning);
  CHECK(store.loadMatch(eight)->setup.game == rules::GameType::kEightBall);
  // No other game, and no bca 9-ball (bca is an 8-ball ruleset).
  CHECK_THROWS_WITH(server::matchSpecFromJson(json{{"agents", {"p", "q"}}, {"game", "ten"}}),
                    "game: eight or nine");
  CHECK_THROWS_WITH(
      server::matchSpecFromJson(json{{"agents", {"p", "q"}}, {"game", "nine"}, {"ruleset", "bca"}}),
      "ruleset: 9-ball has only the fastfiz ruleset");
}
