#include "cli/two_shot.h"

#include <algorithm>

#include "cli/json_io.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "rules/game.h"

namespace ghostball::cli {

std::vector<TwoShotRow> auditTwoShots(const rules::GameState& state,
                                      const agent::planner::Plan& plan,
                                      const agent::planner::PlannerParams& params,
                                      const physics::Noise& noise, const TwoShotOptions& options) {
  std::vector<agent::planner::RatedVariant> rated;
  for (const agent::planner::RatedVariant& v : plan.rated) {
    if (!v.safety && v.samples > 0) rated.push_back(v);
  }
  // The halving's order: the longest kept first, then by mean value.
  std::stable_sort(rated.begin(), rated.end(), [](const auto& x, const auto& y) {
    if (x.samples != y.samples) return x.samples > y.samples;
    return x.value > y.value;
  });
  if (static_cast<int>(rated.size()) > options.variants) {
    rated.resize(static_cast<std::size_t>(options.variants));
  }
  agent::planner::JPoolPlanner next_planner(params, options.threads,
                                            agent::planner::taskSeed(options.seed, 2, 0));
  physics::Simulator sim;
  std::vector<TwoShotRow> rows;
  for (std::size_t j = 0; j < rated.size(); ++j) {
    TwoShotRow row;
    row.variant = rated[j];
    row.chosen = rated[j].shot.params == plan.shot.params &&
                 rated[j].shot.cue_x == plan.shot.cue_x && rated[j].shot.cue_y == plan.shot.cue_y;
    for (int m = 0; m < options.executions; ++m) {
      physics::Rng rng(agent::planner::taskSeed(options.seed, j, static_cast<std::uint64_t>(m)));
      rules::GameShot shot = rated[j].shot;
      shot.params = noise.applied(shot.params, rng);
      rules::GameState after = state;
      const rules::ShotReport r = rules::executeShot(after, shot, sim, rng);
      // Refused parameters are resubmitted by servers: not a turn kept, not one lost to the shot.
      if (!r.simulated() || r.verdict.foul || r.verdict.switch_sides) continue;
      if (r.verdict.game_over) {
        if (r.verdict.shooter_wins) {
          row.kept_once += 1.0;
          row.kept_twice += 1.0;
        }
        continue;
      }
      row.kept_once += 1.0;
      if (!rules::isShotRequired(after)) {
        row.kept_twice += 1.0;  // a decision turn (9-ball push-out answer): nothing to miss yet
        continue;
      }
      row.kept_twice +=
          next_planner.plan(after, noise, agent::Clock::unlimited(), static_cast<std::uint64_t>(m))
              .success;
    }
    row.kept_once /= options.executions;
    row.kept_twice /= options.executions;
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json twoShotToJson(const std::vector<TwoShotRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const TwoShotRow& r : rows) {
    out.push_back({{"chosen", r.chosen},
                   {"ball", static_cast<int>(r.variant.shot.ball)},
                   {"pocket", static_cast<int>(r.variant.shot.pocket)},
                   {"params", shotToJson(r.variant.shot.params)},
                   {"samples", r.variant.samples},
                   {"value", r.variant.value},
                   {"success", r.variant.success},
                   {"kept_once", r.kept_once},
                   {"kept_twice", r.kept_twice}});
  }
  return out;
}

}  // namespace ghostball::cli
