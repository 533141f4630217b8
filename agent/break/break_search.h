// The offline break search (issue 8 item 5, thesis §4.4.1): a particle swarm over the seven
// break variables (a, b, θ, φ, V0, cue x, y) maximising the break's measured success on our
// physics under shot noise, each particle scored on one seeded set of racks × noise draws.
//
// A break succeeds (our reading of table 4.1's "%", which the thesis rates "by probability of
// success"): the referee accepts it, at least one object ball drops, there is no foul, the 8 stays
// on the table and the breaker shoots again on a normal turn. FastFiz also keeps the turn after
// four rail contacts without a pocket (§10.3); we do not count that as success because the
// breaker then faces a closed rack. "with shot" additionally asks that greedy's straight-in
// candidate list (agent/players.h ghostShots) is not empty afterwards: a cheap position term.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "agent/break/proportion.h"
#include "physics/noise.h"
#include "physics/simulator.h"
#include "rules/game_state.h"

namespace ghostball::agent {

struct BreakMeasure {
  Proportion success;  // successful breaks
  // 8-ball: breaks after which the breaker shoots again on a normal turn, a ball down or not
  // (FastFiz also keeps the turn after four rail contacts, spec §10.3; 9-ball: as success).
  Proportion kept;
  // Successful breaks (kept breaks with `keep_turn`) leaving a straight-in shot.
  Proportion with_shot;
  Proportion pocketed;  // breaks that dropped an object ball (a foul or not)
  // Over the successful (with `keep_turn`: kept) breaks, the object balls left on the table with no
  // other object ball within 4R of them (out of the rack's cluster; 9-ball's objective, see .cpp).
  Proportion open_balls;
};

// Seed of sample k of a sample set: sets with different `set_seed` share no rack or noise draw.
std::uint64_t breakSampleSeed(std::uint64_t set_seed, int k);

// Plays `shot` (cue_x, cue_y: the placement behind the head string) on `samples` racks of
// `game`, each with its own noise draw, and counts the outcomes. A placement the referee refuses
// or a shot made impossible by the noise counts as a failure. 9-ball (spec §10.5): success is an
// object ball down without a foul (the breaker then shoots TT_NINEBALL_FIRST_SHOT), or the 9
// down legally, which wins; "with shot" asks for a straight-in shot on the lowest ball.
BreakMeasure measureBreak(const rules::GameShot& shot, const physics::Noise& noise,
                          std::uint64_t set_seed, int samples, physics::Simulator& sim,
                          rules::Ruleset ruleset = rules::Ruleset::kFastFiz,
                          rules::GameType game = rules::GameType::kEightBall,
                          bool keep_turn = false);

// A break from the seven variables: a, b in mm, θ, φ in degrees, V0 in m/s, x, y in m.
rules::GameShot breakShot(double a, double b, double theta, double phi, double v, double x,
                          double y);
// FastFiz's default break (a = b = 0, θ = 5°, φ = 270°, V0 = 6 m/s from (W/2, head string)).
rules::GameShot fastFizDefaultBreak();
// The five breaks of the thesis's table 4.1, (a) to (e).
std::vector<rules::GameShot> thesisBreaks();

struct BreakSearchOptions {
  physics::Noise noise = physics::Noise::fastfiz(1.0);
  std::uint64_t seed = 1;
  // The defaults take about a minute on one core (~4000 break simulations/s).
  int particles = 40;
  int iterations = 40;
  int samples = 80;       // racks × noise draws per particle evaluation (the training set)
  int finalists = 6;      // the best personal bests, re-measured on a fresh selection set
  int selection = 400;    // samples of the selection set
  int validation = 2000;  // samples of the fresh validation set the result is reported on
  rules::Ruleset ruleset = rules::Ruleset::kFastFiz;
  rules::GameType game = rules::GameType::kEightBall;  // the rack broken (spec §9)
  // Weight of the balls' openness after a successful break (success × open_balls) in the
  // objective; 0: not counted. 9-ball runs end at the rack's frozen back rows otherwise.
  double open_weight = 0.0;
  // 8-ball: score the turn kept (`kept`) in place of `success`, and measure the shot left and the
  // open balls over kept breaks; `success` (a ball down as well) then weighs `pocket_weight`.
  // The planner's run-out after a kept break is what an off-break game is (issue 19): a soft
  // four-rail break keeps the turn more often, a hard one leaves fewer balls and a wider table.
  bool keep_turn = false;
  double pocket_weight = 0.0;
};

struct BreakSearchResult {
  rules::GameShot best;
  double training_score = 0.0;       // the swarm's objective of `best` on the training set
  BreakMeasure validation;           // `best` on the validation set
  BreakMeasure fastfiz_default;      // FastFiz's default break on the same validation set
  std::vector<BreakMeasure> thesis;  // table 4.1's breaks (a)–(e) on the same validation set
  long long simulations = 0;
};

// Progress: the iteration just finished (from 1) and the best objective so far.
using BreakProgress = std::function<void(int iteration, int iterations, double best)>;

// Deterministic: the same options give the same result.
BreakSearchResult searchBreak(const BreakSearchOptions& options,
                              const BreakProgress& progress = {});

}  // namespace ghostball::agent
