#include "physics/collisions.h"

#include <gsl/gsl_sf_trig.h>

#include <cmath>

#include "physics/constants.h"
#include "physics/motion.h"

namespace ghostball::physics {
namespace {

struct Rotation {
  double c, s;
  Vec2 to(Vec2 v) const { return {v.x * c + v.y * s, -v.x * s + v.y * c}; }   // by −angle
  Vec2 from(Vec2 v) const { return {v.x * c - v.y * s, v.x * s + v.y * c}; }  // by +angle
  Vec3 to(Vec3 w) const { return {w.x * c + w.y * s, -w.x * s + w.y * c, w.z}; }
  Vec3 from(Vec3 w) const { return {w.x * c - w.y * s, w.x * s + w.y * c, w.z}; }
};

// §7.1 step 1: FastFiz reduces an angle to [0, 2π) through the fraction of a turn, which rounds
// differently from adding 2π (1-ulp angles that grow into event-time differences in breaks).
double wrapAngleFastFiz(double a) {
  constexpr double kTurn = 2.0 * kPi;
  if (a >= 0.0 && a < kTurn) return a;
  const double f = a / kTurn;
  const double g = f - static_cast<double>(static_cast<long long>(f));
  return a < 0.0 ? (1.0 + g) * kTurn : g * kTurn;
}

void settleIfAtRest(Ball& b) {
  if (norm(b.vel) < kVelocityEpsilon && norm(b.spin) < kVelocityEpsilon) {
    b.vel = {};
    b.spin.x = 0.0;
    b.spin.y = 0.0;
  }
}

}  // namespace

void resolveBallCollision(Ball& ball1, Ball& ball2) {
  constexpr double R = kBallRadius;
  // The line of centres, as FastFiz derives it: atan2 wrapped to [0, 2π) in radians, then to
  // degrees and back to radians for the rotation, with GSL's sine and cosine (as in the cue
  // strike). Each step rounds, and the tangential velocity left after a near-straight hit is
  // a cancellation that exposes the last bits of the angle, so the steps are kept as they are.
  const Vec2 d = ball2.pos - ball1.pos;
  const double angle = degreesToRadians(radiansToDegrees(wrapAngleFastFiz(std::atan2(d.y, d.x))));
  const Rotation rot{gsl_sf_cos(angle), gsl_sf_sin(angle)};

  const Vec2 v1 = rot.to(ball1.vel);
  const Vec2 v2 = rot.to(ball2.vel);
  Vec3 w1 = rot.to(ball1.spin);
  Vec3 w2 = rot.to(ball2.spin);

  const double v0x = v1.x;  // ball1's normal speed, not the relative one (§15)
  const Vec3 slip{v1.x - v2.x, v1.y - v2.y + R * (w1.z + w2.z), -R * (w1.y + w2.y)};
  const double slip_norm = norm(slip);
  const double impulse = kMuBallBall * v0x * slip.y / slip_norm;

  const Vec2 v1_new{v2.x, v1.y - impulse};
  const Vec2 v2_new{v1.x, v2.y + impulse};

  const bool target_was_resting =
      ball2.state == BallState::kStationary || ball2.state == BallState::kSpinning;
  if (target_was_resting) {
    // Marlow's friction throw; ball1 otherwise keeps its spin (draw, follow, stun).
    const double k = -2.5 * kMuBallBall * v0x / slip_norm / R / kBallBallSpinDivisor;
    const Vec3 dw{0.0, -slip.z * k, slip.y * k};
    w2 = w2 + dw;
    w1 = w1 - dw;
  } else {
    // Both balls are forced into natural roll (§7.1.4).
    w1 = {-v1_new.y / R, v1_new.x / R, w1.z};
    w2 = {-v2_new.y / R, v2_new.x / R, w2.z};
  }

  ball1.vel = rot.from(v1_new);
  ball2.vel = rot.from(v2_new);
  ball1.spin = rot.from(w1);
  ball2.spin = rot.from(w2);
  settleIfAtRest(ball1);
  settleIfAtRest(ball2);
  classify(ball1);
  classify(ball2);
}

void resolveRailCollision(Ball& ball, Rail rail) {
  if (rail == Rail::kN || rail == Rail::kS) {
    ball.vel = {kRailParallelFactor * ball.vel.x, kRailPerpendicularFactor * ball.vel.y};
  } else {
    ball.vel = {kRailPerpendicularFactor * ball.vel.x, kRailParallelFactor * ball.vel.y};
  }
  ball.spin = ball.spin * kRailSpinFactor;
  classify(ball);
}

void resolvePocketed(Ball& ball, Pocket pocket) {
  ball.state = pocketedState(pocket);
  ball.vel = {};
  ball.spin = {};
}

}  // namespace ghostball::physics
