// FastFiz 8-ball (spec §10): predicates, side switch, racked state, decisions, time, re-rack
// and spotting determinism, and the quirks of §16, with expected values from the spec text.
#include <catch2/catch.hpp>

#include "physics/constants.h"
#include "physics/preconditions.h"
#include "physics/rack.h"
#include "rules/game.h"
#include "rules_test_support.h"

using namespace ghostball;
using namespace rules_test;
using rules::GameState;
using rules::ShotResult;
using rules::TurnType;

TEST_CASE("8-ball predicates follow the turn type", "[rules][eightball]") {
  GameState s;
  struct Row {
    TurnType t;
    bool terminal, position, shot, decision;
  };
  const Row rows[] = {
      {TurnType::kNormal, false, false, true, false},
      {TurnType::kBallInHand, false, true, true, false},
      {TurnType::kBehindLine, false, true, true, false},
      {TurnType::kReserved, true, false, false, false},
      {TurnType::kBreak, false, true, true, false},
      {TurnType::kWin, true, false, false, false},
      {TurnType::kEightBallFoulOnBreak, false, false, false, true},
      {TurnType::kEightBallPocketedOnBreak, false, false, false, true},
  };
  for (const Row& r : rows) {
    s.turn_type = r.t;
    INFO("turn type " << static_cast<int>(r.t));
    CHECK(rules::isTerminal(s) == r.terminal);
    CHECK(rules::isPositionRequired(s) == r.position);
    CHECK(rules::isShotRequired(s) == r.shot);
    CHECK(rules::isDecisionAllowed(s) == r.decision);
  }
}

TEST_CASE("side switch truncates the outgoing clock and flips the player flags",
          "[rules][eightball]") {
  GameState s;
  s.time_left = 57.9;
  s.time_left_opp = 12.25;
  s.cur_player_started = true;
  s.solids = false;
  rules::switchSides(s);
  CHECK(s.time_left == 12.25);
  CHECK(s.time_left_opp == 57.0);
  CHECK_FALSE(s.cur_player_started);
  CHECK(s.solids);
  rules::switchSides(s);
  CHECK(s.time_left == 57.0);
  CHECK(s.time_left_opp == 12.0);
}

TEST_CASE("racked state is FastFiz's", "[rules][eightball]") {
  physics::Rng rng(3);
  const GameState s = rules::rackedState(rules::GameType::kEightBall, rng);
  CHECK(s.turn_type == TurnType::kBreak);
  CHECK(s.time_left == 0.0);
  CHECK(s.time_left_opp == 0.0);
  CHECK(s.cur_player_started);
  CHECK(s.open_table);
  CHECK(s.solids);
  REQUIRE(s.table.count == 16);
  CHECK(physics::checkBallPlacement(s.table) == 0);
}

TEST_CASE("re-rack is deterministic for a seed", "[rules][eightball]") {
  auto rerack = [](std::uint64_t seed) {
    physics::Rng rng(seed);
    GameState s;
    s.turn_type = TurnType::kEightBallFoulOnBreak;
    rules::GameShot shot;
    shot.decision = rules::Decision::kRerack;
    physics::Simulator sim;
    REQUIRE(rules::executeShot(s, shot, sim, rng).result == ShotResult::kOk);
    CHECK(s.turn_type == TurnType::kBreak);
    return s.table;
  };
  CHECK(rerack(11) == rerack(11));
  CHECK_FALSE(rerack(11) == rerack(12));
  // Every ball within a few dither sigmas of the ideal rack.
  const physics::TableState ideal = physics::idealEightBallRack();
  const physics::TableState t = rerack(11);
  for (int k = 0; k < 16; ++k) {
    CHECK(std::hypot(t.balls[k].pos.x - ideal.balls[k].pos.x,
                     t.balls[k].pos.y - ideal.balls[k].pos.y) < 1e-5);
  }
}

TEST_CASE("the 8 is spotted on the foot spot, or behind the ball there", "[rules][eightball]") {
  physics::TableState t = table({1, 2, 3});
  t.find(8)->state = physics::BallState::kPocketedNE;
  physics::Rng a(5), b(5);
  physics::TableState t1 = t, t2 = t;
  REQUIRE(physics::spotBall(t1, 8, &a) == physics::SpotError::kNone);
  REQUIRE(physics::spotBall(t2, 8, &b) == physics::SpotError::kNone);
  CHECK(t1 == t2);
  const physics::Ball* eight = t1.find(8);
  CHECK(eight->state == physics::BallState::kStationary);
  CHECK(std::hypot(eight->pos.x - physics::kFootSpotX, eight->pos.y - physics::kFootSpotY) < 5e-6);

  // A ball on the foot spot: the 8 goes straight towards the foot rail, touching it.
  t.find(1)->pos = {physics::kFootSpotX, physics::kFootSpotY};
  REQUIRE(physics::spotBall(t, 8, nullptr) == physics::SpotError::kNone);
  CHECK(t.find(8)->pos.x == physics::kFootSpotX);
  CHECK(t.find(8)->pos.y == Approx(physics::kFootSpotY - 2 * physics::kBallRadius).margin(1e-12));
}

TEST_CASE("time is charged first, even for decisions, a negative clock is a timeout",
          "[rules][eightball]") {
  physics::Rng rng(1);
  GameState s;
  s.turn_type = TurnType::kEightBallFoulOnBreak;
  s.time_left = 10.0;
  rules::GameShot shot;
  shot.decision = rules::Decision::kNineBallPushOut;  // invalid here
  shot.time_spent = 4.5;
  CHECK(rules::prepareShot(s, shot, rules::Ruleset::kFastFiz, rng).result ==
        ShotResult::kBadParams);
  CHECK(s.time_left == 5.5);
  shot.time_spent = 6.0;
  CHECK(rules::prepareShot(s, shot, rules::Ruleset::kFastFiz, rng).result == ShotResult::kTimeout);
  CHECK(s.time_left == -0.5);
  // No limit: nothing is charged.
  s.time_left = 0.0;
  CHECK(rules::prepareShot(s, shot, rules::Ruleset::kFastFiz, rng).result ==
        ShotResult::kBadParams);
  CHECK(s.time_left == 0.0);
}

TEST_CASE("concession hands the opponent the win", "[rules][eightball]") {
  physics::Rng rng(1);
  GameState s;
  s.turn_type = TurnType::kNormal;
  s.cur_player_started = true;
  rules::GameShot shot;
  shot.decision = rules::Decision::kConcede;
  CHECK(rules::prepareShot(s, shot, rules::Ruleset::kFastFiz, rng).result ==
        ShotResult::kOkLostTurn);
  CHECK(s.turn_type == TurnType::kWin);
  CHECK_FALSE(s.cur_player_started);
}

TEST_CASE("a shot on a won game is FastFiz's 'No case' error", "[rules][eightball]") {
  physics::Rng rng(1);
  GameState s;
  s.turn_type = TurnType::kWin;
  const rules::ShotReport r =
      rules::prepareShot(s, call(1, Pocket::kSW), rules::Ruleset::kFastFiz, rng);
  CHECK(r.error == rules::RulesError::kNoCase);
  CHECK_FALSE(r.needs_physics);
}

TEST_CASE("break outcomes (§10.3)", "[rules][eightball]") {
  auto breakWith = [](const Shot& shot) {
    GameState s;
    s.turn_type = TurnType::kBreak;
    s.table = table({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15});
    rules::GameShot g;
    g.cue_x = 0.558;
    g.cue_y = 1.9;
    const rules::Verdict v = play(s, g, shot);
    return std::make_pair(v, s);
  };
  // 4 rail events, the cue ball's included, and no contact at all: legal.
  auto [v1, s1] = breakWith(Shot().rail(0).rail(0).rail(0).rail(0));
  CHECK(v1.result == ShotResult::kOk);
  CHECK(s1.turn_type == TurnType::kNormal);
  // 3 rails, nothing down: the opponent decides.
  auto [v2, s2] = breakWith(Shot().hit(0, 1).rail(1).rail(2).rail(3));
  CHECK(v2.result == ShotResult::kOkLostTurn);
  CHECK(s2.turn_type == TurnType::kEightBallFoulOnBreak);
  // Scratch: opponent behind the line.
  auto [v3, s3] = breakWith(Shot().hit(0, 1).pocket(5, Pocket::kSW).pocket(0, Pocket::kNE));
  CHECK(v3.result == ShotResult::kOkLostTurn);
  CHECK(s3.turn_type == TurnType::kBehindLine);
  CHECK(physics::isPocketed(s3.table.find(0)->state));  // the cue stays down
  // The 8 down: re-spotted, the breaker decides.
  auto [v4, s4] = breakWith(Shot().hit(0, 1).pocket(8, Pocket::kW));
  CHECK(v4.result == ShotResult::kOk);
  CHECK(s4.turn_type == TurnType::kEightBallPocketedOnBreak);
  CHECK(s4.table.find(8)->state == physics::BallState::kStationary);
  CHECK(s4.open_table);
}

TEST_CASE("FastFiz quirks of §10.4 / §16", "[rules][eightball]") {
  GameState s;
  s.turn_type = TurnType::kNormal;
  s.open_table = false;
  s.solids = true;
  s.table = table({8, 9, 10});  // solids cleared
  SECTION("the 8 in an uncalled pocket still wins (with a rail after contact)") {
    const rules::Verdict v =
        play(s, call(8, Pocket::kSW), Shot().hit(0, 8).rail(8).pocket(8, Pocket::kNE));
    CHECK(v.result == ShotResult::kOk);
    CHECK(s.turn_type == TurnType::kWin);
    CHECK(s.cur_player_started);  // the shooter is the winner
  }
  SECTION("an uncalled 8 with no rail is the no-rail foul: the shooter loses") {
    const rules::Verdict v = play(s, call(8, Pocket::kSW), Shot().hit(0, 8).pocket(8, Pocket::kNE));
    CHECK(v.result == ShotResult::kOkLostTurn);
    CHECK(s.turn_type == TurnType::kWin);
    CHECK_FALSE(s.cur_player_started);
  }
  SECTION("open table: the group comes from the called ball") {
    s.open_table = true;
    s.table = table({2, 3, 8, 9, 10});
    const rules::Verdict v = play(s, call(3, Pocket::kSW),
                                  Shot().hit(0, 9).pocket(10, Pocket::kNE).pocket(3, Pocket::kSW));
    CHECK(v.result == ShotResult::kOk);
    CHECK_FALSE(s.open_table);
    CHECK(s.solids);
  }
  SECTION("behind the line: crossing the line before any event is a foul (inverted test)") {
    s.turn_type = TurnType::kBehindLine;
    s.open_table = true;
    s.table = table({2, 3, 8, 9, 10});
    rules::GameShot g = call(2, Pocket::kSW);
    g.cue_x = 0.5;
    g.cue_y = 1.8;
    const rules::Verdict v = play(s, g, Shot().hit(0, 2, 1.2).rail(2));
    CHECK(v.foul);
    CHECK(s.turn_type == TurnType::kBallInHand);
  }
}
