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
  int samples = 0;              // racks × noise draws of the measurement (0: not measured)
  double ci_low = 0.0;          // 95% Wilson interval of `success`
  double ci_high = 0.0;
  double fastfiz_default_success = 0.0;  // FastFiz's default break on the same samples
  double pocketed = -1.0;  // fraction of the samples with an object ball down (−1: not recorded)
};

// The stored break for a game type at the tournament's noise (×1 E_FastFiz).
const StoredBreak& storedBreak(rules::GameType type);
// The break searched and measured at the noise level nearest `noise_scale` (×E_FastFiz: 1, 0.5
// or 0 = none), for the 8-ball or the 9-ball rack (spec §9).
const StoredBreak& storedBreak(rules::GameType type, double noise_scale);

}  // namespace ghostball::agent
