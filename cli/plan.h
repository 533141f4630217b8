// `ghostball plan STATE` (issue 8 item 7): the jpool planner's answer for one FastFiz GameState
// string and a noise model, as one JSON object, with the planner's own estimate of its success
// and the state it expects the shot to leave when played without noise — so any choice can be
// replayed and audited outside the agent.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "agent/planner/jpool_player.h"
#include "rules/game_state.h"

namespace ghostball::cli {

struct PlanOptions {
  std::string state;        // GameState string, a file holding one, or "" / "-": stdin
  double noise = 1.0;       // FastFiz Gaussian factor; 0: none
  std::string params_file;  // planner parameters; "" = defaults
  int threads = 1;
  std::uint64_t seed = 1;
  double seconds = 0.0;        // thinking budget; 0: from the state's clock (params when unlimited)
  bool dump_params = false;    // print the parameters in force (defaults or --params) instead
  std::string game = "eight";  // rules::gameTypeName; the state must be a game of this type
  int two_shot = 0;            // > 0: audit the decision two shots deep with this many
                               // executions per variant (two_shot.h); 0: off
  int two_shot_variants = 6;
  std::uint64_t two_shot_seed = 0;  // the audit's executions; 0: `seed` (fresh draws on the
                                    // same plan: another value)
};

// The JSON answer. Fields: state (input, re-encoded), game ("eight", "nine"), noise, kind,
// decision, params {a, b, theta, phi, v}, cue {x, y} or null, ball, pocket, estimate {success,
// foul, value, samples, variants, candidates, naive_failed, repaired, total_samples, deadline_hit,
// seconds}, expected {result, state} — the rules' answer to the shot without noise (re-spotting
// with physics::Rng(expected_rng_seed)). With two_shot > 0 also two_shot: the audit of
// two_shot.h, one object per variant {chosen, ball, pocket, params, samples, value, success,
// kept_once, kept_twice}.
nlohmann::json planToJson(const rules::GameState& state, const agent::planner::Plan& plan,
                          double noise_factor);
inline constexpr std::uint64_t kExpectedRngSeed = 1;

int runPlan(const PlanOptions& options, std::istream& in, std::ostream& out);

}  // namespace ghostball::cli
