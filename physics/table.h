// The FastFiz table: cushion lines, pocket lines and the identifiers the events use (spec §1).
#pragma once

#include <cstdint>
#include <string_view>

#include "physics/ball.h"
#include "physics/constants.h"
#include "physics/vec.h"

namespace ghostball::physics {

// Table::Pocket.
enum class Pocket : std::uint8_t {
  kSW = 0,
  kW = 1,
  kNW = 2,
  kNE = 3,
  kE = 4,
  kSE = 5,
  kUnknown = 6
};

// Table::BoundaryId values used by rail events; "SW" is the west cushion below the side pocket.
enum class Rail : std::uint8_t {
  kSW = 1,
  kNW = 3,
  kN = 5,
  kNE = 7,
  kSE = 9,
  kS = 11,
  kUnknown = 12,
};

std::string_view pocketName(Pocket p);  // "SW", "W", ...
std::string_view railName(Rail r);      // "SW_RAIL", ...
bool pocketFromName(std::string_view name, Pocket& out);
bool railFromName(std::string_view name, Rail& out);

inline constexpr BallState pocketedState(Pocket p) {
  return static_cast<BallState>(static_cast<int>(BallState::kPocketedSW) + static_cast<int>(p));
}

// The API's pocket "centre" aim points (§1); the physics itself uses only the pocket lines.
Vec2 pocketAimPoint(Pocket p);

// The side pocket window on the x = R / x = W − R lines (§1).
inline constexpr double kSidePocketLowY = 0.5 * kTableLength - kSidePocketHalfWidth;
inline constexpr double kSidePocketHighY = 0.5 * kTableLength + kSidePocketHalfWidth;

}  // namespace ghostball::physics
