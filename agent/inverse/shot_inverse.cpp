#include "agent/inverse/shot_inverse.h"

#include <cmath>

#include "physics/ball.h"
#include "physics/constants.h"
#include "physics/cue_strike.h"
#include "physics/preconditions.h"
#include "physics/table_state.h"

namespace ghostball::agent::inverse {
namespace {

using physics::kBallRadius;
constexpr double kR2 = kBallRadius * kBallRadius;
constexpr double kHalfPi = 0.5 * physics::kPi;
// Below this ω_along and ωz (rad/s) count as a' = 0: rounding of a strike with a = 0 leaves
// ~1e-15 relative residues, and an a of 1e-9 mm gives ~1e-9 rad/s at 10 m/s.
constexpr double kNoSideSpin = 1e-9;

// The inverse of the strike's force: V0 = F (1 + m/M + c1 · 5/(2R²) · offset) / (2m) (eq. 3.60
// with spec §5's fudge c1).
double cueSpeedFor(double force, double a_phys, double b, double cos_t, double sin_t) {
  const double c = std::sqrt(std::fmax(0.0, kR2 - a_phys * a_phys - b * b));
  const double offset =
      a_phys * a_phys + b * b * cos_t * cos_t + c * c * sin_t * sin_t - 2.0 * b * c * cos_t * sin_t;
  return force *
         (1.0 + physics::kBallMass / physics::kCueMass +
          physics::kCueStrikeFudge * (5.0 / (2.0 * kR2)) * offset) /
         (2.0 * physics::kBallMass);
}

// Core of §3.2.4 once the elevation is known: s (m/s), the frame spins (rad/s), θ (rad).
StrikeSolutions solveAtElevation(double speed, double phi_deg, double w_along, double w_left,
                                 double w_z, double theta) {
  StrikeSolutions out;
  const double cos_t = std::cos(theta);
  const double sin_t = std::sin(theta);
  if (!(cos_t > 0.0)) return out;
  const double force = physics::kBallMass * speed / cos_t;  // eq. 3.57 with spec §5's v
  const double k = force / physics::kBallInertia;
  const double a_phys = -(w_along * sin_t + w_z * cos_t) / k;  // m, spec §5's a' = −a
  const double rho2 = kR2 - a_phys * a_phys;
  if (!(rho2 > 0.0)) return out;
  const double rho = std::sqrt(rho2);
  double ratio = w_left / (k * rho);
  if (std::fabs(ratio) > 1.0 + 1e-12 || !std::isfinite(ratio)) return out;
  ratio = std::fmax(-1.0, std::fmin(1.0, ratio));
  const double beta = std::asin(ratio);
  const double alphas[2] = {theta + beta, theta - physics::kPi - beta};
  for (const double alpha : alphas) {
    if (alpha > kHalfPi + 1e-12 || alpha < -kHalfPi - 1e-12) continue;  // c < 0: not FastFiz
    const double b = rho * std::sin(alpha);
    ShotParams shot;
    shot.a = -a_phys * 1000.0;
    shot.b = b * 1000.0;
    shot.theta = physics::radiansToDegrees(theta);
    shot.phi = phi_deg;
    shot.v = cueSpeedFor(force, a_phys, b, cos_t, sin_t);
    if (!withinCueLimits(shot)) continue;
    out.shots[static_cast<std::size_t>(out.count++)] = shot;
  }
  if (out.count == 2 && out.shots[1].b > out.shots[0].b) std::swap(out.shots[0], out.shots[1]);
  return out;
}

struct Frame {
  double speed;
  double phi_deg;
  double w_along;
  double w_left;
};

std::optional<Frame> frameOf(Vec2 vel, Vec2 spin_xy) {
  const double speed = norm(vel);
  if (!(speed >= physics::kVelocityEpsilon) || !std::isfinite(speed)) return std::nullopt;
  const Vec2 e = vel / speed;
  double phi = physics::radiansToDegrees(std::atan2(e.y, e.x));
  if (phi < 0.0) phi += 360.0;
  return Frame{speed, phi, dot(spin_xy, e), dot(spin_xy, Vec2{-e.y, e.x})};
}

}  // namespace

BallMotion strikeMotion(const ShotParams& shot) {
  physics::Ball ball;
  ball.state = physics::BallState::kStationary;
  physics::applyCueStrike(ball, shot);
  return {ball.vel, ball.spin};
}

std::uint32_t cueLimitBits(const ShotParams& shot) {
  // A lone cue ball: the parameter checks of spec §8 do not depend on the table.
  static const physics::TableState lone = [] {
    physics::TableState t;
    t.setBall(physics::kCueBall, physics::BallState::kStationary,
              {0.5 * physics::kTableWidth, 0.5 * physics::kTableLength});
    return t;
  }();
  return physics::checkShotPreconditions(lone, shot) & ~std::uint32_t{physics::kCueStickCollision};
}

StrikeSolutions shotsForCueMotion(const BallMotion& start, double theta_if_free) {
  const auto f = frameOf(start.vel, {start.spin.x, start.spin.y});
  if (!f) return {};
  const double w_z = start.spin.z;
  const bool no_side = std::fabs(f->w_along) < kNoSideSpin && std::fabs(w_z) < kNoSideSpin;
  double theta = physics::degreesToRadians(theta_if_free);
  if (!no_side) {
    // Eq. 3.56 with θ in [0°, 90°): ω_along and ωz share the sign of −a'.
    if (f->w_along * w_z < 0.0 && std::fabs(f->w_along) >= kNoSideSpin) return {};
    theta = std::atan2(std::fabs(f->w_along), std::fabs(w_z));
  }
  return solveAtElevation(f->speed, f->phi_deg, f->w_along, f->w_left, w_z, theta);
}

StrikeSolutions shotsForCueMotionAt(Vec2 vel, Vec2 spin_xy, double theta) {
  const auto f = frameOf(vel, spin_xy);
  if (!f || !std::isfinite(theta)) return {};
  const double t = physics::degreesToRadians(theta);
  double w_z = 0.0;
  if (std::fabs(f->w_along) >= kNoSideSpin) {
    if (!(std::sin(t) > 0.0)) return {};
    w_z = f->w_along * std::cos(t) / std::sin(t);
  }
  return solveAtElevation(f->speed, f->phi_deg, f->w_along, f->w_left, w_z, t);
}

StrikeSolutions shotsForCueMotionLowest(Vec2 vel, Vec2 spin_xy, double theta_min) {
  if (!std::isfinite(theta_min)) return {};
  for (double theta = std::fmax(0.0, theta_min); theta < physics::kMaxThetaDegrees - 0.5;
       theta += 1.0) {
    const StrikeSolutions s = shotsForCueMotionAt(vel, spin_xy, theta);
    if (s.count > 0) return s;
  }
  return {};
}

Vec2 haltingOffset(const ShotParams& shot) {
  return haltingOffset(strikeMotion(shot));
}

double haltingDistance(const ShotParams& shot) {
  return norm(haltingOffset(shot));
}

std::optional<double> speedToHaltAt(double a, double b, double theta, double distance) {
  if (!(distance >= 0.0) || !std::isfinite(distance)) return std::nullopt;
  const double unit = haltingDistance(ShotParams{a, b, theta, 0.0, 1.0});
  if (!(unit > 0.0) || !std::isfinite(unit)) return std::nullopt;
  const double v = std::sqrt(distance / unit);
  if (!withinCueLimits(ShotParams{a, b, theta, 0.0, v})) return std::nullopt;
  return v;
}

std::optional<double> speedToArriveWith(double a, double b, double theta, double distance,
                                        double speed) {
  if (!(speed > 0.0)) return speed == 0.0 ? speedToHaltAt(a, b, theta, distance) : std::nullopt;
  if (!(distance > 0.0) || !std::isfinite(distance) || !std::isfinite(speed)) return std::nullopt;
  const BallMotion unit = strikeMotion(ShotParams{a, b, theta, 0.0, 1.0});
  const double end = movingTime(unit);
  if (!(end > 0.0)) return std::nullopt;
  // G(τ) = |r(τ)| u² − d |v(τ)|² on the V0 = 1 path is zero where the scaled ball is d out at
  // speed u. Only times when |r| is at a new maximum ("records") are first arrivals, and a
  // path that turns back (massé with draw) has several record stretches: the answer is the
  // first sign change of G, from < 0 to ≥ 0, within one of them. Each peak of |r| is located
  // by golden section, because G can be positive only in a narrow window just before it.
  const auto reach = [&](double tau) { return norm(freeMotionAfter(unit, tau).offset); };
  const auto g = [&](double tau) {
    const MotionAt m = freeMotionAfter(unit, tau);
    return norm(m.offset) * speed * speed - distance * normSquared(m.motion.vel);
  };
  constexpr int kScan = 128;
  double record = 0.0;     // m, the largest |r| so far
  bool on_record = true;   // is the last sample at the record?
  double last_tau = 0.0;   // s, the last time known to be at the record
  double last_g = g(0.0);  // G there (< 0 at the start)
  double prev_tau = 0.0;
  double lo = 0.0;
  double hi = -1.0;
  for (int i = 1; i <= kScan && hi < 0.0; ++i) {
    const double tau = end * i / kScan;
    const double r = reach(tau);
    if (r >= record) {
      if (!on_record) {
        // Back beyond the old record: where it is crossed starts a new record stretch.
        double a0 = prev_tau;
        double a1 = tau;
        for (int k = 0; k < 100 && a1 - a0 > 1e-15 * end; ++k) {
          const double mid = 0.5 * (a0 + a1);
          (reach(mid) >= record ? a1 : a0) = mid;
        }
        last_tau = a1;
        last_g = g(a1);
        on_record = true;
      }
      const double gi = g(tau);
      if (last_g < 0.0 && gi >= 0.0) lo = last_tau, hi = tau;
      last_tau = tau;
      last_g = gi;
      record = r;
    } else if (on_record) {
      // |r| peaked between the previous sample and this one (or just before the previous).
      double a0 = std::fmax(0.0, prev_tau - end / kScan);
      double a1 = tau;
      constexpr double kGolden = 0.6180339887498949;
      double x1 = a1 - kGolden * (a1 - a0);
      double x2 = a0 + kGolden * (a1 - a0);
      double f1 = reach(x1);
      double f2 = reach(x2);
      for (int k = 0; k < 80 && a1 - a0 > 1e-13 * end; ++k) {
        if (f1 > f2) {
          a1 = x2, x2 = x1, f2 = f1, x1 = a1 - kGolden * (a1 - a0), f1 = reach(x1);
        } else {
          a0 = x1, x1 = x2, f1 = f2, x2 = a0 + kGolden * (a1 - a0), f2 = reach(x2);
        }
      }
      const double peak = 0.5 * (a0 + a1);
      if (peak > last_tau && reach(peak) >= record) {
        const double gp = g(peak);
        if (last_g < 0.0 && gp >= 0.0) lo = last_tau, hi = peak;
        record = reach(peak);
      }
      on_record = false;
    }
    prev_tau = tau;
  }
  if (hi < 0.0) return std::nullopt;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * end; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) >= 0.0 ? hi : lo) = mid;
  }
  const MotionAt at = freeMotionAfter(unit, hi);
  const double v_at = norm(at.motion.vel);
  if (!(v_at > 0.0)) return std::nullopt;
  const double v0 = speed / v_at;
  if (!withinCueLimits(ShotParams{a, b, theta, 0.0, v0})) return std::nullopt;
  return v0;
}

}  // namespace ghostball::agent::inverse
