// Shared by the planner tests (agent_planner_test.cpp, agent_lookahead_test.cpp,
// nine_ball_play_test.cpp): a planner cheap enough for a unit test, a mid-game position, and a
// shot played on a state without noise.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <utility>

#include "agent/planner/params.h"
#include "physics/constants.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "rules/game.h"

namespace planner_test {

// A mid-game position: the racked 8-ball table after FastFiz's default break, played without
// noise (the rack's dither drawn from `seed`).
inline ghostball::rules::GameState afterBreak(std::uint64_t seed) {
  using namespace ghostball;
  physics::Rng rng(seed);
  rules::GameState s = rules::rackedState(rules::GameType::kEightBall, rng);
  rules::GameShot brk;
  brk.params = {0.0, 0.0, 5.0, 270.0, 6.0};
  brk.cue_x = 0.5 * physics::kTableWidth;
  brk.cue_y = physics::kHeadStringY;
  physics::Simulator sim;
  rules::executeShot(s, brk, sim, rng);
  return s;
}

inline ghostball::agent::planner::PlannerParams fastParams() {
  ghostball::agent::planner::PlannerParams p;
  p.samples_total = 64;
  p.max_candidates = 6;
  return p;
}

// Cue ball, ball 1 and the 8, plus `stripes` of the opponent's; every other ball pocketed. The
// solids player to shoot.
inline ghostball::rules::GameState fewBalls(
    ghostball::physics::Vec2 cue, ghostball::physics::Vec2 one, ghostball::physics::Vec2 eight,
    std::initializer_list<std::pair<ghostball::physics::BallId, ghostball::physics::Vec2>> stripes =
        {},
    ghostball::rules::TurnType turn = ghostball::rules::TurnType::kNormal) {
  namespace physics = ghostball::physics;
  ghostball::rules::GameState s;
  s.turn_type = turn;
  s.open_table = false;
  s.solids = true;
  s.table.setBall(physics::kCueBall, physics::BallState::kStationary, cue);
  s.table.setBall(1, physics::BallState::kStationary, one);
  s.table.setBall(physics::kEightBall, physics::BallState::kStationary, eight);
  for (physics::BallId id = 2; id <= 15; ++id) {
    if (id == physics::kEightBall) continue;
    s.table.setBall(id, physics::BallState::kPocketedSE, {physics::kTableWidth, 0.0});
  }
  for (const auto& [id, at] : stripes) s.table.setBall(id, physics::BallState::kStationary, at);
  return s;
}

inline ghostball::rules::ShotReport playNoiseless(ghostball::rules::GameState& s,
                                                  const ghostball::rules::GameShot& shot) {
  ghostball::physics::Simulator sim;
  ghostball::physics::Rng rng(1);
  return ghostball::rules::executeShot(s, shot, sim, rng);
}

}  // namespace planner_test
