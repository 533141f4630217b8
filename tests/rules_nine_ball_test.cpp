// 9-ball (spec §10.5, docs/rules.md "9-ball cases"). Every expectation is derived from the rules
// text: foul = scratch, or (not a push-out and (first ball ≠ lowest, or too few rails with
// nothing pocketed)); the shooter stays iff something dropped without a foul; a 9 dropped
// without keeping the table is spotted; a legal 9 wins; the third consecutive foul loses.
#include <catch2/catch.hpp>

#include "physics/constants.h"
#include "physics/rack.h"
#include "rules/game.h"
#include "rules/nine_ball.h"
#include "rules_test_support.h"

using namespace ghostball;
using namespace rules_test;
using rules::Decision;
using rules::GameState;
using rules::ShotResult;
using rules::TurnType;

namespace {

GameState nineBall(TurnType t, std::initializer_list<BallId> balls) {
  GameState s;
  s.game_type = rules::GameType::kNineBall;
  s.turn_type = t;
  s.table = table(balls, 9);
  return s;
}

rules::GameShot breakShot() {
  rules::GameShot g;
  g.cue_x = 0.558;
  g.cue_y = 1.9;
  return g;
}

rules::GameShot decision(Decision d) {
  rules::GameShot g;
  g.decision = d;
  return g;
}

const std::initializer_list<BallId> kAll = {1, 2, 3, 4, 5, 6, 7, 8, 9};

}  // namespace

TEST_CASE("9-ball rack: the diamond in FastFiz's vector order", "[rules][nineball]") {
  const physics::TableState t = physics::idealNineBallRack();
  REQUIRE(t.count == 10);
  const BallId order[] = {0, 1, 2, 3, 4, 9, 5, 6, 7, 8};
  for (int k = 0; k < 10; ++k) CHECK(t.balls[k].id == order[k]);
  CHECK(t.find(1)->pos.x == physics::kFootSpotX);
  CHECK(t.find(1)->pos.y == physics::kFootSpotY);
  CHECK(t.find(9)->pos.x == physics::kFootSpotX);  // the 9 in the centre of row 2
  CHECK(t.find(8)->pos.x == physics::kFootSpotX);  // the 8 at the back
  CHECK(t.find(6)->pos.x > physics::kFootSpotX);
  CHECK(t.find(7)->pos.x < physics::kFootSpotX);
  physics::Rng a(9), b(9);
  CHECK(physics::rackNineBall(a) == physics::rackNineBall(b));
  physics::Rng c(9);
  const GameState s = rules::rackedState(rules::GameType::kNineBall, c);
  CHECK(s.turn_type == TurnType::kBreak);
  CHECK(s.fouls == 0);
  CHECK(s.fouls_opp == 0);
}

TEST_CASE("9-ball predicates and turn types", "[rules][nineball]") {
  GameState s = nineBall(TurnType::kNineBallPushOut, kAll);
  CHECK_FALSE(rules::isShotRequired(s));
  CHECK(rules::isDecisionAllowed(s));
  s.turn_type = TurnType::kNineBallFirstShot;
  CHECK(rules::isShotRequired(s));
  CHECK_FALSE(rules::isPositionRequired(s));
  CHECK_FALSE(rules::isLegalTurnType(rules::GameType::kNineBall, TurnType::kBehindLine));
  CHECK_FALSE(rules::isLegalTurnType(rules::GameType::kNineBall, TurnType::kEightBallFoulOnBreak));
  CHECK(rules::isLegalTurnType(rules::GameType::kNineBall, TurnType::kNineBallPushOut));
  CHECK_FALSE(rules::isLegalTurnType(rules::GameType::kEightBall, TurnType::kNineBallFirstShot));
}

TEST_CASE("9-ball break", "[rules][nineball]") {
  SECTION("N1 legal, nothing down: the opponent takes the first shot") {
    GameState s = nineBall(TurnType::kBreak, kAll);
    const auto v = play(s, breakShot(), Shot().hit(0, 1).rail(2).rail(3).rail(4).rail(5));
    CHECK_FALSE(v.foul);
    CHECK(v.result == ShotResult::kOkLostTurn);
    CHECK(s.turn_type == TurnType::kNineBallFirstShot);
  }
  SECTION("N2 a ball down: the breaker takes the first shot") {
    GameState s = nineBall(TurnType::kBreak, kAll);
    const auto v = play(s, breakShot(), Shot().hit(0, 1).pocket(5, Pocket::kSW));
    CHECK(v.result == ShotResult::kOk);
    CHECK(s.turn_type == TurnType::kNineBallFirstShot);
  }
  SECTION("N3 three object-ball rails (cue rails do not count), nothing down: foul") {
    GameState s = nineBall(TurnType::kBreak, kAll);
    const auto v = play(s, breakShot(), Shot().hit(0, 1).rail(0).rail(0).rail(2).rail(3).rail(4));
    CHECK(v.foul);
    CHECK(v.result == ShotResult::kOkLostTurn);
    CHECK(s.turn_type == TurnType::kBallInHand);
    CHECK(s.fouls_opp == 1);  // the breaker, now the opponent
    CHECK(s.fouls == 0);
  }
  SECTION("N4 the 9 on a legal break wins") {
    GameState s = nineBall(TurnType::kBreak, kAll);
    const auto v = play(s, breakShot(), Shot().hit(0, 1).pocket(9, Pocket::kNE));
    CHECK(v.result == ShotResult::kOk);
    CHECK(s.turn_type == TurnType::kWin);
    CHECK(v.shooter_wins);
  }
  SECTION("N5 the 9 with a scratch: foul, the 9 is spotted") {
    GameState s = nineBall(TurnType::kBreak, kAll);
    const auto v =
        play(s, breakShot(), Shot().hit(0, 1).pocket(9, Pocket::kNE).pocket(0, Pocket::kSW));
    CHECK(v.foul);
    CHECK(s.turn_type == TurnType::kBallInHand);
    CHECK(s.table.find(9)->state == physics::BallState::kStationary);
  }
  SECTION("N6 the cue must start behind the head string") {
    GameState s = nineBall(TurnType::kBreak, kAll);
    rules::GameShot g = breakShot();
    g.cue_y = 1.5;
    physics::Rng rng(1);
    CHECK(rules::prepareShot(s, g, rules::Ruleset::kFastFiz, rng).result == ShotResult::kBadParams);
  }
}

TEST_CASE("9-ball shots after the break", "[rules][nineball]") {
  SECTION("N7 hitting a higher ball first is a foul even if it drops") {
    GameState s = nineBall(TurnType::kNormal, {2, 3, 9});
    const auto v = play(s, {}, Shot().hit(0, 3).pocket(3, Pocket::kSW));
    CHECK(v.foul);
    CHECK(s.turn_type == TurnType::kBallInHand);
    CHECK(physics::isPocketed(s.table.find(3)->state));  // it stays down
  }
  SECTION("N8 lowest first but no rail and nothing down: foul") {
    GameState s = nineBall(TurnType::kNormal, {2, 3, 9});
    CHECK(play(s, {}, Shot().hit(0, 2)).foul);
  }
  SECTION("N9 lowest first and a rail: legal, the turn passes, the counter resets") {
    GameState s = nineBall(TurnType::kNormal, {2, 3, 9});
    s.fouls = 2;
    const auto v = play(s, {}, Shot().hit(0, 2).rail(2));
    CHECK_FALSE(v.foul);
    CHECK(v.result == ShotResult::kOkLostTurn);
    CHECK(s.turn_type == TurnType::kNormal);
    CHECK(s.fouls_opp == 0);
  }
  SECTION("N10 a combination on the 9 wins") {
    GameState s = nineBall(TurnType::kNormal, {2, 3, 9});
    const auto v = play(s, {}, Shot().hit(0, 2).hit(2, 9).pocket(9, Pocket::kW));
    CHECK(v.result == ShotResult::kOk);
    CHECK(s.turn_type == TurnType::kWin);
  }
  SECTION("N11 a legal ball down keeps the table") {
    GameState s = nineBall(TurnType::kNineBallFirstShot, {2, 3, 9});
    const auto v = play(s, {}, Shot().hit(0, 2).pocket(2, Pocket::kW));
    CHECK(v.result == ShotResult::kOk);
    CHECK(s.turn_type == TurnType::kNormal);
  }
  SECTION("N12 the third consecutive foul loses") {
    GameState s = nineBall(TurnType::kNormal, {2, 3, 9});
    s.fouls = 2;
    s.cur_player_started = true;
    const auto v = play(s, {}, Shot().hit(0, 3).rail(3));
    CHECK(v.foul);
    CHECK(v.result == ShotResult::kOkLostTurn);
    CHECK(s.turn_type == TurnType::kWin);
    CHECK_FALSE(s.cur_player_started);  // the opponent is current, and the winner
  }
  SECTION("N13 a second foul does not lose") {
    GameState s = nineBall(TurnType::kNormal, {2, 3, 9});
    s.fouls = 1;
    play(s, {}, Shot().hit(0, 3).rail(3));
    CHECK(s.turn_type == TurnType::kBallInHand);
    CHECK(s.fouls_opp == 2);
  }
  SECTION("N14 a foul that drops the 9 spots it") {
    GameState s = nineBall(TurnType::kNormal, {2, 3, 9});
    play(s, {}, Shot().hit(0, 3).pocket(9, Pocket::kNW));
    CHECK(s.turn_type == TurnType::kBallInHand);
    CHECK(s.table.find(9)->state == physics::BallState::kStationary);
    CHECK(s.table.find(9)->pos.x == physics::kFootSpotX);
  }
}

TEST_CASE("9-ball push-out", "[rules][nineball]") {
  rules::GameShot push;
  push.decision = Decision::kNineBallPushOut;
  SECTION("N15 a push-out waives the contact and rail rules") {
    GameState s = nineBall(TurnType::kNineBallFirstShot, {2, 3, 9});
    const auto v = play(s, push, Shot().roll(0));
    CHECK_FALSE(v.foul);
    CHECK(v.result == ShotResult::kOkLostTurn);
    CHECK(s.turn_type == TurnType::kNineBallPushOut);
  }
  SECTION("N16 a push-out scratch is still a foul") {
    GameState s = nineBall(TurnType::kNineBallFirstShot, {2, 3, 9});
    const auto v = play(s, push, Shot().pocket(0, Pocket::kSE));
    CHECK(v.foul);
    CHECK(s.turn_type == TurnType::kBallInHand);
  }
  SECTION("N17 a 9 dropped on a push-out is spotted") {
    GameState s = nineBall(TurnType::kNineBallFirstShot, {2, 3, 9});
    play(s, push, Shot().hit(0, 9).pocket(9, Pocket::kSE));
    CHECK(s.turn_type == TurnType::kNineBallPushOut);
    CHECK(s.table.find(9)->state == physics::BallState::kStationary);
  }
  SECTION("N18 a push-out decision outside the first shot is ignored") {
    GameState s = nineBall(TurnType::kNormal, {2, 3, 9});
    CHECK(play(s, push, Shot().roll(0)).foul);
  }
  SECTION("N19 answering a push-out") {
    physics::Rng rng(1);
    GameState s = nineBall(TurnType::kNineBallPushOut, {2, 3, 9});
    s.cur_player_started = false;
    GameState keep = s;
    CHECK(rules::prepareShot(keep, decision(Decision::kKeepShooting), rules::Ruleset::kFastFiz, rng)
              .result == ShotResult::kOk);
    CHECK(keep.turn_type == TurnType::kNormal);
    CHECK_FALSE(keep.cur_player_started);
    GameState back = s;
    CHECK(rules::prepareShot(back, decision(Decision::kNineBallPushOut), rules::Ruleset::kFastFiz,
                             rng)
              .result == ShotResult::kOkLostTurn);
    CHECK(back.turn_type == TurnType::kNormal);
    CHECK(back.cur_player_started);
    GameState bad = s;
    CHECK(rules::prepareShot(bad, decision(Decision::kRerack), rules::Ruleset::kFastFiz, rng)
              .result == ShotResult::kBadParams);
    CHECK(bad.turn_type == TurnType::kNineBallPushOut);
  }
}

TEST_CASE("9-ball lowest ball and foul counters at a side switch", "[rules][nineball]") {
  CHECK(rules::nine_ball::lowestBall(table({4, 7, 9}, 9)) == 4);
  CHECK(rules::nine_ball::lowestBall(table({}, 9)) == physics::kUnknownBall);
  GameState s = nineBall(TurnType::kNormal, kAll);
  s.fouls = 2;
  s.fouls_opp = 1;
  rules::switchSides(s);
  CHECK(s.fouls == 1);
  CHECK(s.fouls_opp == 2);
}
