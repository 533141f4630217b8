#include "physics/motion.h"

#include <cmath>

#include "physics/constants.h"

namespace ghostball::physics {
namespace {

constexpr double kSpinDecayRate = 5.0 * kMuSpinning * kGravity / (2.0 * kBallRadius);  // rad/s²

void zeroTiny(double& c) {
  if (std::fabs(c) < kEpsilon) c = 0.0;
}

// ωz decays towards zero at `amount` and never changes sign (§4).
double decaySpin(double wz, double amount) {
  if (std::fabs(wz) < kEpsilon) return 0.0;
  if (wz > 0.0) return wz > amount ? wz - amount : 0.0;
  return -wz > amount ? wz + amount : 0.0;
}


}  // namespace

Vec2 slipVelocity(const Ball& b) {
  return {b.vel.x - kBallRadius * b.spin.y, b.vel.y + kBallRadius * b.spin.x};
}

void classify(Ball& b) {
  if (!isInPlay(b.state)) return;
  if (norm(b.vel) >= kVelocityEpsilon) {
    b.state = norm(slipVelocity(b)) >= kVelocityEpsilon ? BallState::kSliding : BallState::kRolling;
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

bool advance(Ball& b, double dt) {
  switch (b.state) {
    case BallState::kSliding: {
      // FastFiz works in the frame of v, which fails for v = 0.
      const Vec2 u = slipVelocity(b);
      const double u_norm = norm(u);
      if (normSquared(b.vel) == 0.0 || u_norm == 0.0) return false;
      const Vec2 u_hat = u / u_norm;
      const double decel = kMuSliding * kGravity;  // m/s²
      b.pos += b.vel * dt - u_hat * (0.5 * decel * dt * dt);
      b.vel -= u_hat * (decel * dt);
      const double spin_change = 5.0 * decel / (2.0 * kBallRadius) * dt;
      b.spin.x -= spin_change * u_hat.y;
      b.spin.y += spin_change * u_hat.x;
      b.spin.z = decaySpin(b.spin.z, kSlidingSpinDecayFactor * kSpinDecayRate * dt);
      break;
    }
    case BallState::kRolling: {
      const double speed0 = norm(b.vel);
      if (speed0 == 0.0) return false;
      const Vec2 v_hat = b.vel / speed0;
      const double decel = kMuRolling * kGravity;
      b.pos += b.vel * dt - v_hat * (0.5 * decel * dt * dt);
      b.vel -= v_hat * (decel * dt);
      const double scale = norm(b.vel) / speed0;
      b.spin.x *= scale;
      b.spin.y *= scale;
      b.spin.z = decaySpin(b.spin.z, kSpinDecayRate * dt);
      break;
    }
    case BallState::kSpinning:
      b.spin.x = 0.0;
      b.spin.y = 0.0;
      b.spin.z = decaySpin(b.spin.z, kSpinDecayRate * dt);
      break;
    default:
      return true;
  }
  zeroTiny(b.vel.x);
  zeroTiny(b.vel.y);
  zeroTiny(b.spin.x);
  zeroTiny(b.spin.y);
  zeroTiny(b.spin.z);
  classify(b);
  return true;
}

double transitionTime(const Ball& b) {
  switch (b.state) {
    case BallState::kSliding:
      return 2.0 * norm(slipVelocity(b)) / (7.0 * kMuSliding * kGravity);
    case BallState::kRolling:
      return norm(b.vel) / (kMuRolling * kGravity);
    case BallState::kSpinning:
      return 2.0 * kBallRadius * std::fabs(b.spin.z) / (5.0 * kMuSpinning * kGravity);
    default:
      return -1.0;
  }
}

bool frictionDirection(const Ball& b, Vec2& direction, double& mu) {
  Vec2 d;
  if (b.state == BallState::kSliding) {
    d = slipVelocity(b);
    mu = kMuSliding;
    if (fequal(norm(d), 0.0)) d = b.vel;
  } else if (b.state == BallState::kRolling) {
    d = b.vel;
    mu = kMuRolling;
  } else {
    return false;
  }
  const double n = norm(d);
  if (fequal(n, 0.0)) return false;
  direction = d / n;
  return true;
}

}  // namespace ghostball::physics
