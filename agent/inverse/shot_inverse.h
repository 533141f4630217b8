// Cue-strike inverse (thesis §3.2.4) and the shot-level helpers the planner uses to pick V0.
//
// The forward model is physics/cue_strike.cpp (spec §5), including what the thesis leaves out:
// FastFiz negates a before the physics (so right english, a > 0, gives ωz > 0), the moment of
// inertia uses 160 g × 0.995473 and the strike denominator carries the fudge c1 = 0.999425.
// In the frame where the cue ball travels along +x (left = +y), spec §5 gives, with a' = −a,
// K = F/I and s = F cosθ / m:
//   ω_along = −K a' sinθ,   ω_left = K (b cosθ − c sinθ),   ωz = −K a' cosθ,
// so θ = atan(ω_along / ωz) (eq. 3.56), F = m s / cosθ, K a' = −ω_along sinθ − ωz cosθ, and
// b solves b cosθ − c sinθ = ω_left / K with c = √(R² − a'² − b²). Writing b = ρ sin α,
// c = ρ cos α (ρ² = R² − a'²) this is ρ sin(α − θ) = ω_left / K: the thesis's two roots of
// eq. 3.59 are α = θ + β and α = θ − π − β (β = asin(ω_left / Kρ)). The second has c ≥ 0,
// the only contact FastFiz can produce, only for heavy draw (ω_left ≤ −Kρ cosθ); otherwise it
// is the mirror hit c < 0 and does not reproduce the spin. Both roots share V0, because
// the strike's offset term a'² + b² cos²θ + c² sin²θ − 2bc cosθ sinθ = a'² + (ω_left/K)²
// (the thesis's "two possible values for V0" is a slip).
//
// Everything here is allocation-free and never throws. "Within the limits" means FastFiz's
// parameter checks (spec §8: V, θ, a, b with the +0.001 shifts) but not the cue-stick
// clearance, which depends on the table: call physics::checkShotPreconditions for that.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "agent/inverse/motion_inverse.h"
#include "physics/shot_params.h"

namespace ghostball::agent::inverse {

using physics::ShotParams;

// The cue ball's velocities just after the strike (physics::applyCueStrike).
BallMotion strikeMotion(const ShotParams& shot);

// Spec §8's parameter bits for `shot` (BAD_A/B/THETA/PHI/V), the cue-stick bit left out.
std::uint32_t cueLimitBits(const ShotParams& shot);
inline bool withinCueLimits(const ShotParams& shot) {
  return cueLimitBits(shot) == 0;
}

// Up to two shots, ordered by b (the larger first).
struct StrikeSolutions {
  std::array<ShotParams, 2> shots{};
  int count = 0;
};

// §3.2.4: the shots that give the cue ball exactly `start` (v, and ω including ωz), within
// the limits. With a' = 0 (ω_along = ωz = 0) θ is free and `theta_if_free` (degrees) is used.
StrikeSolutions shotsForCueMotion(const BallMotion& start, double theta_if_free = 5.0);

// The same for a motion given only by v and the spin's x, y parts (all the path depends on):
// the elevation is chosen (`theta`, degrees) and ωz follows from it, ωz = ω_along / tanθ.
// ω_along ≠ 0 (a curving, massé path) needs theta > 0.
StrikeSolutions shotsForCueMotionAt(Vec2 vel, Vec2 spin_xy, double theta);

// shotsForCueMotionAt at the lowest elevation from `theta_min` up in whole-degree steps (to
// 69°) that has a solution: more elevation needs less side offset for the same curve.
StrikeSolutions shotsForCueMotionLowest(Vec2 vel, Vec2 spin_xy, double theta_min = 5.0);

// Where the cue ball struck with `shot` halts if it meets nothing (eq. 3.37): offset (m)
// and its length.
Vec2 haltingOffset(const ShotParams& shot);
double haltingDistance(const ShotParams& shot);

// The cue speed V0 (m/s) that makes the cue ball struck with (a, b, θ) halt `distance` m from
// its start (φ does not matter). Exact up to rounding: the strike is linear in V0 and the
// path then scales as V0² (every time scales as V0, every velocity as V0).
// nullopt if V0 would leave [0, 10] or the shot cannot move the ball.
std::optional<double> speedToHaltAt(double a, double b, double theta, double distance);

// The cue speed V0 (m/s) with which the cue ball struck with (a, b, θ) is `distance` m from
// its start for the first time moving at `speed` m/s (sliding or rolling by then, whichever
// the shot gives). speed = 0 is speedToHaltAt. Uses the same V0² scaling: on the V0 = 1 path
// it solves |r(τ)| speed² = distance |v(τ)|² at the first τ where |r| is at its running
// maximum (a first arrival; a massé-draw path can turn back and out again). nullopt if no V0
// in [0, 10] does it: the first-arrival speed jumps where a path turns back, so some
// (distance, speed) pairs have no V0 at all.
std::optional<double> speedToArriveWith(double a, double b, double theta, double distance,
                                        double speed);

}  // namespace ghostball::agent::inverse
