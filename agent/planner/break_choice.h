// The break at decision time (issue 8 item 5, thesis §4.4.1). 8-ball: the run-out break stored
// for the game's noise level (agent/break/stored_break.h, issue 19) where there is one; else the
// stored breaks (found offline by the break search) compete with the five break shots JPool's
// particle swarm found on FastFiz (thesis table 4.1; our physics reproduces FastFiz, so they
// carry over), each sampled under the game's noise by the same selection as any shot: a break
// that keeps the table and leaves the cue ball a shot rates highest.
#pragma once

#include <vector>

#include "agent/planner/aiming.h"

namespace ghostball::agent::planner {

// The break variants and, per variant, the placed state (cue ball at the break spot) it is
// sampled from. Spots that are not valid on `state` are skipped. 8-ball: `params.breaks` when
// given; else the run-out break alone (`params.runout_break`, where one is stored); else the
// breaks stored for every noise level and table 4.1's compete. 9-ball: only the break stored for
// the noise level
// nearest the game's (`noise_scale`, ×E_FastFiz), which was searched and measured at that level:
// successive halving's first round of 8 samples cannot tell breaks a few percent apart (with all
// three competing, 170 of 200 x1 breaks kept the turn, against 171 with the x1 break alone).
void breakVariants(const rules::GameState& state, std::vector<Variant>& variants,
                   std::vector<rules::GameState>& placed, Scratch& scratch, double noise_scale,
                   const PlannerParams& params);

}  // namespace ghostball::agent::planner
