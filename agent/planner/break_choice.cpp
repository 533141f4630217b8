#include "agent/planner/break_choice.h"

#include "agent/break/stored_break.h"
#include "agent/planner/placement.h"
#include "rules/game.h"

namespace ghostball::agent::planner {
namespace {

struct BreakRow {
  double a, b, theta, phi, v;  // mm, mm, degrees, degrees, m/s
  double x, y;                 // m, the cue ball's spot
};
// Thesis table 4.1, rows (a)–(e), as printed; success 98.7, 99.6, 99.5, 96.2, 98.8 % on FastFiz
// at E_FastFiz noise (the thesis's measure: a ball pocketed or four balls on rails).
constexpr BreakRow kThesisBreaks[] = {
    {2.122, 4.795, 21.027, 307.421, 4.354, 0.756, 1.808},
    {-0.054, 15.789, 32.569, 119.248, 4.317, 0.742, 1.877},
    {0.083, 16.018, 39.481, 136.646, 4.469, 0.671, 1.905},
    {8.974, 12.460, 31.537, 210.755, 3.799, 0.215, 1.914},
    {6.169, 3.472, 7.216, 237.691, 4.017, 0.294, 1.731},
};

}  // namespace

void breakVariants(const rules::GameState& state, std::vector<Variant>& variants,
                   std::vector<rules::GameState>& placed, Scratch& scratch, double noise_scale,
                   const PlannerParams& params) {
  std::vector<rules::GameShot> shots;
  const bool eight = state.game_type == rules::GameType::kEightBall;
  const StoredBreak* runout = eight ? runoutBreak(noise_scale) : nullptr;
  if (!eight) {
    shots.push_back(storedBreak(state.game_type, noise_scale).shot);
  } else if (params.breaks.size() % 7 == 0) {
    for (std::size_t i = 0; i + 7 <= params.breaks.size(); i += 7) {
      const double* r = &params.breaks[i];
      rules::GameShot s;
      s.params = {r[0], r[1], r[2], r[3], r[4]};
      s.cue_x = r[5];
      s.cue_y = r[6];
      shots.push_back(s);
    }
  } else if (params.runout_break && runout != nullptr) {
    // Played alone: the samples of the first round would rate it below the soft breaks, which
    // keep the turn more often; what it buys, a shorter and more open run-out, shows only in
    // whole games (stored_break.h).
    shots.push_back(runout->shot);
  } else {
    // The breaks the offline search stored for each noise level and table 4.1's all compete:
    // the samples, drawn at this game's noise, decide between them.
    for (double scale : {1.0, 0.5, 0.0}) {
      const rules::GameShot& stored = storedBreak(state.game_type, scale).shot;
      bool seen = false;
      for (const rules::GameShot& s : shots)
        seen = seen ||
               (s.params == stored.params && s.cue_x == stored.cue_x && s.cue_y == stored.cue_y);
      if (!seen) shots.push_back(stored);
    }
    for (const BreakRow& r : kThesisBreaks) {
      rules::GameShot s;
      s.params = {r.a, r.b, r.theta, r.phi, r.v};
      s.cue_x = r.x;
      s.cue_y = r.y;
      shots.push_back(s);
    }
  }
  for (rules::GameShot s : shots) {
    s.ball = physics::kUnknownBall;
    s.pocket = physics::Pocket::kUnknown;
    s.decision = rules::Decision::kNoDecision;
    s.time_spent = 0.0;
    if (!validPlacement(state, {s.cue_x, s.cue_y})) continue;
    rules::GameState p = state;
    if (!rules::prepareShot(p, s, rules::Ruleset::kFastFiz, scratch.rng).needs_physics) continue;
    const auto legal = legalParams(p.table, s.params, s.params.theta);
    if (!legal) continue;
    s.params = *legal;
    Variant v;
    v.shot = s;
    v.placement = static_cast<int>(placed.size());
    v.candidate = static_cast<int>(variants.size());
    placed.push_back(p);
    variants.push_back(v);
  }
}

}  // namespace ghostball::agent::planner
