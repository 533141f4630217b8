// The direct ways into the pockets that both position models start from: the pixelwise rating
// (thesis §2.3.1) and the shape zones (§2.3.2) each ask, for every ball the player may pocket,
// which pockets it can be sent into straight (no cushion assist) past the other balls. The cue
// ball is not an obstacle: it is the ball that will move.
#pragma once

#include <cstdint>
#include <vector>

#include "agent/shots/geometry.h"
#include "physics/table_state.h"

namespace ghostball::agent::position {

struct PocketWay {
  physics::BallId ball;
  physics::Pocket pocket;
  physics::Vec2 pos;          // m, the object ball
  shots::AngleWindow window;  // the object ball's directions into the pocket
};

// The in-play balls of `table` other than the cue ball, in table order.
shots::Obstacles objectBalls(const physics::TableState& table);

// Replaces `ways` (reusing its storage: no allocation once it has the capacity) with the open
// direct ways of the balls of `obstacles` in `pocketable` (bit k: ball k) whose window is at
// least `min_width_rad` wide, in obstacle order, then pocket order.
void directPocketWays(const shots::Obstacles& obstacles, std::uint32_t pocketable,
                      double min_width_rad, std::vector<PocketWay>& ways);

}  // namespace ghostball::agent::position
