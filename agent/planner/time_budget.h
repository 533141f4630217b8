// Time management (issue 8 item 4): the thinking budget of one shot from the game clock and the
// balls left. The search is anytime (selection.h stops at the deadline with the best shot found
// so far), so the budget only has to leave enough for the rest of the game.
#pragma once

#include <chrono>

#include "agent/planner/params.h"
#include "agent/player.h"

namespace ghostball::agent::planner {

// Seconds for this shot: with an unlimited clock params.unlimited_shot_seconds; else the time
// left minus params.reserve_seconds shared over the shots still expected (own balls left ×
// params.shots_per_ball, plus the 8 and one spare), never more than params.max_shot_seconds.
double shotBudgetSeconds(const Clock& clock, int own_balls_left, const PlannerParams& params);

// The deadline of this shot: now + the budget, and never after the clock's own deadline.
std::chrono::steady_clock::time_point shotDeadline(const Clock& clock, int own_balls_left,
                                                   const PlannerParams& params);

}  // namespace ghostball::agent::planner
