// A replayed shot (rules/shot_replay.h) as the viewer's API sends it.
#pragma once

#include <nlohmann/json.hpp>

#include "physics/ball.h"
#include "rules/shot_replay.h"

namespace ghostball::server::viewer {

// One ball as [id, state, x, y, vx, vy, wx, wy, wz] (m, m/s, rad/s), the compact row the
// viewer reads.
nlohmann::json ballRow(const physics::Ball& b);

// {"simulated", "error", "duration" (s), "start": [rows], "end": [rows], "events": [{"t" (s),
//  "type", "ball1", "ball2", "rail", "pocket", "balls": [every ball's row at t]}]}.
nlohmann::json replayJson(const rules::ShotReplay& replay);

}  // namespace ghostball::server::viewer
