// The break at decision time (issue 8 item 5, thesis §4.4.1): the stored break
// (agent/break/stored_break.h, found offline by the break search) competes with the five break
// shots JPool's particle swarm found on FastFiz (thesis table 4.1; our physics reproduces
// FastFiz, so they carry over), each sampled under the game's noise by the same selection as any
// shot: a break that keeps the table and leaves the cue ball a shot rates highest.
#pragma once

#include <vector>

#include "agent/planner/aiming.h"

namespace ghostball::agent::planner {

// The break variants and, per variant, the placed state (cue ball at the break spot) it is
// sampled from. Spots that are not valid on `state` are skipped.
void breakVariants(const rules::GameState& state, std::vector<Variant>& variants,
                   std::vector<rules::GameState>& placed, Scratch& scratch);

}  // namespace ghostball::agent::planner
