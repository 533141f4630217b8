// Selection (issue 8 item 3, thesis §4.1–4.2): Monte-Carlo sampling of every variant under the
// game's noise model, depth 1, each sample judged by the rules and rated (rating.h), with the
// samples spent by successive halving: every variant gets samples_first_round samples, the
// better half by mean value survives and the per-variant sample target doubles, until one
// variant is left with samples_total samples (the thesis's 400) or the deadline passes.
//
// Sample k of variant j draws its noise from sampleSeed(params, seed, j, k) (taskSeed(seed, j, k),
// or taskSeed(seed, 0, k) with common_noise) and writes only its own slot,
// so the chosen shot depends on (seed, variants) alone — not on the thread count or scheduling —
// as long as the deadline does not cut a round short (then it is the best mean so far).
#pragma once

#include <chrono>
#include <cstdint>
#include <vector>

#include "agent/planner/aiming.h"
#include "agent/planner/worker_pool.h"
#include "physics/noise.h"

namespace ghostball::agent::planner {

struct VariantStats {
  int samples = 0;
  double mean = 0.0;     // mean sample value
  double success = 0.0;  // fraction of samples where the shooter kept the turn or won
  double foul = 0.0;     // fraction of samples with a foul
  double lost = 0.0;     // fraction that lost the game
};

struct Selection {
  int best = -1;  // index into the variants, −1 when there were none
  std::vector<VariantStats> stats;
  int rounds = 0;
  long total_samples = 0;
  bool deadline_hit = false;
};

// The seed of sample k of variant `variant` (see common_noise in params.h).
std::uint64_t sampleSeed(const PlannerParams& params, std::uint64_t seed, int variant, int k);

// placed[v.placement] is the state each variant is sampled from.
Selection selectBySuccessiveHalving(const std::vector<Variant>& variants,
                                    const std::vector<rules::GameState>& placed,
                                    const Evaluator& evaluator, const physics::Noise& noise,
                                    WorkerPool& pool, std::vector<Scratch>& scratch,
                                    std::uint64_t seed,
                                    std::chrono::steady_clock::time_point deadline);

}  // namespace ghostball::agent::planner
