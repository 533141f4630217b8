// What an event does to the balls it involves (spec §7).
#pragma once

#include "physics/ball.h"
#include "physics/table.h"

namespace ghostball::physics {

// Ball–ball collision with FastFiz's normal-velocity exchange, tangential friction and spin
// treatment (§7.1). ball1 is the moving ball that predicted the collision.
void resolveBallCollision(Ball& ball1, Ball& ball2);

// Cushion bounce: velocity damping and spin ×0.1 (§7.2).
void resolveRailCollision(Ball& ball, Rail rail);

// The ball drops: POCKETED_<pocket>, v = ω = 0, position kept (§7.3).
void resolvePocketed(Ball& ball, Pocket pocket);

}  // namespace ghostball::physics
