#include "agent/position/pocket_ways.h"

namespace ghostball::agent::position {

shots::Obstacles objectBalls(const physics::TableState& table) {
  shots::Obstacles o;
  for (const physics::Ball& b : table) {
    if (!physics::isInPlay(b.state) || b.id == physics::kCueBall) continue;
    const auto k = static_cast<std::size_t>(o.count);
    o.pos[k] = b.pos;
    o.id[k] = b.id;
    ++o.count;
  }
  return o;
}

void directPocketWays(const shots::Obstacles& obstacles, std::uint32_t pocketable,
                      double min_width_rad, std::vector<PocketWay>& ways,
                      const KnownWindows* known) {
  ways.clear();
  // A window is open at min_width iff its width reaches it, so a known window decides for any
  // min_width at or above the one it was found at.
  const bool use_known = known != nullptr && min_width_rad >= kKnownMinWidth;
  for (int i = 0; i < obstacles.count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const physics::BallId b = obstacles.id[k];
    if ((pocketable & shots::ballBit(b)) == 0) continue;
    if (use_known && (known->balls & shots::ballBit(b)) != 0) {
      for (const shots::PocketMouth& m : shots::pocketMouths()) {
        const auto& w = known->window[b][static_cast<std::size_t>(m.pocket)];
        if (w && w->width >= min_width_rad) ways.push_back({b, m.pocket, obstacles.pos[k], *w});
      }
      continue;
    }
    for (const shots::PocketMouth& m : shots::pocketMouths()) {
      // "it is checked if the path for the ball into the pocket is clear" (§2.3.2): a direct
      // way, no cushion assist, as ShotGenerator's `direct` shots.
      const auto w = shots::pocketWindow(obstacles.pos[k], m.pocket, obstacles, shots::ballBit(b),
                                         min_width_rad, false);
      if (w) ways.push_back({b, m.pocket, obstacles.pos[k], *w});
    }
  }
}

}  // namespace ghostball::agent::position
