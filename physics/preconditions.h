// FastFiz's shot precondition check (isPhysicallyPossible) and placement check
// (isValidBallPlacement), bugs included (spec §8, §16.3).
#pragma once

#include <cstdint>
#include <string>

#include "physics/shot_params.h"
#include "physics/table_state.h"

namespace ghostball::physics {

// Precondition and placement bits, with FastFiz's values.
enum PreconditionBits : std::uint32_t {
  kBadAValue = 1,
  kBadBValue = 2,
  kBadThetaValue = 4,
  kBadPhiValue = 8,
  kBadVValue = 16,
  kBadXValue = 32,
  kBadYValue = 64,
  kCueStickCollision = 128,
  kBallOverlap = 256,
};

// OR of the bits above (0 = possible). Checks only the cue parameters and the cue stick.
std::uint32_t checkShotPreconditions(const TableState& state, const ShotParams& shot);

// BAD_X_VAL / BAD_Y_VAL / BALL_OVERLAP for in-play balls. FastFiz never calls this before
// simulating; the rules issue uses it for ball-in-hand validation.
std::uint32_t checkBallPlacement(const TableState& state);

// "BAD_A_VAL|CUE_STICK_COLLISION" style names.
std::string preconditionBitNames(std::uint32_t bits);

}  // namespace ghostball::physics
