// The `bca` ruleset (docs/rules.md, "bca cases"), each case set against FastFiz's outcome for
// the same shot. Expectations come from the rules text, not from running the code.
#include <catch2/catch.hpp>

#include "physics/constants.h"
#include "rules/bca.h"
#include "rules/game.h"
#include "rules_test_support.h"

using namespace ghostball;
using namespace rules_test;
using rules::GameState;
using rules::Ruleset;
using rules::ShotResult;
using rules::TurnType;

namespace {

constexpr Ruleset kBca = Ruleset::kBca;
constexpr Ruleset kFf = Ruleset::kFastFiz;

GameState closedSolids(std::initializer_list<BallId> balls, TurnType t = TurnType::kNormal) {
  GameState s;
  s.turn_type = t;
  s.open_table = false;
  s.solids = true;
  s.table = table(balls);
  return s;
}

GameState open(std::initializer_list<BallId> balls, TurnType t = TurnType::kNormal) {
  GameState s;
  s.turn_type = t;
  s.table = table(balls);
  return s;
}

ShotResult prepared(GameState s, const rules::GameShot& g, Ruleset r) {
  physics::Rng rng(1);
  const rules::ShotReport rep = rules::prepareShot(s, g, r, rng);
  return rep.needs_physics ? ShotResult::kOk : rep.result;
}

rules::GameShot placedCall(BallId b, Pocket p, double x, double y) {
  rules::GameShot g = call(b, p);
  g.cue_x = x;
  g.cue_y = y;
  return g;
}

}  // namespace

TEST_CASE("B1-B4 behind the head string, checked correctly", "[rules][bca]") {
  // Ball 2 in front of the line (table() puts it at y = 0.3); ball 3 moved behind it.
  auto state = [] {
    GameState s = open({2, 3, 4, 9, 10}, TurnType::kBehindLine);
    s.table.find(3)->pos = {0.3, 1.95};
    return s;
  };
  const rules::GameShot g = placedCall(2, Pocket::kSW, 0.6, 1.8);
  SECTION("B1 an event still behind the line, then a ball in front: legal in both") {
    for (Ruleset r : {kFf, kBca}) {
      GameState s = state();
      CHECK_FALSE(play(s, g, Shot().roll(0, 1.75).hit(0, 2, 0.36).rail(2), r).foul);
    }
  }
  SECTION("B2 straight across the line into a ball in front: FastFiz fouls, bca does not") {
    GameState f = state(), b = state();
    CHECK(play(f, g, Shot().hit(0, 2, 0.36).rail(2), kFf).foul);
    CHECK_FALSE(play(b, g, Shot().hit(0, 2, 0.36).rail(2), kBca).foul);
  }
  SECTION("B3 a ball behind the line hit directly: FastFiz allows it, bca fouls") {
    const rules::GameShot g3 = placedCall(3, Pocket::kNW, 0.6, 1.8);
    GameState f = state(), b = state();
    CHECK_FALSE(play(f, g3, Shot().roll(0, 1.85).hit(0, 3, 1.9).rail(3), kFf).foul);
    CHECK(play(b, g3, Shot().roll(0, 1.85).hit(0, 3, 1.9).rail(3), kBca).foul);
  }
  SECTION("B4 a ball behind the line after the cue went out and came back: bca allows it") {
    const rules::GameShot g3 = placedCall(3, Pocket::kNW, 0.6, 1.8);
    GameState b = state();
    CHECK_FALSE(
        play(b, g3, Shot().rail(0, physics::kBallRadius).hit(0, 3, 1.9).rail(3), kBca).foul);
  }
}

TEST_CASE("B5-B6 the 8 must drop in the called pocket", "[rules][bca]") {
  SECTION("B5 group cleared, 8 called SW, drops NE after a rail: FastFiz win, bca loss") {
    GameState f = closedSolids({8, 9, 10}), b = closedSolids({8, 9, 10});
    const Shot shot = Shot().hit(0, 8).rail(8).pocket(8, Pocket::kNE);
    CHECK(play(f, call(8, Pocket::kSW), shot, kFf).shooter_wins);
    const auto v = play(b, call(8, Pocket::kSW), shot, kBca);
    CHECK(v.game_over);
    CHECK_FALSE(v.shooter_wins);
    CHECK(v.result == ShotResult::kOkLostTurn);
  }
  SECTION("B6 the 8 called and made: bca win") {
    GameState b = closedSolids({8, 9, 10});
    const auto v = play(b, call(8, Pocket::kNE), Shot().hit(0, 8).pocket(8, Pocket::kNE), kBca);
    CHECK(v.shooter_wins);
    CHECK(b.turn_type == TurnType::kWin);
  }
}

TEST_CASE("B7 the group comes from the first legally pocketed ball", "[rules][bca]") {
  const Shot shot = Shot().hit(0, 3).pocket(10, Pocket::kNE).pocket(3, Pocket::kSW);
  GameState f = open({2, 3, 8, 9, 10}), b = open({2, 3, 8, 9, 10});
  play(f, call(3, Pocket::kSW), shot, kFf);
  play(b, call(3, Pocket::kSW), shot, kBca);
  CHECK_FALSE(f.open_table);
  CHECK(f.solids);  // FastFiz: the called 3
  CHECK_FALSE(b.open_table);
  CHECK_FALSE(b.solids);  // bca: the 10 dropped first
  CHECK(b.turn_type == TurnType::kNormal);
}

TEST_CASE("B8-B11 explicit safety call (ball 16) and call validation", "[rules][bca]") {
  SECTION("B8 a safety that drops an own ball: no foul, the turn passes, balls stay down") {
    GameState b = closedSolids({2, 3, 8, 9});
    const auto v = play(b, call(physics::kUnknownBall, Pocket::kUnknown),
                        Shot().hit(0, 2).pocket(2, Pocket::kW), kBca);
    CHECK_FALSE(v.foul);
    CHECK(v.result == ShotResult::kOkLostTurn);
    CHECK(physics::isPocketed(b.table.find(2)->state));
  }
  SECTION("B9 the same shot with no rail: FastFiz's no-rail foul, bca's pocketed ball suffices") {
    GameState f = closedSolids({2, 3, 8, 9});
    CHECK(play(f, call(physics::kUnknownBall, Pocket::kUnknown),
               Shot().hit(0, 2).pocket(2, Pocket::kW), kFf)
              .foul);
  }
  SECTION("B10 calls that can never be legal are rejected by bca, accepted by FastFiz") {
    const GameState s = closedSolids({2, 3, 8, 9});
    const rules::GameShot calls[] = {call(9, Pocket::kSW),                   // opponent's ball
                                     call(8, Pocket::kSW),                   // 8 before clearing
                                     call(5, Pocket::kSW),                   // already pocketed
                                     call(2, Pocket::kUnknown),              // no pocket
                                     call(physics::kCueBall, Pocket::kSW)};  // the cue ball
    for (const auto& g : calls) {
      CHECK(prepared(s, g, kFf) == ShotResult::kOk);
      CHECK(prepared(s, g, kBca) == ShotResult::kBadParams);
    }
    CHECK(prepared(s, call(3, Pocket::kNE), kBca) == ShotResult::kOk);
    CHECK(prepared(s, call(physics::kUnknownBall, Pocket::kUnknown), kBca) == ShotResult::kOk);
    CHECK(prepared(closedSolids({8, 9}), call(8, Pocket::kNE), kBca) == ShotResult::kOk);
    CHECK(prepared(open({2, 8, 9}), call(8, Pocket::kNE), kBca) == ShotResult::kBadParams);
  }
  SECTION("B11 pocketing the opponent's ball is a foul (thesis §1.1)") {
    GameState f = closedSolids({2, 3, 8, 9}), b = closedSolids({2, 3, 8, 9});
    const Shot shot = Shot().hit(0, 2).pocket(2, Pocket::kW).pocket(9, Pocket::kNE);
    CHECK(play(f, call(2, Pocket::kW), shot, kFf).result == ShotResult::kOk);
    const auto v = play(b, call(2, Pocket::kW), shot, kBca);
    CHECK(v.foul);
    CHECK(b.turn_type == TurnType::kBallInHand);
  }
}

TEST_CASE("B12-B15 ball-in-hand placement is validated", "[rules][bca]") {
  const GameState bih = closedSolids({2, 3, 8, 9}, TurnType::kBallInHand);
  const physics::Vec2 two = bih.table.find(2)->pos;
  SECTION("B12 a free spot is accepted by both") {
    CHECK(prepared(bih, placedCall(2, Pocket::kW, 0.5, 1.2), kBca) == ShotResult::kOk);
  }
  SECTION("B13 on top of a ball: bca rejects, FastFiz places it anyway") {
    const auto g = placedCall(2, Pocket::kW, two.x + 0.01, two.y);
    CHECK(prepared(bih, g, kFf) == ShotResult::kOk);
    CHECK(prepared(bih, g, kBca) == ShotResult::kBadParams);
  }
  SECTION("B14 off the table or into a cushion: bca rejects") {
    CHECK(prepared(bih, placedCall(2, Pocket::kW, -0.2, 1.0), kFf) == ShotResult::kOk);
    CHECK(prepared(bih, placedCall(2, Pocket::kW, -0.2, 1.0), kBca) == ShotResult::kBadParams);
    CHECK(prepared(bih, placedCall(2, Pocket::kW, 0.01, 1.0), kBca) == ShotResult::kBadParams);
    CHECK(prepared(bih, placedCall(2, Pocket::kW, physics::kBallRadius, 1.0), kBca) ==
          ShotResult::kOk);  // frozen to the cushion is on the table
  }
  SECTION("B15 behind the line: y below the head string is rejected by both") {
    GameState bl = bih;
    bl.turn_type = TurnType::kBehindLine;
    CHECK(prepared(bl, placedCall(2, Pocket::kW, 0.5, 1.6), kFf) == ShotResult::kBadParams);
    CHECK(prepared(bl, placedCall(2, Pocket::kW, 0.5, 1.6), kBca) == ShotResult::kBadParams);
    CHECK(prepared(bl, placedCall(2, Pocket::kW, 0.5, physics::kHeadStringY), kBca) ==
          ShotResult::kOk);
  }
}

TEST_CASE("B16-B17 break and open-table differences", "[rules][bca]") {
  SECTION("B16 four rail events by the cue and one object ball: FastFiz legal, bca illegal") {
    const Shot shot = Shot().hit(0, 1).rail(0).rail(0).rail(0).rail(1);
    GameState f = open({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}, TurnType::kBreak);
    GameState b = f;
    rules::GameShot g;
    g.cue_x = 0.558;
    g.cue_y = 1.9;
    play(f, g, shot, kFf);
    play(b, g, shot, kBca);
    CHECK(f.turn_type == TurnType::kNormal);
    CHECK(b.turn_type == TurnType::kEightBallFoulOnBreak);
  }
  SECTION("B16b four distinct object balls on a cushion: legal for bca") {
    GameState b = open({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}, TurnType::kBreak);
    rules::GameShot g;
    g.cue_x = 0.558;
    g.cue_y = 1.9;
    play(b, g, Shot().hit(0, 1).rail(1).rail(2).rail(3).rail(4), kBca);
    CHECK(b.turn_type == TurnType::kNormal);
  }
  SECTION("B17 the 8 first on an open table: no foul in FastFiz, a foul in bca") {
    const Shot shot = Shot().hit(0, 8).rail(8);
    GameState f = open({2, 8, 9}), b = open({2, 8, 9});
    CHECK_FALSE(play(f, call(2, Pocket::kW), shot, kFf).foul);
    CHECK(play(b, call(2, Pocket::kW), shot, kBca).foul);
  }
}
