// Ball-in-hand placement (issue 8 item 5, thesis §4.4.2): candidate spots for the cue ball, from
// which the planner generates and samples shots like any other (so a spot is chosen for the
// whole outcome, not only for one easy shot). Half the spots are the thesis's: the best points of
// the shape zones (agent/position/shape_zones.h), one per (ball, pocket) way, best rated first;
// the others are points on the lines behind each target ball to each pocket (straight and
// slightly cut, at three distances) and a coarse grid, ranked by the pixel rating of the
// easiest direct shot from there (§2.3.1), so a table with no zone still gets spots.
#pragma once

#include <cstdint>
#include <vector>

#include "agent/planner/rating.h"
#include "rules/game_state.h"

namespace ghostball::agent::planner {

// On the table, not overlapping a ball, and behind the head string when the turn type says so.
bool validPlacement(const rules::GameState& state, physics::Vec2 cue);

// Up to `count` valid spots, best first, at least 5 cm apart. Never empty for a table with room.
std::vector<physics::Vec2> placementSpots(const rules::GameState& state, std::uint32_t targets,
                                          int count, Scratch& scratch);

}  // namespace ghostball::agent::planner
