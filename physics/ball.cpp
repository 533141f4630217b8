#include "physics/ball.h"

#include <array>

namespace ghostball::physics {
namespace {

constexpr std::array<std::string_view, 14> kStateNames = {
    "NOTINPLAY",   "STATIONARY",       "SPINNING",         "SLIDING",      "ROLLING",
    "POCKETED_SW", "POCKETED_W",       "POCKETED_NW",      "POCKETED_NE",  "POCKETED_E",
    "POCKETED_SE", "SLIDING_SPINNING", "ROLLING_SPINNING", "UNKNOWN_STATE"};

}  // namespace

std::string_view ballStateName(BallState s) {
  const auto i = static_cast<std::size_t>(s);
  return i < kStateNames.size() ? kStateNames[i] : "UNKNOWN_STATE";
}

bool ballStateFromName(std::string_view name, BallState& out) {
  for (std::size_t i = 0; i < kStateNames.size(); ++i) {
    if (kStateNames[i] == name) {
      out = static_cast<BallState>(i);
      return true;
    }
  }
  return false;
}

}  // namespace ghostball::physics
