// Safeties (issue 8 item 5, thesis §4.4.3): shots that call nothing and aim to touch one of the
// shooter's balls first, so there is no foul, at a few cut offsets and speeds. Each is checked
// once without noise (a foul is dropped); the selection then samples them like any shot, where
// a lost turn is worth λ2·(1 − the opponent's position at the cue ball's rest) + λ5·E: the
// safety that minimises the opponent's position rating wins.
#pragma once

#include <cstdint>
#include <vector>

#include "agent/planner/aiming.h"

namespace ghostball::agent::planner {

// At most `max` safeties from `in.placed`, best noiseless value first.
std::vector<Variant> safetyVariants(const AimInput& in, std::uint32_t targets, int max,
                                    Scratch& scratch);

// Pots the step trees do not know (multi-cushion banks and kicks, caroms): an all-round φ
// sweep without a call; every sweep shot that drops a legal ball becomes a candidate calling
// that ball and pocket, aimed like any candidate (aiming.h). At most `max`, best prior first.
std::vector<Variant> sweepPots(const AimInput& in, std::uint32_t targets, int max,
                               Scratch& scratch);

}  // namespace ghostball::agent::planner
