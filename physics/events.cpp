#include "physics/events.h"

#include <array>

namespace ghostball::physics {

std::string_view eventTypeName(EventType t) {
  static constexpr std::array<std::string_view, 8> kNames = {
      "NO_EVENT", "STATE_CHANGE", "BALL_COLLISION", "RAIL_COLLISION",
      "POCKETED", "CUE_STRIKE",   "MISCUE",         "UNKNOWN_EVENT"};
  const auto i = static_cast<std::size_t>(t);
  return i < kNames.size() ? kNames[i] : "UNKNOWN_EVENT";
}

bool ShotSummary::wasPocketed(BallId id) const {
  for (int k = 0; k < num_pocketed; ++k) {
    if (pocketed[k].ball == id) return true;
  }
  return false;
}

}  // namespace ghostball::physics
