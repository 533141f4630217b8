#include "agent/planner/time_budget.h"

#include <algorithm>
#include <cmath>

namespace ghostball::agent::planner {

double shotBudgetSeconds(const Clock& clock, int own_balls_left, const PlannerParams& p) {
  if (!clock.limited()) return p.unlimited_shot_seconds;
  const double usable = clock.remainingSeconds() - p.reserve_seconds;
  if (usable <= 0.0) return 0.0;
  const double expected_shots = std::max(1, own_balls_left) * p.shots_per_ball + 2.0;
  return std::min(p.max_shot_seconds, usable / expected_shots);
}

std::chrono::steady_clock::time_point shotDeadline(const Clock& clock, int own_balls_left,
                                                   const PlannerParams& params) {
  const double seconds = shotBudgetSeconds(clock, own_balls_left, params);
  // An infinite budget (bench planner) is no deadline: the search ends at its sample budget.
  if (std::isinf(seconds)) return clock.deadline;
  const auto now = std::chrono::steady_clock::now();
  const auto budget = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(seconds));
  return std::min(clock.deadline, now + budget);
}

}  // namespace ghostball::agent::planner
