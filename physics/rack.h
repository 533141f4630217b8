// The 8-ball rack as FastFiz builds it (spec §9): FastFiz's ball order and positions, with the
// positional dither drawn from a seedable generator.
#pragma once

#include <cstdint>

#include "physics/rng.h"
#include "physics/table_state.h"

namespace ghostball::physics {

// The ideal, undithered 8-ball rack: cue on the head string, 1-ball on the foot spot,
// the 8 in row 4 second from the left, vector order 0..15.
TableState idealEightBallRack();

// The rack with every ball (cue included) dithered by σ = 4.76e-7 m, redrawn until the
// placement is valid, as FastFiz does.
TableState rackEightBall(Rng& rng);

// Adds FastFiz's rack dither to one position.
Vec2 ditherPosition(Vec2 p, Rng& rng);

// The 9-ball diamond (spec §9): 1 on the foot spot, the 9 in the centre, vector order
// 0, 1, 2, 3, 4, 9, 5, 6, 7, 8 (10 balls). Undithered, and dithered like the 8-ball rack.
TableState idealNineBallRack();
TableState rackNineBall(Rng& rng);

enum class SpotError : std::uint8_t {
  kNone = 0,
  kOutOfBounds,   // FastFiz: "Could not spot ball, ball out of bounds"
  kCouldNotSpot,  // FastFiz: "Could not spot ball" (still overlapping after 100 tries)
};

// FastFiz's spotBall (spec §9): the ball goes on the foot spot, STATIONARY, dithered; while it
// overlaps a ball (the first in vector order) it is put at x = W/2 touching that ball on the
// foot-rail side, dithered, and pushed towards the foot rail by the absolute y dither (up to
// 100 tries). With rng == nullptr nothing is dithered (a deterministic spot for the planner).
// The ball is appended if the table does not hold it. On error the ball is left where the
// last try put it.
SpotError spotBall(TableState& state, BallId id, Rng* rng);

}  // namespace ghostball::physics
