// Shared by the planner tests (agent_planner_test.cpp, nine_ball_play_test.cpp): a planner cheap
// enough for a unit test, and a shot played on a state without noise.
#pragma once

#include "agent/planner/params.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "rules/game.h"

namespace planner_test {

inline ghostball::agent::planner::PlannerParams fastParams() {
  ghostball::agent::planner::PlannerParams p;
  p.samples_total = 64;
  p.max_candidates = 6;
  return p;
}

inline ghostball::rules::ShotReport playNoiseless(ghostball::rules::GameState& s,
                                                  const ghostball::rules::GameShot& shot) {
  ghostball::physics::Simulator sim;
  ghostball::physics::Rng rng(1);
  return ghostball::rules::executeShot(s, shot, sim, rng);
}

}  // namespace planner_test
