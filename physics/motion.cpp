#include "physics/motion.h"

#include <cmath>

#include "physics/constants.h"

namespace ghostball::physics {
namespace {

void zeroTiny(double& c) {
  if (std::fabs(c) < kEpsilon) c = 0.0;
}

// ωz after dt s (§4), in FastFiz's evaluation order: the decay is not a precomputed rate times
// dt, which rounds differently in about 1 shot in 2000. `factor` is 1/4 while sliding.
double decaySpin(double wz, double dt, double factor) {
  if (std::fabs(wz) < kEpsilon) return 0.0;
  const double sign = wz > 0.0 ? 1.0 : -1.0;
  const double decayed =
      wz - 5.0 * kMuSpinning * kGravity * dt / (2.0 * kBallRadius) * sign * factor;
  return decayed * wz <= 0.0 ? 0.0 : decayed;
}

// §4: FastFiz advances a moving ball in the frame where v points along +x and rotates the
// result back. The rotation uses cos = vx/|v| and sin = vy/|v|. Reproducing the frame (and the
// order of the products inside it) keeps every event time bit-identical to FastFiz's.
struct Frame {
  double c, s;
  Vec2 to(Vec2 v) const { return {v.x * c + v.y * s, -v.x * s + v.y * c}; }
  Vec2 from(Vec2 v) const { return {v.x * c - v.y * s, v.x * s + v.y * c}; }
};

// advance()'s body, compiled into both entry points below.
[[gnu::always_inline]] inline bool advanceBall(Ball& b, double dt) {
  switch (b.state) {
    case BallState::kSliding: {
      const double speed0 = norm(b.vel);
      if (speed0 == 0.0) return false;  // FastFiz cannot normalise v for its frame
      const Frame f{b.vel.x / speed0, b.vel.y / speed0};
      const Vec2 v = f.to(b.vel);
      const Vec2 w = f.to(Vec2{b.spin.x, b.spin.y});
      const Vec2 u{v.x - kBallRadius * w.y, v.y + kBallRadius * w.x};
      const double u_norm = norm(u);
      if (u_norm == 0.0) return false;
      const Vec2 h{u.x / u_norm, u.y / u_norm};
      const double decel = kMuSliding * kGravity;  // m/s²
      // The displacement takes v in the frame as exactly (v'x, 0): the rounding residue in
      // v'y is left out of the position (matching FastFiz's cushion times bit for bit) but is
      // kept in the velocity update.
      const Vec2 disp{v.x * dt - 0.5 * kMuSliding * kGravity * dt * dt * h.x,
                      -(0.5 * kMuSliding * kGravity * dt * dt * h.y)};
      const Vec2 v_new{v.x - decel * dt * h.x, v.y - decel * dt * h.y};
      const Vec2 w_new{w.x - 5.0 * kMuSliding * kGravity / (2.0 * kBallRadius) * dt * h.y,
                       w.y + 5.0 * kMuSliding * kGravity / (2.0 * kBallRadius) * dt * h.x};
      b.pos += f.from(disp);
      b.vel = f.from(v_new);
      const Vec2 w_back = f.from(w_new);
      b.spin.x = w_back.x;
      b.spin.y = w_back.y;
      b.spin.z = decaySpin(b.spin.z, dt, kSlidingSpinDecayFactor);
      break;
    }
    case BallState::kRolling: {
      const double speed0 = norm(b.vel);
      if (speed0 == 0.0) return false;
      const Frame f{b.vel.x / speed0, b.vel.y / speed0};
      const Vec2 v = f.to(b.vel);
      const Vec2 w = f.to(Vec2{b.spin.x, b.spin.y});
      const double speed = norm(v);
      const Vec2 h{v.x / speed, v.y / speed};
      const double decel = kMuRolling * kGravity;
      const Vec2 disp{v.x * dt - 0.5 * kMuRolling * kGravity * dt * dt * h.x,
                      v.y * dt - 0.5 * kMuRolling * kGravity * dt * dt * h.y};
      const Vec2 v_new{v.x - decel * dt * h.x, v.y - decel * dt * h.y};
      const double scale = norm(v_new) / speed;
      b.pos += f.from(disp);
      b.vel = f.from(v_new);
      const Vec2 w_back = f.from(Vec2{w.x * scale, w.y * scale});
      b.spin.x = w_back.x;
      b.spin.y = w_back.y;
      b.spin.z = decaySpin(b.spin.z, dt, 1.0);
      break;
    }
    case BallState::kSpinning:
      b.spin.x = 0.0;
      b.spin.y = 0.0;
      b.spin.z = decaySpin(b.spin.z, dt, 1.0);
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

}  // namespace

bool advance(Ball& b, double dt) {
  return advanceBall(b, dt);
}

bool advanceInEventLoop(Ball& b, double dt) {
  return advanceBall(b, dt);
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
