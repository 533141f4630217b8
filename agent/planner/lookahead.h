// Depth 2 (issue 19 parts 2 and 3; CueCard's second level): the last few variants of the
// selection are compared on what their outcomes leave, not only on the depth-1 rating. For each
// finalist, its first `lookahead_outcomes` samples are replayed (the same noise draws the
// selection used), and each outcome is searched one level deeper for whoever shoots next: the
// easiest next shots are aimed and sampled under the match's own noise, and the best one's
// success is that player's next-shot chance (a win counts 1 for us; a foul, ball in hand, 1 for
// the opponent). A finalist's score is its depth-1 mean + lambda_next × our mean chance (of
// keeping the turn twice in a row) − lambda_opponent × the opponent's (of potting after we pass
// the turn: what a safety is for). Run-outs are products of such chances, and the depth-1 terms
// A and B are only geometric stand-ins for them. With lookahead_plan_samples the second level is
// the planner itself and the score an expectimax (lookAhead below).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <vector>

#include "agent/planner/aiming.h"
#include "agent/planner/selection.h"
#include "agent/planner/worker_pool.h"
#include "physics/noise.h"
#include "rules/game_state.h"

namespace ghostball::agent::planner {

// The chance that the shooter to play on `next` keeps the turn with its best next shot, estimated
// by aiming the `lookahead_candidates` easiest step-tree shots (no spin, two speeds) and sampling
// the two widest-windowed of them `lookahead_samples` times each under `noise`. 1 for a won game,
// 0 when no shot is found.
double nextShotChance(const rules::GameState& next, const PlannerParams& params,
                      const physics::Noise& noise, Scratch& scratch, std::uint64_t seed);

struct Lookahead {
  int best = -1;                        // the chosen variant; −1: depth 2 did not run
  std::vector<int> finalists;           // variant indices compared, best depth-1 mean first
  std::vector<double> chance;           // per finalist: mean chance of keeping the turn twice
  std::vector<double> opponent_chance;  // per finalist: the opponent's mean chance to pot next
  int outcomes = 0;                     // outcomes searched one level deeper
};

// `params` as depth 2 runs them without noise: `noiseless_finalists` finalists, one outcome each,
// one sample per next shot (every sample would be the same).
PlannerParams noiselessLookahead(const PlannerParams& params);

// The second level as a whole planner (lookahead_plan_samples): our next decision on the state,
// planned from `seed`, as its estimated success and value (rating.h units). Called from the
// thread that called lookAhead, between its pool runs, so it may use the pool itself.
struct NextPlan {
  double success = 0.0;
  double value = 0.0;
};
using PlanNext = std::function<NextPlan(const rules::GameState&, std::uint64_t seed)>;

// Re-ranks the selection's finalists by their depth-2 score (see above). Runs only when
// lookahead_finalists > 1 (without noise: noiseless_finalists > 1, noiselessLookahead) and the
// deadline has not passed; a deadline that cuts it short leaves the depth-1 choice (best −1).
// With `plan_next` (under noise only) depth 2 is an expectimax instead: an outcome where we
// shoot again is worth the value of our next decision there (plan_next), which replaces the
// depth-1 position terms' guess at it; passed turns keep their depth-1 value (no search for the
// opponent). A finalist's score is its depth-1 mean plus the mean of (expectimax − depth-1
// value) over its outcomes searched: the same expectation with far less spread.
Lookahead lookAhead(const std::vector<Variant>& variants,
                    const std::vector<rules::GameState>& placed, const Selection& sel,
                    const PlannerParams& params, const physics::Noise& noise, WorkerPool& pool,
                    std::vector<Scratch>& scratch, std::uint64_t seed,
                    std::chrono::steady_clock::time_point deadline,
                    const PlanNext* plan_next = nullptr);

}  // namespace ghostball::agent::planner
