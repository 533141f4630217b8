// Inverse motion of one free ball (thesis §3.2.1): which start velocities carry a ball from
// its position to a target point with given velocities, sliding (§3.2.1.1) or rolling
// (§3.2.1.2), and where a ball with given start velocities halts (§3.2.1.3). Also the
// closed-form forward motion these inverses are checked against.
//
// The model is FastFiz's as our physics/ reproduces it (spec §3–§4): while sliding the slip
// velocity u = v + R ẑ×ω keeps its direction û (du/dt = −(7/2) μs g û, from §4's v and ω
// updates), so sliding ends after τs = 2|u|/(7 μs g); rolling is straight along v̂ with
// deceleration μr g. No cushions or other balls: positions are offsets from the start (m),
// velocities m/s, spins rad/s, times s. Everything here is allocation-free and never throws.
#pragma once

#include <optional>

#include "physics/vec.h"

namespace ghostball::agent::inverse {

using physics::Vec2;
using physics::Vec3;

// A ball's velocities at one instant.
struct BallMotion {
  Vec2 vel;   // m/s
  Vec3 spin;  // rad/s
};

// Where a ball is (offset from its start, m) and how it moves at some time.
struct MotionAt {
  Vec2 offset;
  BallMotion motion;
};

// Spec §3: the contact-point slip u = v + R ẑ×ω (m/s).
Vec2 slipOf(const BallMotion& m);

// Forward closed form of spec §4 (sliding then rolling, ωz decaying at its per-state rate):
// the ball `t` seconds after it started with `start`. Balls slower than 1e-10 m/s stay put.
MotionAt freeMotionAfter(const BallMotion& start, double t);

// Seconds of sliding (τs, thesis eq. 3.9), of rolling after it (τr, eq. 3.13), and in all.
double slidingTime(const BallMotion& start);
double movingTime(const BallMotion& start);

// Thesis eq. 3.37: where a ball started with `start` comes to rest, as an offset (m).
Vec2 haltingOffset(const BallMotion& start);

// --- §3.2.1.1: reach `target` (offset, m) while still sliding, with exactly `at_target`.
// The slip at the target must be non-zero. Because û is constant, the component of
// target − v_D t along û gives t in closed form (½ μs g t² + (v_D·û) t − D·û = 0; of its two
// roots the one with the smaller miss below is taken); the thesis's Newton iteration on
// eq. 3.32 converges to the same t (see the test). A target
// is consistent only if the perpendicular part of target − v_D t − ½ μs g t² û vanishes
// (7 conditions, 6 unknowns): `residual_m` is its length, and targets whose residual
// exceeds `tolerance_m` get nullopt. ωz at the start is only determined when ωz ≠ 0 at
// the target; otherwise it is returned as 0 (the path does not depend on it).
struct SlidingReach {
  BallMotion start;
  double time = 0.0;        // s from the start to the target
  double residual_m = 0.0;  // m, the inconsistency described above
};
std::optional<SlidingReach> reachSliding(Vec2 target, const BallMotion& at_target,
                                         double tolerance_m = 1e-6);

// The thesis's own iteration (eq. 3.32, Newton from `t0`): kept for the worked example only.
// Returns the time or nullopt if it does not converge.
std::optional<double> thesisSlidingTime(Vec2 target, const BallMotion& at_target, double t0);

// --- §3.2.1.1 without the over-determination: reach `target` with velocity `vel_at_target`
// while sliding, still slipping there at `slip` m/s (0: it starts rolling exactly there). The
// path depends only on the target and v_D, not on the slip: the smallest t > 0 with
// |target − v_D t| = ½ μs g t² (bracketed between the turning points of the squared equation,
// a quartic, then safeguarded Newton), û = unit(target − v_D t); the slip then fixes the spin
// at the target,
// u_D = slip · û, and the start's. ωz is free (returned 0). The one-parameter family a
// planner chooses from when the cue ball must meet a ghost ball at a given velocity.
struct SlipReach {
  BallMotion start;
  Vec3 spin_at_target;  // rad/s (z left 0)
  double time = 0.0;    // s
};
std::optional<SlipReach> reachSlidingWithSlip(Vec2 target, Vec2 vel_at_target, double slip);

// --- §3.2.1.2: reach `target` rolling along `direction` (unit) at `speed` (m/s, may be 0 to
// halt there). The solutions form a one-parameter family (the thesis's own worked example,
// table 3.1, finds a different one from the shot it started from), so the parameter is
// explicit: the ball rolls for `rolling_time` s before the target, starting to roll at
// `roll_start` = B, reached by reachSlidingWithSlip(B, v_B, 0). Why one parameter: with eqs.
// 3.27 and 3.29, u_A = (7/t)(B − v_B t), so the thesis's f (eq. 3.35) is parallel to û with
// length |B − v_B t| − ½ μs g t², and its g (eq. 3.36) is 2|B − v_B t|/(μs g t) − t: both
// vanish on the same curve ½ μs g t² = |B − v_B t| in (t_D, t). Its 2-D Newton has a singular
// Jacobian there and stops wherever it meets the curve.
struct RollingReach {
  BallMotion start;
  Vec2 roll_start;            // B, offset (m)
  double sliding_time = 0.0;  // s, start → B
  double rolling_time = 0.0;  // s, B → target
};
std::optional<RollingReach> reachRolling(Vec2 target, Vec2 direction, double speed,
                                         double rolling_time);

// The member of that family with the least slip at the start (the least spin the cue has to
// impart; zero when the start lies on the line behind the target, a plain rolling shot):
// golden-section search over the rolling time.
std::optional<RollingReach> reachRollingLeastSlip(Vec2 target, Vec2 direction, double speed);

}  // namespace ghostball::agent::inverse
