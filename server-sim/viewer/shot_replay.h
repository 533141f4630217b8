// A recorded shot, simulated again for the viewer: the physics is deterministic, so the
// pre-shot state and the executed (post-noise) parameters the records hold give back every event
// of the shot. Between events each ball follows the analytic motion of spec §4 from its own last
// event; positionsAt() evaluates that with the physics' own code (the viewer's motion.js is an
// independent port, checked against it by the browser test).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "physics/events.h"
#include "physics/table_state.h"
#include "rules/game_state.h"

namespace ghostball::server::viewer {

struct ShotReplay {
  bool simulated = false;  // false: the submission needed no physics, or it failed (see error)
  std::string error;
  physics::TableState start;  // the placed table just before the strike
  physics::EventLog events;   // CUE_STRIKE first
  physics::TableState end;    // after the physics (before any re-spot by the rules)
  physics::ShotSummary summary;
};

// Runs rules::executeShot (the pipeline every submission takes) with the event log on.
ShotReplay replayShot(const rules::GameState& before, const rules::GameShot& executed,
                      rules::Ruleset ruleset);

// Every ball at `t_s` seconds after the strike (clamped to [0, ∞)): each advanced by
// physics::advance from the last event at or before t_s that involved it (or from the start).
physics::TableState positionsAt(const ShotReplay& replay, double t_s);

// One ball as [id, state, x, y, vx, vy, wx, wy, wz] (m, m/s, rad/s), the compact row the
// viewer reads.
nlohmann::json ballRow(const physics::Ball& b);

// {"simulated", "error", "duration" (s), "start": [rows], "end": [rows], "events": [{"t" (s),
//  "type", "ball1", "ball2", "rail", "pocket", "balls": [every ball's row at t]}]}.
nlohmann::json replayJson(const ShotReplay& replay);

}  // namespace ghostball::server::viewer
