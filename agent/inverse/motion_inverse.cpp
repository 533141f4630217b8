#include "agent/inverse/motion_inverse.h"

#include <cmath>
#include <limits>
#include <utility>

#include "physics/constants.h"

namespace ghostball::agent::inverse {
namespace {

using physics::kBallRadius;
constexpr double kSlideDecel = physics::kMuSliding * physics::kGravity;  // m/s², spec §4
constexpr double kRollDecel = physics::kMuRolling * physics::kGravity;   // m/s², spec §4
// ω changes by this per second per unit û while sliding (spec §4): 5 μs g / 2R, rad/s².
constexpr double kSlideSpinRate = 5.0 * kSlideDecel / (2.0 * kBallRadius);
// ωz decay, rad/s² (spec §4): full rate rolling, a quarter of it sliding.
constexpr double kSpinDecay = 5.0 * physics::kMuSpinning * physics::kGravity / (2.0 * kBallRadius);
constexpr double kSlideSpinDecay = physics::kSlidingSpinDecayFactor * kSpinDecay;
constexpr double kStill = physics::kVelocityEpsilon;  // m/s, the classification threshold
constexpr double kPiOver3 = physics::kPi / 3.0;

Vec2 perpLeft(Vec2 v) {
  return {-v.y, v.x};
}

double decayed(double wz, double amount) {
  if (wz > 0.0) return wz > amount ? wz - amount : 0.0;
  return -wz > amount ? wz + amount : 0.0;
}

// Rolling for t (≤ τr) from velocity v: the spin stays natural roll scaled with |v| (§4).
MotionAt rollFor(const BallMotion& m, double t) {
  const double speed = norm(m.vel);
  const Vec2 dir = m.vel / speed;
  const double tr = speed / kRollDecel;
  const double dt = t < tr ? t : tr;
  MotionAt out;
  out.offset = m.vel * dt - dir * (0.5 * kRollDecel * dt * dt);
  const double new_speed = speed - kRollDecel * dt;
  out.motion.vel = dir * new_speed;
  const double scale = new_speed / speed;
  out.motion.spin = {m.spin.x * scale, m.spin.y * scale, decayed(m.spin.z, kSpinDecay * dt)};
  if (t >= tr) {
    out.motion.vel = {};
    out.motion.spin = {0.0, 0.0, decayed(m.spin.z, kSpinDecay * t)};
  }
  return out;
}

// The smallest t > 0 with h(t) = ½ μs g t² − |d − v t| = 0 (d ≠ 0). h has the sign of the
// quartic q(t) = (½ μs g t²)² − |d − v t|², negative at 0, whose turning points (roots of the
// cubic q') split t > 0 into pieces where it is monotone: the first piece whose end has q ≥ 0
// holds the root, found there by safeguarded Newton on h.
std::optional<double> firstSlideTime(Vec2 d, Vec2 v) {
  const auto h = [&](double t) { return 0.5 * kSlideDecel * t * t - norm(d - v * t); };
  // q'(t) = μs² g² t³ − 2|v|² t + 2 d·v: t³ + p t + r = 0.
  const double a4 = kSlideDecel * kSlideDecel;
  const double p = -2.0 * normSquared(v) / a4;
  const double r = 2.0 * dot(d, v) / a4;
  double ends[4];
  int n = 0;
  const double disc = -(4.0 * p * p * p + 27.0 * r * r);
  if (disc > 0.0) {  // three real turning points (p < 0): the trigonometric solution
    const double m = 2.0 * std::sqrt(-p / 3.0);
    const double arg = std::fmax(-1.0, std::fmin(1.0, 3.0 * r / (p * m)));
    const double phi = std::acos(arg) / 3.0;
    for (int k = 0; k < 3; ++k) {
      const double t = m * std::cos(phi - 2.0 * kPiOver3 * k);
      if (t > 0.0) ends[n++] = t;
    }
  } else {  // one real turning point: Cardano
    const double s = std::sqrt(std::fmax(0.0, r * r / 4.0 + p * p * p / 27.0));
    const double t = std::cbrt(-r / 2.0 + s) + std::cbrt(-r / 2.0 - s);
    if (t > 0.0) ends[n++] = t;
  }
  if (n == 2 && ends[1] < ends[0]) std::swap(ends[0], ends[1]);
  // Beyond the last turning point q only grows: an end where h > 0 by doubling.
  double last = std::sqrt(2.0 * norm(d) / kSlideDecel);
  for (int i = 0; i < n; ++i) last = std::fmax(last, ends[i]);
  for (int i = 0; i < 80 && !(h(last) > 0.0); ++i) last *= 2.0;
  if (!(h(last) > 0.0)) return std::nullopt;
  ends[n++] = last;
  double lo = 0.0;
  double hi = -1.0;
  for (int i = 0; i < n; ++i) {
    if (h(ends[i]) >= 0.0) {
      hi = ends[i];
      break;
    }
    lo = ends[i];
  }
  if (hi < 0.0) return std::nullopt;
  double t = hi;
  for (int i = 0; i < 100; ++i) {
    const double f = h(t);
    (f > 0.0 ? hi : lo) = t;
    if (f == 0.0) break;
    const Vec2 miss = d - v * t;
    const double miss_norm = norm(miss);
    const double df = kSlideDecel * t + (miss_norm > 0.0 ? dot(miss, v) / miss_norm : 0.0);
    double next = df > 0.0 ? t - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket
    const bool done = std::fabs(next - t) < 1e-15 * (1.0 + t) || hi - lo < 1e-15 * (1.0 + t);
    t = next;
    if (done) break;
  }
  return t;
}

}  // namespace

Vec2 slipOf(const BallMotion& m) {
  return {m.vel.x - kBallRadius * m.spin.y, m.vel.y + kBallRadius * m.spin.x};
}

double slidingTime(const BallMotion& start) {
  if (norm(start.vel) < kStill) return 0.0;
  const double u = norm(slipOf(start));
  return u < kStill ? 0.0 : 2.0 * u / (7.0 * kSlideDecel);
}

double movingTime(const BallMotion& start) {
  if (norm(start.vel) < kStill) return 0.0;
  const double ts = slidingTime(start);
  const MotionAt b = freeMotionAfter(start, ts);
  return ts + norm(b.motion.vel) / kRollDecel;
}

MotionAt freeMotionAfter(const BallMotion& start, double t) {
  MotionAt out{{}, start};
  if (norm(start.vel) < kStill) return out;
  const Vec2 u = slipOf(start);
  const double u_norm = norm(u);
  if (u_norm < kStill) return rollFor(start, t);
  const Vec2 h = u / u_norm;
  const double ts = 2.0 * u_norm / (7.0 * kSlideDecel);
  const double dt = t < ts ? t : ts;
  // Spec §4, sliding: r = v t − ½ μs g t² û, v −= μs g t û, ωx −= k t ûy, ωy += k t ûx.
  out.offset = start.vel * dt - h * (0.5 * kSlideDecel * dt * dt);
  out.motion.vel = start.vel - h * (kSlideDecel * dt);
  out.motion.spin = {start.spin.x - kSlideSpinRate * dt * h.y,
                     start.spin.y + kSlideSpinRate * dt * h.x,
                     decayed(start.spin.z, kSlideSpinDecay * dt)};
  if (t <= ts) return out;
  if (norm(out.motion.vel) < kStill) {
    out.motion.vel = {};
    return out;
  }
  const MotionAt rolled = rollFor(out.motion, t - ts);
  return {out.offset + rolled.offset, rolled.motion};
}

Vec2 haltingOffset(const BallMotion& start) {
  if (norm(start.vel) < kStill) return {};
  // Eq. 3.37: C − A = τs (v_A − u_A/7) + (|v_B| / 2 μr g) v_B with v_B = v_A − (2/7) u_A.
  const Vec2 u = slipOf(start);
  const bool sliding = norm(u) >= kStill;
  const double ts = sliding ? 2.0 * norm(u) / (7.0 * kSlideDecel) : 0.0;
  const Vec2 vb = sliding ? start.vel - u * (2.0 / 7.0) : start.vel;
  return (start.vel - u / 7.0) * ts + vb * (norm(vb) / (2.0 * kRollDecel));
}

std::optional<SlidingReach> reachSliding(Vec2 target, const BallMotion& at_target,
                                         double tolerance_m) {
  const Vec2 u = slipOf(at_target);
  const double u_norm = norm(u);
  if (!(u_norm >= kStill)) return std::nullopt;  // rolling (or NaN) at the target
  const Vec2 h = u / u_norm;
  // target = v_D t + ½ μs g t² û (eqs. 3.26–3.28 with v_A = v_D + μs g t û): along û,
  // ½ μs g t² + (v_D·û) t − target·û = 0. Both roots can be positive (a ball whose slip opposes
  // its motion); the perpendicular miss decides between them.
  const double p = dot(at_target.vel, h);
  const double q = dot(target, h);
  const double disc = p * p + 2.0 * kSlideDecel * q;
  if (!(disc >= 0.0)) return std::nullopt;
  const double root = std::sqrt(disc);
  // The roots without cancellation: one from the formula, the other from their product.
  const double first = p >= 0.0 ? (-p - root) / kSlideDecel : (root - p) / kSlideDecel;
  const double second = first != 0.0 ? -2.0 * q / (kSlideDecel * first) : 0.0;
  SlidingReach out;
  out.residual_m = std::numeric_limits<double>::infinity();
  for (const double t : {first, second}) {
    if (!(t > 0.0) || !std::isfinite(t)) continue;
    const Vec2 miss = target - at_target.vel * t - h * (0.5 * kSlideDecel * t * t);
    const double residual = norm(miss);
    if (residual < out.residual_m || (residual == out.residual_m && t < out.time)) {
      out.residual_m = residual;
      out.time = t;
    }
  }
  if (!(out.residual_m <= tolerance_m)) return std::nullopt;
  const double t = out.time;
  out.start.vel = at_target.vel + h * (kSlideDecel * t);
  const double wz = at_target.spin.z;
  out.start.spin = {at_target.spin.x + kSlideSpinRate * t * h.y,
                    at_target.spin.y - kSlideSpinRate * t * h.x,
                    wz == 0.0 ? 0.0 : wz + (wz > 0.0 ? 1.0 : -1.0) * kSlideSpinDecay * t};
  return out;
}

std::optional<double> thesisSlidingTime(Vec2 target, const BallMotion& at_target, double t0) {
  // Eq. 3.31 with eqs. 3.27 and 3.29: d(t) = v_A t − ½ μs g t² û_A − D, û_A = unit(u_A(t)).
  // Eq. 3.29's spin term has the sign of the thesis's eq. 3.7, ω −= (5 μs g / 2R) t ẑ×û, under
  // which sliding would never end; the code (spec §4) adds it, so the term is negated here.
  const auto h = [&](double t) {
    const Vec2 va = target * (2.0 / t) - at_target.vel;
    const Vec2 wa = Vec2{at_target.spin.x, at_target.spin.y} +
                    Vec2{target.y - at_target.vel.y * t, at_target.vel.x * t - target.x} *
                        (5.0 / (kBallRadius * t));
    const Vec2 ua = va + perpLeft(wa) * kBallRadius;
    const Vec2 d = va * t - ua * (0.5 * kSlideDecel * t * t / norm(ua)) - target;
    return d.x + d.y;  // eq. 3.32
  };
  double t = t0;
  for (int i = 0; i < 100; ++i) {
    const double step = 1e-7 * (t > 1.0 ? t : 1.0);
    const double f = h(t);
    const double df = (h(t + step) - h(t - step)) / (2.0 * step);
    if (!(df != 0.0) || !std::isfinite(df)) return std::nullopt;
    const double next = t - f / df;
    if (!std::isfinite(next) || next <= 0.0) return std::nullopt;
    if (std::fabs(next - t) < 1e-13) return next;
    t = next;
  }
  return std::nullopt;
}

std::optional<RollingReach> reachRolling(Vec2 target, Vec2 direction, double speed,
                                         double rolling_time) {
  const double dir_norm = norm(direction);
  if (!(dir_norm > 0.0) || !(speed >= 0.0) || !(rolling_time >= 0.0)) return std::nullopt;
  if (!std::isfinite(speed) || !std::isfinite(rolling_time)) return std::nullopt;
  const Vec2 dir = direction / dir_norm;
  // Eqs. 3.33–3.34: back along the straight rolling path to the point B where rolling began.
  const Vec2 vb = dir * (speed + kRollDecel * rolling_time);
  const Vec2 b =
      target - dir * (speed * rolling_time + 0.5 * kRollDecel * rolling_time * rolling_time);
  if (!(norm(vb) >= kStill)) return std::nullopt;
  // Rolling at B is sliding there with zero slip.
  const auto slide = reachSlidingWithSlip(b, vb, 0.0);
  if (!slide) return std::nullopt;
  RollingReach out;
  out.start = slide->start;
  out.roll_start = b;
  out.sliding_time = slide->time;
  out.rolling_time = rolling_time;
  return out;
}

std::optional<SlipReach> reachSlidingWithSlip(Vec2 target, Vec2 vel_at_target, double slip) {
  if (!(slip >= 0.0) || !std::isfinite(slip)) return std::nullopt;
  const Vec2 vd = vel_at_target;
  if (!(norm(vd) >= kStill) || !std::isfinite(norm(vd)) || !std::isfinite(norm(target)))
    return std::nullopt;
  SlipReach out;
  const double d_norm = norm(target);
  Vec2 h_dir;
  double t = 0.0;
  if (d_norm < 1e-12) {
    // Already there: no sliding before the target, the slip direction is the caller's v.
    if (slip > 0.0) return std::nullopt;
  } else {
    // u keeps its direction û while sliding (spec §4), so target = v_D t + ½ μs g t² û:
    // t solves h(t) = ½ μs g t² − |target − v_D t| = 0, and û = (target − v_D t) / (½ μs g t²).
    const auto first = firstSlideTime(target, vd);
    if (!first) return std::nullopt;
    t = *first;
    h_dir = (target - vd * t) / (0.5 * kSlideDecel * t * t);
  }
  // At the target u_D = slip · û, i.e. R ẑ×ω_D = u_D − v_D; before it ω is eq. 3.29's.
  const Vec2 spin_term = (h_dir * slip - vd) / kBallRadius;  // = ẑ×ω_D = (−ω_Dy, ω_Dx)
  out.spin_at_target = {spin_term.y, -spin_term.x, 0.0};
  out.time = t;
  out.start.vel = vd + h_dir * (kSlideDecel * t);
  out.start.spin = {out.spin_at_target.x + kSlideSpinRate * t * h_dir.y,
                    out.spin_at_target.y - kSlideSpinRate * t * h_dir.x, 0.0};
  return out;
}

std::optional<RollingReach> reachRollingLeastSlip(Vec2 target, Vec2 direction, double speed) {
  // Rolling distances from 0 to twice the target's distance: beyond that B lies farther
  // behind the start than the target is in front of it and the slip only grows.
  const double reach = 2.0 * norm(target) + 1e-9;
  const double t_max = (std::sqrt(speed * speed + 2.0 * kRollDecel * reach) - speed) / kRollDecel;
  const auto slip = [&](double tr) {
    const auto r = reachRolling(target, direction, speed, tr);
    return r ? r->sliding_time : 1e300;
  };
  constexpr int kSamples = 10;
  int best = 0;
  double best_slip = 1e300;
  for (int i = 0; i <= kSamples; ++i) {
    const double s = slip(t_max * i / kSamples);
    if (s < best_slip) {
      best_slip = s;
      best = i;
    }
  }
  if (best_slip >= 1e300) return std::nullopt;
  double lo = t_max * (best > 0 ? best - 1 : 0) / kSamples;
  double hi = t_max * (best < kSamples ? best + 1 : kSamples) / kSamples;
  constexpr double kGolden = 0.6180339887498949;
  double x1 = hi - kGolden * (hi - lo);
  double x2 = lo + kGolden * (hi - lo);
  double f1 = slip(x1);
  double f2 = slip(x2);
  // Every member of the family is exact: the minimum only needs to be located roughly.
  for (int i = 0; i < 60 && hi - lo > 1e-4 * t_max; ++i) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kGolden * (hi - lo);
      f1 = slip(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kGolden * (hi - lo);
      f2 = slip(x2);
    }
  }
  return reachRolling(target, direction, speed, 0.5 * (lo + hi));
}

}  // namespace ghostball::agent::inverse
