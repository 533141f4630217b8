// The match engine (server-sim/match_engine.h) in process, no server: who breaks, clocks, the
// off-break test, concessions, resubmission with fresh noise, deadlines, and a game resumed from
// its records stepping exactly as the original would have.
#include <catch2/catch.hpp>

#include "agent/players.h"
#include "physics/simulator.h"
#include "protocol/state_json.h"
#include "server-sim/match_engine.h"

using namespace ghostball;
using server::GameInPlay;
using server::MatchSetup;
using server::SubmitStep;

namespace {

MatchSetup match(server::MatchMode mode = server::MatchMode::kNormal, double clock = 600.0) {
  MatchSetup m;
  m.id = 1;
  m.agent[0] = 10;
  m.agent[1] = 20;
  m.games = 4;
  m.noise[0] = m.noise[1] = physics::Noise::fastfiz(1.0);
  m.clock = clock;
  m.mode = mode;
  m.secret = server::pinnedSecret(5);
  return m;
}

GameInPlay firstGame(const MatchSetup& m, int game_no = 0) {
  const server::NewGame fresh = server::newGame(m, game_no);
  GameInPlay g;
  g.id = 100 + game_no;
  g.match_id = m.id;
  g.game_no = game_no;
  g.player[0] = fresh.player[0];
  g.player[1] = fresh.player[1];
  g.state = fresh.state;
  g.state_id = 1000;
  return g;
}

rules::GameShot greedyShot(const rules::GameState& s) {
  agent::GreedyPlayer greedy;
  return greedy.decide(s, physics::Noise::fastfiz(1.0), agent::Clock::unlimited());
}

// A break too soft to reach four cushions: FastFiz's foul on the break, a lost turn.
rules::GameShot softBreak(const rules::GameState& s) {
  rules::GameShot shot = greedyShot(s);
  shot.params.v = 0.4;
  return shot;
}

// The cue flat on the cloth: the preconditions reject it whatever the noise.
rules::GameShot flatCue(const rules::GameState& s) {
  rules::GameShot shot = greedyShot(s);
  shot.params.theta = -5.0;
  return shot;
}

SubmitStep step(const MatchSetup& m, const GameInPlay& g, const rules::GameShot& shot,
                double time_spent = 1.0) {
  physics::Simulator sim;
  return server::submit(m, g, shot, time_spent, sim);
}

}  // namespace

TEST_CASE("match engine: breaks alternate, agent1 breaks every off-break game, racks are seeded",
          "[engine]") {
  const MatchSetup normal = match();
  CHECK(server::newGame(normal, 0).player[0] == 10);
  CHECK(server::newGame(normal, 1).player[0] == 20);
  CHECK(server::newGame(normal, 2).player[0] == 10);
  const MatchSetup offbreak = match(server::MatchMode::kWinOffBreak);
  CHECK(server::newGame(offbreak, 1).player[0] == 10);
  CHECK(server::newGame(normal, 1).state == server::newGame(normal, 1).state);
  CHECK_FALSE(server::newGame(normal, 1).state.table == server::newGame(normal, 2).state.table);
  CHECK(server::newGame(normal, 0).state.time_left == 600.0);
  CHECK(server::newGame(normal, 0).state.time_left_opp == 600.0);
}

TEST_CASE("match engine: a legal shot gives the next state and the time is charged", "[engine]") {
  const MatchSetup m = match();
  const GameInPlay g = firstGame(m);
  const SubmitStep s = step(m, g, greedyShot(g.state), 12.5);
  REQUIRE(s.next_state.has_value());
  CHECK_FALSE(s.error.has_value());
  CHECK(s.status == protocol::SubmitStatus::kAccepted);
  CHECK(s.record.executed.has_value());
  CHECK(s.record.summary.has_value());
  CHECK(s.record.time_spent == 12.5);
  // FastFiz truncates the outgoing player's clock to whole seconds on a side switch.
  const double charged = s.next_state->cur_player_started == g.state.cur_player_started
                             ? s.next_state->time_left
                             : s.next_state->time_left_opp;
  CHECK(charged <= 600.0 - 12.0);
}

TEST_CASE("match engine: overrunning the clock loses on time, a clock of 0 never does",
          "[engine]") {
  const MatchSetup m = match(server::MatchMode::kNormal, 30.0);
  const GameInPlay g = firstGame(m);
  const SubmitStep late = step(m, g, greedyShot(g.state), 31.0);
  CHECK(late.status == protocol::SubmitStatus::kTimeExpired);
  REQUIRE(late.over.has_value());
  CHECK(late.over->reason == rules::EndReason::kTime);
  CHECK(late.over->winner == g.player[1]);
  CHECK_FALSE(late.next_state.has_value());
  CHECK(late.record.result == "timeout");

  const MatchSetup unlimited = match(server::MatchMode::kNormal, 0.0);
  const GameInPlay u = firstGame(unlimited);
  CHECK_FALSE(step(unlimited, u, greedyShot(u.state), 1e6).over.has_value());
}

TEST_CASE("match engine: in an off-break match a lost turn ends the game with no winner",
          "[engine]") {
  const MatchSetup m = match(server::MatchMode::kWinOffBreak);
  const GameInPlay g = firstGame(m);
  const SubmitStep s = step(m, g, softBreak(g.state));
  REQUIRE(s.record.result == "ok_lost_turn");
  REQUIRE(s.over.has_value());
  CHECK(s.over->reason == rules::EndReason::kOffBreakTest);
  CHECK_FALSE(s.over->winner.has_value());
  CHECK(s.next_state.has_value());  // the state is recorded before the game ends

  const MatchSetup normal = match();
  const GameInPlay n = firstGame(normal);
  const SubmitStep played_on = step(normal, n, softBreak(n.state));
  CHECK(played_on.record.result == "ok_lost_turn");
  CHECK_FALSE(played_on.over.has_value());
}

TEST_CASE("match engine: a concession ends the game at once for the opponent", "[engine]") {
  const MatchSetup m = match();
  const GameInPlay g = firstGame(m);
  const SubmitStep s = step(m, g, agent::concession());
  REQUIRE(s.over.has_value());
  CHECK(s.over->reason == rules::EndReason::kConceded);
  CHECK(s.over->winner == g.player[1]);
  CHECK(s.record.result == "concede");
  CHECK_FALSE(s.record.executed.has_value());
  const auto notices = server::endedNotices(g, *s.over);
  REQUIRE(notices.size() == 2);
  CHECK_FALSE(notices[0].second.won);
  CHECK(notices[1].second.won);
  CHECK(notices[1].second.end_reason == rules::EndReason::kConceded);
}

TEST_CASE(
    "match engine: an impossible shot keeps the state pending and the next attempt draws "
    "fresh noise",
    "[engine]") {
  const MatchSetup m = match();
  GameInPlay g = firstGame(m);
  const SubmitStep first = step(m, g, flatCue(g.state));
  CHECK(first.status == protocol::SubmitStatus::kShotImpossibleResubmit);
  CHECK_FALSE(first.next_state.has_value());
  CHECK_FALSE(first.over.has_value());
  CHECK(first.record.result == "shot_impossible");
  // The same attempt is the same draw; the next attempt is another.
  CHECK(step(m, g, flatCue(g.state)).record.executed->phi == first.record.executed->phi);
  g.attempts = 1;
  CHECK(step(m, g, flatCue(g.state)).record.executed->phi != first.record.executed->phi);
}

TEST_CASE("match engine: a game resumed from its records steps as the original", "[engine]") {
  const MatchSetup m = match();
  GameInPlay g = firstGame(m);
  const SubmitStep broke = step(m, g, greedyShot(g.state));
  REQUIRE(broke.next_state.has_value());
  g.state = *broke.next_state;
  g.seq = 1;
  g.attempts = 2;  // two submissions recorded on this state before the restart
  // What a restart reads back: the recorded state's JSON and the count of its shots.
  GameInPlay resumed = g;
  auto back = protocol::gameStateFromJson(protocol::gameStateToJson(g.state));
  REQUIRE(back.ok());
  resumed.state = back.value();
  const rules::GameShot shot = greedyShot(g.state);
  const SubmitStep a = step(m, g, shot);
  const SubmitStep b = step(m, resumed, shot);
  CHECK(a.record.executed->phi == b.record.executed->phi);
  CHECK(a.record.result == b.record.result);
  CHECK(a.next_state == b.next_state);
}

TEST_CASE("match engine: deadlines: on time, lost on time, never collected", "[engine]") {
  const MatchSetup m = match(server::MatchMode::kNormal, 30.0);
  const GameInPlay g = firstGame(m);
  CHECK_FALSE(server::deadlinePassed(g, {true, 29.0}, 3600.0).has_value());
  const auto late = server::deadlinePassed(g, {true, 30.5}, 3600.0);
  REQUIRE(late.has_value());
  CHECK(late->reason == rules::EndReason::kTime);
  CHECK(late->winner == g.player[1]);
  CHECK_FALSE(server::deadlinePassed(g, {false, 3000.0}, 3600.0).has_value());
  const auto crashed = server::deadlinePassed(g, {false, 3631.0}, 3600.0);
  REQUIRE(crashed.has_value());
  CHECK(crashed->reason == rules::EndReason::kCrashed);
}
