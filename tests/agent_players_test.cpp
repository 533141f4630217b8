// The baseline players (agent/): random is always legal, greedy pockets an easy straight-in shot
// and breaks legally, conceder concedes; and greedy beats random clearly in the offline loop.
#include <catch2/catch.hpp>

#include "agent/local_game.h"
#include "agent/player.h"
#include "agent/players.h"
#include "physics/constants.h"
#include "physics/preconditions.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "rules/game.h"

using namespace ghostball;
using agent::Clock;

namespace {

rules::GameState racked(std::uint64_t seed) {
  physics::Rng rng(seed);
  return rules::rackedState(rules::GameType::kEightBall, rng);
}

// Cue ball, one object ball and the 8 somewhere out of the way: an easy shot.
rules::GameState easyShot(rules::TurnType turn = rules::TurnType::kNormal) {
  rules::GameState s;
  s.turn_type = turn;
  s.open_table = false;
  s.solids = true;
  s.table.setBall(physics::kCueBall, physics::BallState::kStationary, {0.3, 1.0});
  s.table.setBall(1, physics::BallState::kStationary, {0.3, 0.5});  // straight at SW
  s.table.setBall(physics::kEightBall, physics::BallState::kStationary, {0.9, 1.9});
  for (physics::BallId id = 2; id <= 15; ++id) {
    if (id == physics::kEightBall) continue;
    s.table.setBall(id, physics::BallState::kPocketedSE, {physics::kTableWidth, 0.0});
  }
  return s;
}

// The referee's answer to a shot without noise.
rules::ShotReport play(rules::GameState& s, const rules::GameShot& shot) {
  physics::Simulator sim;
  physics::Rng rng(3);
  return rules::executeShot(s, shot, sim, rng);
}

bool legalSubmission(const rules::GameState& s, const rules::GameShot& shot) {
  if (!rules::isShotRequired(s)) return true;
  if (shot.decision == rules::Decision::kConcede) return true;
  physics::TableState t = s.table;
  if (rules::isPositionRequired(s)) {
    if ((s.turn_type == rules::TurnType::kBreak || s.turn_type == rules::TurnType::kBehindLine) &&
        shot.cue_y < physics::kHeadStringY) {
      return false;
    }
    t.setBall(physics::kCueBall, physics::BallState::kStationary, {shot.cue_x, shot.cue_y});
    if (physics::checkBallPlacement(t) != 0) return false;
  }
  if (shot.ball < 0 || shot.ball > 16) return false;
  if (static_cast<int>(shot.pocket) > 6) return false;
  return physics::checkShotPreconditions(t, shot.params) == 0;
}

}  // namespace

TEST_CASE("player factory knows the three baseline players", "[agent]") {
  for (const std::string& n : agent::playerNames()) {
    auto p = agent::makePlayer(n);
    REQUIRE(p != nullptr);
    CHECK(p->name() == n);
  }
  CHECK(agent::makePlayer("nobody") == nullptr);
}

TEST_CASE("conceder concedes in every non-terminal state", "[agent]") {
  auto p = agent::makePlayer("conceder");
  rules::GameState s = racked(1);
  for (rules::TurnType t :
       {rules::TurnType::kBreak, rules::TurnType::kNormal, rules::TurnType::kBallInHand,
        rules::TurnType::kBehindLine, rules::TurnType::kEightBallFoulOnBreak,
        rules::TurnType::kEightBallPocketedOnBreak}) {
    s.turn_type = t;
    const rules::GameShot shot = p->decide(s, physics::Noise::none(), Clock::unlimited());
    CHECK(shot.decision == rules::Decision::kConcede);
  }
  rules::GameState after = racked(1);
  const bool breaker = after.cur_player_started;
  CHECK(play(after, p->decide(after, physics::Noise::none(), Clock::unlimited())).result ==
        rules::ShotResult::kOkLostTurn);
  CHECK(after.turn_type == rules::TurnType::kWin);
  CHECK(after.cur_player_started != breaker);  // the opponent is the winner
}

TEST_CASE("random players only submit legal shots", "[agent]") {
  auto p = agent::makePlayer("random", 42);
  physics::Simulator sim;
  physics::Rng rng(5);
  int checked = 0;
  for (std::uint64_t game = 0; game < 20; ++game) {
    rules::GameState s = racked(100 + game);
    for (int turn = 0; turn < 200 && !rules::isTerminal(s); ++turn) {
      const rules::GameShot shot = p->decide(s, physics::Noise::fastfiz(), Clock::unlimited());
      INFO("turn type " << static_cast<int>(s.turn_type));
      REQUIRE(legalSubmission(s, shot));
      ++checked;
      const rules::ShotReport r = rules::executeShot(s, shot, sim, rng);
      REQUIRE(r.result != rules::ShotResult::kBadParams);
    }
  }
  CHECK(checked > 200);
  // Every turn type, decisions included.
  for (rules::TurnType t :
       {rules::TurnType::kBallInHand, rules::TurnType::kBehindLine,
        rules::TurnType::kEightBallFoulOnBreak, rules::TurnType::kEightBallPocketedOnBreak}) {
    rules::GameState s = racked(7);
    s.turn_type = t;
    for (int k = 0; k < 50; ++k) {
      const rules::GameShot shot = p->decide(s, physics::Noise::none(), Clock::unlimited());
      REQUIRE(legalSubmission(s, shot));
      rules::GameState copy = s;
      CHECK(play(copy, shot).result != rules::ShotResult::kBadParams);
    }
  }
}

TEST_CASE("greedy pockets an easy straight-in shot", "[agent]") {
  auto p = agent::makePlayer("greedy");
  rules::GameState s = easyShot();
  const rules::GameShot shot = p->decide(s, physics::Noise::none(), Clock::unlimited());
  CHECK(shot.ball == 1);
  CHECK(shot.pocket == physics::Pocket::kSW);
  const rules::ShotReport r = play(s, shot);
  CHECK(r.result == rules::ShotResult::kOk);
  REQUIRE(s.table.find(1) != nullptr);
  CHECK(physics::isPocketed(s.table.find(1)->state));
  // Then the 8 with the group cleared: the game.
  CHECK(s.turn_type == rules::TurnType::kNormal);
  const rules::GameShot eight = p->decide(s, physics::Noise::none(), Clock::unlimited());
  CHECK(eight.ball == physics::kEightBall);
}

TEST_CASE("greedy places the cue ball legally and pots with ball in hand", "[agent]") {
  auto p = agent::makePlayer("greedy");
  for (rules::TurnType t : {rules::TurnType::kBallInHand, rules::TurnType::kBehindLine}) {
    rules::GameState s = easyShot(t);
    const rules::GameShot shot = p->decide(s, physics::Noise::none(), Clock::unlimited());
    REQUIRE(legalSubmission(s, shot));
    if (t == rules::TurnType::kBallInHand) {
      CHECK(play(s, shot).result == rules::ShotResult::kOk);
    } else {
      CHECK(play(s, shot).result != rules::ShotResult::kBadParams);
    }
  }
}

TEST_CASE("greedy breaks legally and keeps the table without noise", "[agent]") {
  auto p = agent::makePlayer("greedy");
  int kept = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    rules::GameState s = racked(seed);
    const rules::GameShot shot = p->decide(s, physics::Noise::none(), Clock::unlimited());
    REQUIRE(legalSubmission(s, shot));
    const rules::ShotReport r = play(s, shot);
    CHECK(r.result != rules::ShotResult::kBadParams);
    kept += r.result == rules::ShotResult::kOk ? 1 : 0;
  }
  CHECK(kept >= 8);
}

TEST_CASE("greedy beats random clearly over 50 seeded games with FastFiz noise", "[agent]") {
  auto greedy = agent::makePlayer("greedy");
  auto random = agent::makePlayer("random", 9);
  const agent::LocalMatchResult m = agent::playLocalMatch(*greedy, *random, 50, 1000);
  CHECK(m.games == 50);
  CHECK(m.bad_params[0] == 0);
  CHECK(m.bad_params[1] == 0);
  CHECK(m.wins[0] >= 40);  // measured 48/50 (ghostball selfplay --games 50)
}

TEST_CASE("a player answers a decision turn with a decision", "[agent]") {
  for (const char* n : {"greedy", "random"}) {
    auto p = agent::makePlayer(n, 3);
    rules::GameState s = racked(2);
    s.turn_type = rules::TurnType::kEightBallFoulOnBreak;
    const rules::GameShot d = p->decide(s, physics::Noise::none(), Clock::unlimited());
    CHECK(d.decision != rules::Decision::kNoDecision);
    CHECK(d.decision != rules::Decision::kConcede);
    CHECK(play(s, d).result != rules::ShotResult::kBadParams);
  }
}

TEST_CASE("Clock gives the state's time less the margin", "[agent]") {
  rules::GameState s;
  CHECK_FALSE(Clock::fromState(s).limited());
  s.time_left = 10.0;
  const Clock c = Clock::fromState(s, 1.0);
  CHECK(c.limited());
  CHECK(c.remainingSeconds() <= 9.0);
  CHECK(c.remainingSeconds() > 8.0);
  CHECK(Clock::in(0.0).expired());
}
