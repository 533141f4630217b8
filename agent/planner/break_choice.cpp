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
                   std::vector<rules::GameState>& placed, Scratch& scratch, double noise_scale) {
  std::vector<rules::GameShot> shots;
  if (state.game_type == rules::GameType::kNineBall) {
    shots.push_back(storedBreak(state.game_type, noise_scale).shot);
  }
  // The breaks the offline search stored for each noise level all compete: the samples, drawn
  // at this game's noise, decide between them.
  for (double scale : {1.0, 0.5, 0.0}) {
    if (state.game_type == rules::GameType::kNineBall) break;
    const rules::GameShot& stored = storedBreak(state.game_type, scale).shot;
    bool seen = false;
    for (const rules::GameShot& s : shots)
      seen =
          seen || (s.params == stored.params && s.cue_x == stored.cue_x && s.cue_y == stored.cue_y);
    if (!seen) shots.push_back(stored);
  }
  if (state.game_type == rules::GameType::kEightBall) {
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
