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
  double kept = -1.0;  // fraction with the breaker to shoot again, a ball down or not (−1: not
                       // recorded)
};

// The stored break for a game type at the tournament's noise (×1 E_FastFiz).
const StoredBreak& storedBreak(rules::GameType type);
// The break searched and measured at the noise level nearest `noise_scale` (×E_FastFiz: 1, 0.5
// or 0 = none), for the 8-ball or the 9-ball rack (spec §9).
const StoredBreak& storedBreak(rules::GameType type, double noise_scale);

// The 8-ball break for the run-out (issue 19): searched with the turn kept as the objective and
// the balls dropped and left out of a cluster weighed in (`break-search --keep-turn`). It keeps
// the turn a little less often than the soft four-rail breaks of thesis table 4.1, which the
// planner's sampled choice preferred, and leaves fewer balls, spread wider: the off-break game
// after it is won more often (agent/planner/README.md). Searched at x1 and played from x0.75 up;
// nullptr below, where it was not measured better off the break (`noise_scale` as above).
const StoredBreak* runoutBreak(double noise_scale);

}  // namespace ghostball::agent
