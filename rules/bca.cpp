#include "rules/bca.h"

#include "physics/constants.h"
#include "rules/detail.h"

namespace ghostball::rules::bca {

using physics::kBallRadius;
using physics::kHeadStringY;

bool validCuePlacement(const physics::TableState& table, double x, double y, bool behind_line) {
  constexpr double R = kBallRadius;
  if (!(x == x) || !(y == y)) return false;  // NaN
  if (physics::fless(x, R) || physics::fgreater(x, physics::kTableWidth - R)) return false;
  if (physics::fless(y, R) || physics::fgreater(y, physics::kTableLength - R)) return false;
  if (behind_line && y < kHeadStringY) return false;
  for (const physics::Ball& b : table) {
    if (b.id == physics::kCueBall || !physics::isInPlay(b.state)) continue;
    const double dx = b.pos.x - x, dy = b.pos.y - y;
    if (4.0 * R * R - (dx * dx + dy * dy) > physics::kEpsilon) return false;
  }
  return true;
}

bool validCall(const GameState& state, const GameShot& shot) {
  const int pocket = static_cast<int>(shot.pocket);
  if (pocket < 0 || pocket > 5) return false;
  const physics::BallId id = shot.ball;
  if (id < 1 || id > 15) return false;
  if (!physics::isInPlay(detail::stateOf(state.table, id))) return false;
  if (state.open_table) return id != physics::kEightBall;
  if (detail::groupCleared(state.table, state.solids)) return id == physics::kEightBall;
  return detail::inGroup(id, state.solids);
}

bool headStringRespected(const physics::TableState& placed, const physics::ShotSummary& summary) {
  const physics::BallId first = summary.firstBallHit();
  if (first == physics::kUnknownBall) return false;
  const physics::Ball* object = placed.find(first);
  if (object && object->pos.y < kHeadStringY) return true;  // in front of the line: playable
  return summary.min_ball1_y_to_first_contact < kHeadStringY;  // crossed before the contact
}

}  // namespace ghostball::rules::bca
