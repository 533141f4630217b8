// Ball–ball collision inverses (thesis §3.2.2) for a cue ball (ball1) striking a resting
// object ball (ball2, STATIONARY: the case the planner aims), on FastFiz's collision model
// as physics/collisions.cpp reproduces it (spec §7.1), which is what the inverses must match:
//
// In the collision frame (x along the line of centres from the cue ball to the object ball,
// y to its left, z up) with slip s = (v1x, v1y + R ω1z, −R ω1y) and S = |s|:
//   object after: v2' = (v1x, k), k = μ v1x s_y / S          (the code adds k; eq. 3.20's
//                 ω2' = (0, −s_z κ, s_y κ),                   "− μ v1x û_y" has the wrong sign)
//   cue after:    v1' = (0, v1y − k),  ω1' = ω1 − ω2'
// with μ = 0.01 and κ = −2.5 μ v1x / (S R · 1.000575) (eqs. 3.18–3.23). The cue ball keeps
// no normal speed, so a wanted cue velocity after the hit must be tangential.
//
// All functions are allocation-free and never throw; they return nullopt when no pre-impact
// motion can give what is asked.
#pragma once

#include <optional>

#include "agent/inverse/motion_inverse.h"
#include "physics/constants.h"

namespace ghostball::agent::inverse {

// Rotations between the table frame and the collision frame whose x axis is `normal` (unit,
// from the cue ball's centre to the object ball's at contact).
Vec2 toCollisionFrame(Vec2 normal, Vec2 v);
Vec3 toCollisionFrame(Vec2 normal, Vec3 w);
Vec2 fromCollisionFrame(Vec2 normal, Vec2 v);
Vec3 fromCollisionFrame(Vec2 normal, Vec3 w);

// The forward model above in the collision frame (the object ball at rest): for checks.
struct HitResult {
  BallMotion cue;
  BallMotion object;
};
HitResult hitRestingBall(const BallMotion& cue_before);

// --- §3.2.2.1, in the collision frame: what the cue ball must bring so that the object ball
// leaves with `object_after` (v2', ω2'). Determined: v1x = v2'x, ω1y (eqs. 3.41–3.44) and only
// the sum s_y = v1y + R ω1z (eq. 3.45); the caller picks v1y (the cue's approach angle) and
// then ω1z = (s_y − v1y) / R. ω2'z must be consistent with v2'y (it is −2.5 v2'y / (R·1.000575)
// by the forward model); `consistency` is how far off it is (rad/s).
struct ObjectExitNeeds {
  double normal_speed = 0.0;  // v1x, m/s
  double spin_y = 0.0;        // ω1y, rad/s
  double slip_y = 0.0;        // v1y + R ω1z, m/s
  double consistency = 0.0;   // rad/s
};
std::optional<ObjectExitNeeds> cueForObjectExit(const BallMotion& object_after);

// §3.2.2.1 in the table frame, as the planner needs it: the object ball at `object_pos` must
// leave with velocity `object_vel` (towards its pocket, fast enough to get there). The cue ball
// comes in a straight line from `cue_from` (its position when it last changed direction) and
// arrives with spin `spin_per_speed` × its speed, the spin given in its travel frame (x along
// the travel, y to the left, z up; rad/s per m/s): kRollingSpinPerSpeed for a rolling cue
// ball, {0, 0, 0} for a stun shot. Throw makes the line of centres differ from object_vel's
// direction by atan(μ ŝ_y) (≤ 0.57°); it is found by fixed-point iteration.
inline constexpr Vec3 kRollingSpinPerSpeed{0.0, 1.0 / physics::kBallRadius, 0.0};  // spec §3
struct ObjectAim {
  Vec2 cue_vel;        // m/s, the cue ball's velocity at contact
  Vec3 cue_spin;       // rad/s, its spin at contact (table frame)
  Vec2 ghost;          // m, the cue ball's centre at contact
  Vec2 normal;         // unit, line of centres
  double throw_angle;  // rad, object_vel's direction minus the normal's (counter-clockwise)
};
std::optional<ObjectAim> aimForObjectVelocity(Vec2 object_pos, Vec2 object_vel, Vec2 cue_from,
                                              Vec3 spin_per_speed);

// --- §3.2.2.2, in the collision frame: the cue motion before the hit that leaves the cue ball
// with tangential speed `cue_vel_y_after` and spin `cue_spin_after`, given its normal speed
// v1x (> 0: the object ball's speed along the line of centres, chosen by the caller). Newton
// on the thesis's f1–f3 (eqs. 3.46–3.48, with the code's signs) for (v1y, ω1y, ω1z); ω1x
// passes unchanged.
std::optional<BallMotion> cueBeforeHit(double normal_speed, double cue_vel_y_after,
                                       Vec3 cue_spin_after);

// --- §3.2.2.3, in the collision frame: both balls' wishes, the object's velocity after the hit
// (v2', which fixes v1x = v2'x and needs k = v2'y) and the cue ball's (tangential speed and
// spin after). Four conditions on three unknowns (v1y, ω1y, ω1z): Gauss–Newton for the least
// squares; `residual` is the remaining misfit (m/s and rad/s·R, i.e. m/s) and is ~0 only
// when the wishes are compatible.
struct BothNeeds {
  BallMotion cue_before;
  double residual = 0.0;
};
std::optional<BothNeeds> cueForBoth(Vec2 object_vel_after, double cue_vel_y_after,
                                    Vec3 cue_spin_after);

}  // namespace ghostball::agent::inverse
