// The break the planners play (issue 8, §4.4 of the thesis): found offline by a search over
// (a, b, θ, φ, V0, cue x, y) on our physics and stored here with its measured success, so a
// break costs no thinking time. Owned by the break search; the planner only reads it.
#pragma once

#include "physics/shot_params.h"
#include "rules/game_state.h"

namespace ghostball::agent {

struct StoredBreak {
  rules::GameShot shot;      // parameters and cue placement (cue_x, cue_y in m)
  double success = 0.0;      // measured fraction of breaks that keep the table, at the noise below
  double noise_scale = 0.0;  // ×E_FastFiz noise the success was measured at
  const char* provenance = "";  // the command that found and measured it
};

// The stored break for a game type.
const StoredBreak& storedBreak(rules::GameType type);

}  // namespace ghostball::agent
