// 8-ball: FastFiz's rules exactly as implemented (spec §10.2–10.4), and the `bca` ruleset, which
// differs only where docs/rules.md lists it.
#pragma once

#include "physics/events.h"
#include "physics/rng.h"
#include "physics/table_state.h"
#include "rules/game.h"

namespace ghostball::rules::eight_ball {

// Pre-processing after time charging and concession: the two decision turn types, cue
// placement and the parameter checks (spec §10.2 step 2–3).
ShotReport prepare(GameState& state, const GameShot& shot, Ruleset ruleset, physics::Rng& rng);

// The break (§10.3) or any other shot (§10.4). Pure.
Verdict judge(const GameState& placed, const GameShot& shot, const physics::ShotSummary& summary,
              const physics::TableState& post, Ruleset ruleset);

}  // namespace ghostball::rules::eight_ball
