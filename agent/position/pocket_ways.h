// The direct ways into the pockets that both position models start from: the pixelwise rating
// (thesis §2.3.1) and the shape zones (§2.3.2) each ask, for every ball the player may pocket,
// which pockets it can be sent into straight (no cushion assist) past the other balls. The cue
// ball is not an obstacle: it is the ball that will move.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "agent/shots/geometry.h"
#include "physics/table_state.h"

namespace ghostball::agent::position {

struct PocketWay {
  physics::BallId ball;
  physics::Pocket pocket;
  physics::Vec2 pos;          // m, the object ball
  shots::AngleWindow window;  // the object ball's directions into the pocket
};

// Every pocket window of some balls of one table, found for another reason (the planner rates
// every ball's windows after each simulated shot): per ball id and pocket, what pocketWindow
// gives with the cue ball ignored at its default min_width, kKnownMinWidth (empty: closed).
inline constexpr double kKnownMinWidth = 1e-6;  // rad
struct KnownWindows {
  std::array<std::array<std::optional<shots::AngleWindow>, 6>, physics::kMaxBalls> window{};
  std::uint32_t balls = 0;  // ballBit per ball whose windows are all here
};

// The in-play balls of `table` other than the cue ball, in table order.
shots::Obstacles objectBalls(const physics::TableState& table);

// Replaces `ways` (reusing its storage: no allocation once it has the capacity) with the open
// direct ways of the balls of `obstacles` in `pocketable` (bit k: ball k) whose window is at
// least `min_width_rad` wide, in obstacle order, then pocket order. The windows in `known` (of
// the same table) are taken as they are: the same ways, without finding them again.
void directPocketWays(const shots::Obstacles& obstacles, std::uint32_t pocketable,
                      double min_width_rad, std::vector<PocketWay>& ways,
                      const KnownWindows* known = nullptr);

}  // namespace ghostball::agent::position
