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

// Off-break at x1, seed 3939, game 293, before shot 8 (stripes to shoot; the 9 and the 10 left,
// then the 8): every way of potting the 9 leaves the 10 without a direct shot or with a thin one.
inline constexpr const char* kGame293BeforeShot8 =
    "1 0 598.766 600 1 16 0.028575 1 0 0.63533213533699783859 0.10190476544736110087 "
    "0.028574999999999999706 1 1 0.3830404319263995272 1.4853906564069545571 "
    "0.028574999999999999706 1 2 0.91171027391541470397 1.0441974201150270307 "
    "0.028574999999999999706 7 3 0.058286554812740698495 2.1879298088822207724 "
    "0.028574999999999999706 1 4 1.0537454216956010367 0.65840956269832828784 "
    "0.028574999999999999706 1 5 0.20136046103731417012 1.9539250620759769372 "
    "0.028574999999999999706 1 6 0.48880460433678979415 0.92132190404181912857 "
    "0.028574999999999999706 1 7 0.3914897507705141777 2.1982553036359533394 "
    "0.028574999999999999706 1 8 0.14088879043491825405 1.0149444367956892421 "
    "0.028574999999999999706 1 9 0.88064306776051493042 0.70622213036498260319 "
    "0.028574999999999999706 1 10 1.0783802433261937548 0.55673262251134680856 "
    "0.028574999999999999706 10 11 1.057853648379822209 0.048210394310342519208 "
    "0.028574999999999999706 5 12 0.042941378490965978476 0.06341536743955425437 "
    "0.028574999999999999706 8 13 1.0574898035293198717 2.1881534505401605273 "
    "0.028574999999999999706 10 14 1.0536528852353306274 0.044009631165850812695 "
    "0.028574999999999999706 5 15 0.054895082742416390076 0.051461663188103773381  0 0";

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
