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

int ShotSummary::objectBallsOnRails() const {
  int n = 0;
  for (BallId id = 1; id < 16; ++id) n += (rail_balls >> id) & 1U;
  return n;
}

void ShotSummary::add(const Event& e) {
  ++num_events;
  duration = e.time;
  const bool before_contact = first_collision_ball2 == kUnknownBall;
  if (e.type != EventType::kCueStrike && before_contact) {
    if (e.ball1_after.pos.y > max_ball1_y_to_first_contact) {
      max_ball1_y_to_first_contact = e.ball1_after.pos.y;
    }
    if (e.ball1_after.pos.y < min_ball1_y_to_first_contact) {
      min_ball1_y_to_first_contact = e.ball1_after.pos.y;
    }
  }
  switch (e.type) {
    case EventType::kBallCollision:
      if (before_contact) {
        first_collision_ball1 = e.ball1;
        first_collision_ball2 = e.ball2;
      }
      break;
    case EventType::kRailCollision:
      ++rail_contacts;
      if (!before_contact) ++rail_contacts_after_first_contact;
      if (e.ball1 != kCueBall) ++object_rail_contacts;
      if (e.ball1 >= 0 && e.ball1 < 16) {
        rail_balls = static_cast<std::uint16_t>(rail_balls | (1U << e.ball1));
      }
      break;
    case EventType::kPocketed:
      if (num_pocketed < static_cast<int>(pocketed.size())) {
        pocketed[num_pocketed++] = {e.ball1, e.pocket};
      }
      if (e.ball1 == kCueBall) scratch = true;
      break;
    default:
      break;
  }
}

}  // namespace ghostball::physics
