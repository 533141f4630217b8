// Motion of one ball between events: classification, analytic advance, transition times
// (spec §3 and §4).
#pragma once

#include "physics/ball.h"

namespace ghostball::physics {

// Re-derives the motion state from v and ω (§3). Balls not in play are left alone.
void classify(Ball& b);

// Advances an in-play ball by dt seconds along its current motion (§4), zeroes components
// below 1e-11 and reclassifies. Returns false where FastFiz would throw "Cannot normalize
// vector with magnitdue 0": a ball given as SLIDING or ROLLING with zero velocity.
[[nodiscard]] bool advance(Ball& b, double dt);

// Seconds until the ball's next state change (§4), or a negative value if it has none.
double transitionTime(const Ball& b);

// Direction and friction coefficient of the ball's deceleration, as the event predictions use
// them (§6.4): unit slip velocity while sliding (falling back to v), unit v while rolling.
// Returns false if the direction is undefined or the ball is not sliding or rolling.
bool frictionDirection(const Ball& b, Vec2& direction, double& mu);

}  // namespace ghostball::physics
