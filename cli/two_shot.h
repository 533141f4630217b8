// `ghostball plan --two-shot M` (issue 19): an audit of one decision two shots deep. The
// planner's best-sampled variants are each executed M times under the game's noise, and from
// every execution that keeps the turn the full planner plans the next shot; its estimated
// success, averaged over the executions, is the variant's chance of keeping the turn twice.
// It is the depth-2 answer the planner's own rating (term A, lookahead.h) approximates, at a
// cost no decision can pay, for finding where the depth-1 choice loses.
#pragma once

#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/planner/jpool_player.h"
#include "physics/noise.h"
#include "rules/game_state.h"

namespace ghostball::cli {

struct TwoShotOptions {
  int variants = 6;     // the plan's rated variants audited, most sampled first (safeties skipped)
  int executions = 16;  // noisy executions of each
  int threads = 1;      // the next-shot planner's
  std::uint64_t seed = 1;
};

struct TwoShotRow {
  agent::planner::RatedVariant variant;
  bool chosen = false;      // the plan's shot
  double kept_once = 0.0;   // executions that kept the turn (or won)
  double kept_twice = 0.0;  // their mean next-shot success (a win counts 1)
};

std::vector<TwoShotRow> auditTwoShots(const rules::GameState& state,
                                      const agent::planner::Plan& plan,
                                      const agent::planner::PlannerParams& params,
                                      const physics::Noise& noise, const TwoShotOptions& options);

nlohmann::json twoShotToJson(const std::vector<TwoShotRow>& rows);

}  // namespace ghostball::cli
