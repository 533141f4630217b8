#include "agent/planner/break_choice.h"

#include "agent/break/break_search.h"
#include "agent/break/stored_break.h"
#include "agent/planner/placement.h"
#include "rules/game.h"

namespace ghostball::agent::planner {
void breakVariants(const rules::GameState& state, std::vector<Variant>& variants,
                   std::vector<rules::GameState>& placed, Scratch& scratch, double noise_scale,
                   const PlannerParams& params) {
  std::vector<rules::GameShot> shots;
  const StoredBreak* runout = params.runout_break ? runoutBreak(noise_scale) : nullptr;
  if (state.game_type != rules::GameType::kEightBall) {
    shots.push_back(storedBreak(state.game_type, noise_scale).shot);
  } else if (namesBreaks(params)) {
    const std::vector<double>& b = params.breaks;
    for (std::size_t i = 0; i + 7 <= b.size(); i += 7) {
      shots.push_back(breakShot(b[i], b[i + 1], b[i + 2], b[i + 3], b[i + 4], b[i + 5], b[i + 6]));
    }
  } else if (runout != nullptr) {
    // Played alone: the samples of the first round would rate it below the soft breaks, which
    // keep the turn more often; what it buys, a shorter and more open run-out, shows only in
    // whole games (stored_break.h).
    shots.push_back(runout->shot);
  } else {
    // The breaks the offline search stored for each noise level and table 4.1's (as printed;
    // 98.7, 99.6, 99.5, 96.2, 98.8 % on FastFiz at E_FastFiz noise by the thesis's measure: a
    // ball pocketed or four balls on rails) all compete: the samples, drawn at this game's
    // noise, decide between them.
    for (double scale : {1.0, 0.5, 0.0}) {
      const rules::GameShot& stored = storedBreak(state.game_type, scale).shot;
      bool seen = false;
      for (const rules::GameShot& s : shots)
        seen = seen ||
               (s.params == stored.params && s.cue_x == stored.cue_x && s.cue_y == stored.cue_y);
      if (!seen) shots.push_back(stored);
    }
    for (const rules::GameShot& t : thesisBreaks()) shots.push_back(t);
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
