// Motion of one ball between events: classification, analytic advance, transition times
// (spec §3 and §4).
#pragma once

#include <cmath>

#include "physics/ball.h"
#include "physics/constants.h"

namespace ghostball::physics {

// Whether |v| >= kVelocityEpsilon, bit-exactly as sqrt(x² + y²) >= 1e-10 decides it, without the
// square root unless the squared norm is within 1e-7 (relative) of the threshold: sqrt is
// correctly rounded and monotonic, so outside that band the answer cannot differ.
inline bool atLeastVelocityEpsilon(double x, double y) {
  const double squared = x * x + y * y;
  if (squared > kVelocityEpsilon * kVelocityEpsilon * (1.0 + 1e-7)) return true;
  if (squared < kVelocityEpsilon * kVelocityEpsilon * (1.0 - 1e-7)) return false;
  return std::sqrt(squared) >= kVelocityEpsilon;
}

// Re-derives the motion state from v and ω (§3). Balls not in play are left alone.
inline void classify(Ball& b) {
  if (!isInPlay(b.state)) return;
  if (atLeastVelocityEpsilon(b.vel.x, b.vel.y)) {
    const Vec2 u = slipVelocity(b);
    b.state = atLeastVelocityEpsilon(u.x, u.y) ? BallState::kSliding : BallState::kRolling;
  } else if (std::fabs(b.spin.z) >= kVelocityEpsilon) {
    b.state = BallState::kSpinning;
    b.spin.x = 0.0;
    b.spin.y = 0.0;
  } else {
    b.state = BallState::kStationary;
    b.vel = {};
    b.spin = {};
  }
}

// Advances an in-play ball by dt seconds along its current motion (§4), zeroes components
// below 1e-11 and reclassifies. Returns false where FastFiz would throw "Cannot normalize
// vector with magnitdue 0": a ball given as SLIDING or ROLLING with zero velocity.
[[nodiscard]] bool advance(Ball& b, double dt);
// The same, for the simulator's event loop alone: called from one place, it is inlined there by
// link-time optimisation (advance itself has callers outside the optimised library).
[[nodiscard]] bool advanceInEventLoop(Ball& b, double dt);

// Seconds until the ball's next state change (§4), or a negative value if it has none.
double transitionTime(const Ball& b);

// Direction and friction coefficient of the ball's deceleration, as the event predictions use
// them (§6.4): unit slip velocity while sliding (falling back to v), unit v while rolling.
// Returns false if the direction is undefined or the ball is not sliding or rolling.
bool frictionDirection(const Ball& b, Vec2& direction, double& mu);

}  // namespace ghostball::physics
