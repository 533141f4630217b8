// The 8-ball rack as FastFiz builds it (spec §9): FastFiz's ball order and positions, with the
// positional dither drawn from a seedable generator.
#pragma once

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

}  // namespace ghostball::physics
