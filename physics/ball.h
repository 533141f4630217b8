// A ball on the table: identity, motion state, position (m), velocity (m/s), spin (rad/s).
#pragma once

#include <cstdint>
#include <string_view>

#include "physics/constants.h"
#include "physics/vec.h"

namespace ghostball::physics {

// FastFiz's Ball::Type: CUE = 0, ONE..FIFTEEN = 1..15, UNKNOWN_ID = 16.
using BallId = int;
inline constexpr BallId kCueBall = 0;
inline constexpr BallId kEightBall = 8;
inline constexpr BallId kUnknownBall = 16;

// FastFiz's Ball::State, with its integer values (spec §3).
enum class BallState : std::uint8_t {
  kNotInPlay = 0,
  kStationary = 1,
  kSpinning = 2,
  kSliding = 3,
  kRolling = 4,
  kPocketedSW = 5,
  kPocketedW = 6,
  kPocketedNW = 7,
  kPocketedNE = 8,
  kPocketedE = 9,
  kPocketedSE = 10,
  kSlidingSpinning = 11,  // never produced
  kRollingSpinning = 12,  // never produced
  kUnknown = 13,
};

inline constexpr bool isInPlay(BallState s) {
  return s == BallState::kStationary || s == BallState::kSpinning || s == BallState::kSliding ||
         s == BallState::kRolling;
}
inline constexpr bool isMoving(BallState s) {
  return s == BallState::kSliding || s == BallState::kRolling;
}
inline constexpr bool isPocketed(BallState s) {
  return s >= BallState::kPocketedSW && s <= BallState::kPocketedSE;
}

std::string_view ballStateName(BallState s);  // FastFiz identifier, e.g. "POCKETED_SW"
bool ballStateFromName(std::string_view name, BallState& out);

struct Ball {
  Vec2 pos;   // m, table frame (origin SW corner, x across, y along)
  Vec2 vel;   // m/s (FastFiz's vz is always 0)
  Vec3 spin;  // rad/s, z up
  BallState state = BallState::kNotInPlay;
  BallId id = kUnknownBall;

  constexpr bool operator==(const Ball&) const = default;
};

// Contact-point slip velocity u = v + R (ẑ × ω), spec §3.
inline Vec2 slipVelocity(const Ball& b) {
  return {b.vel.x - kBallRadius * b.spin.y, b.vel.y + kBallRadius * b.spin.x};
}

}  // namespace ghostball::physics
