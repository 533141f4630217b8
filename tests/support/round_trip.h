// Seeded round trips of every inverse against the forward simulator, shared by
// tests/agent_inverse_test.cpp (which asserts the fractions) and inverse_bench (which prints
// them with timings). Each trip simulates random parameters forward with physics::Simulator
// (or, below a shot, physics's own advance / resolve* functions, which the simulator is made
// of), inverts from the observed state, re-simulates the inverted answer the same way and
// measures how far the re-simulated ball ends from the target: for the motion inverses both
// the target point and the rest point the target's velocities lead to (so velocities count).
//
// Test/benchmark support, not planner code: it allocates (event logs, timing samples).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "physics/ball.h"

namespace ghostball::agent::inverse {

struct RoundTripStats {
  std::string_view name;
  int cases = 0;
  int solved = 0;                // the inverse returned an answer
  int within_1mm = 0;            // ... and its re-simulation ends within 1 mm of the target
  int two_roots = 0;             // kShot: cases where both b roots were returned (and re-simulated)
  int confirmed_unsolvable = 0;  // kSpeedToArrive: unsolved cases a V0 scan finds no answer for
  double worst_m = 0.0;          // largest miss among the solved cases (m)
  std::vector<double> call_us;   // µs per inverse call, one sample per case

  double medianMicroseconds() const;
  double fractionWithin() const { return cases > 0 ? double(within_1mm) / cases : 0.0; }
};

// The inverses, in the order inverse_bench prints them.
enum class RoundTrip {
  kSliding,        // §3.2.1.1 reachSliding: a point on a sliding path
  kSlidingSlip,    // §3.2.1.1 reachSlidingWithSlip from D, v_D, |u_D|: D, v_D and |u_D| again
  kRolling,        // §3.2.1.2 reachRollingLeastSlip: a point on the rolling part of a path
  kRollingGiven,   // §3.2.1.2 reachRolling with the original rolling time (the original start)
  kHalting,        // §3.2.1.3 haltingOffset(shot) vs the simulated rest point
  kShot,           // §3.2.4 shotsForCueMotion: every returned b root re-simulated
  kSpeedToHalt,    // speedToHaltAt: the cue ball halts at the asked distance
  kSpeedToArrive,  // speedToArriveWith: the cue ball's speed when it first is that far out
  kObjectAim,      // §3.2.2.1 aimForObjectVelocity: the object ball's rest point
  kObjectExit,     // §3.2.2.1 cueForObjectExit (collision frame): the object ball's rest point
  kCueBeforeHit,   // §3.2.2.2 cueBeforeHit: the cue ball's rest point after the hit
  kBoth,           // §3.2.2.3 cueForBoth: both balls' rest points (the worse of the two)
  kRail,           // §3.2.3 beforeRail: the ball's rest point after the bounce
  // The planner's chain: reach a point on a simulated path, turn the start into shot
  // parameters, run the shots with physics::Simulator and look where the cue ball is then.
  kSlidingShot,  // reachSliding → shotsForCueMotion
  kRollingShot,  // reachRollingLeastSlip → shotsForCueMotionLowest (from 5°)
};
inline constexpr int kRoundTripCount = 15;
std::string_view roundTripName(RoundTrip which);

RoundTripStats runRoundTrip(RoundTrip which, int cases, std::uint64_t seed);

// A lone ball advanced by t seconds as the simulator would (split at its state changes).
// False on the simulator's zero-vector error.
bool advanceLone(physics::Ball& ball, double t);

}  // namespace ghostball::agent::inverse
