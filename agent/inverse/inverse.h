// Inverse physics for the planner (issue 8 item 1, thesis §3.2): one include for all of it.
//
// Every function is a pure computation on plain values (physics::Vec2/Vec3, ShotParams,
// BallMotion), allocation-free, never throws, and returns nullopt / an empty result when no
// answer exists. The model is our physics/ (FastFiz 0.2 as the code behaves, spec §3–§8), not
// the thesis's printed equations where they differ: a is negated in the strike, I uses 160 g ×
// 0.995473, the strike has c1, the sliding spin update and the collision throw have the code's
// signs. Cushions and other balls are not considered by the motion functions: check the path.
//
// What to call for what:
// * Pot the object ball at `object` towards velocity v_obj (direction to the pocket, speed
//   enough to get there): aimForObjectVelocity(object, v_obj, cue_pos, kRollingSpinPerSpeed)
//   gives the ghost point (allowing for throw) and the cue ball's velocity at contact
//   (collision_inverse.h). Then, for a straight shot φ = direction(cue_pos → ghost):
//   speedToArriveWith(a, b, θ, |ghost − cue_pos|, |cue_vel|) gives V0 (shot_inverse.h); check
//   with freeMotionAfter that the cue ball is rolling at contact if you assumed it.
// * Make the cue ball halt d metres away: speedToHaltAt(a, b, θ, d); the rest point of a shot:
//   haltingOffset(shot) / haltingDistance(shot) (shot_inverse.h).
// * Shot parameters for a wanted cue-ball motion after the strike: shotsForCueMotion(v, ω)
//   (both genuine b roots), or shotsForCueMotionAt(v, ω_xy, θ) / shotsForCueMotionLowest when
//   only v and the spin's table-plane part matter (shot_inverse.h).
// * Reach a point with given velocities: reachSliding (sliding there) or reachRolling /
//   reachRollingLeastSlip (rolling there) give the start motion (motion_inverse.h); feed it to
//   shotsForCueMotion*.
// * Cue ball position play off a hit: cueBeforeHit (the cue's wish only) or cueForBoth (cue and
//   object) give the cue motion before contact (collision_inverse.h); off a cushion:
//   beforeRail (rail_inverse.h).
#pragma once

#include "agent/inverse/collision_inverse.h"
#include "agent/inverse/motion_inverse.h"
#include "agent/inverse/rail_inverse.h"
#include "agent/inverse/shot_inverse.h"
