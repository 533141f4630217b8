#include "cli/plan.h"

#include <istream>
#include <iterator>
#include <ostream>

#include "cli/analyze.h"
#include "cli/json_io.h"
#include "cli/two_shot.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "rules/game.h"
#include "rules/game_codec.h"
#include "rules/names.h"

namespace ghostball::cli {

nlohmann::json planToJson(const rules::GameState& state, const agent::planner::Plan& plan,
                          double noise_factor) {
  nlohmann::json j;
  j["state"] = rules::formatGameState(state);
  j["game"] = rules::gameTypeName(state.game_type);
  j["noise"] = noise_factor;
  j["kind"] = plan.kind;
  j["decision"] = static_cast<int>(plan.shot.decision);
  j["params"] = shotToJson(plan.shot.params);
  j["cue"] = plan.place_cue ? nlohmann::json{{"x", plan.shot.cue_x}, {"y", plan.shot.cue_y}}
                            : nlohmann::json(nullptr);
  j["ball"] = static_cast<int>(plan.shot.ball);
  j["pocket"] = static_cast<int>(plan.shot.pocket);
  j["estimate"] = {{"success", plan.success},
                   {"foul", plan.foul},
                   {"value", plan.value},
                   {"samples", plan.samples},
                   {"variants", plan.variants},
                   {"candidates", plan.candidates},
                   {"naive_failed", plan.naive_failed},
                   {"repaired", plan.repaired},
                   {"position_variants", plan.position_variants},
                   {"position", plan.position},
                   {"total_samples", plan.total_samples},
                   {"lookahead_outcomes", plan.lookahead_outcomes},
                   {"widened", plan.widened},
                   {"deadline_hit", plan.deadline_hit},
                   {"seconds", plan.seconds}};
  rules::GameState after = state;
  physics::Simulator sim;
  physics::Rng rng(kExpectedRngSeed);
  const rules::ShotReport r = rules::executeShot(after, plan.shot, sim, rng);
  j["expected"] = {{"result", std::string(rules::shotResultFastFizName(r.result))},
                   {"state", rules::formatGameState(after)}};
  return j;
}

int runPlan(const PlanOptions& o, std::istream& in, std::ostream& out) {
  if (o.dump_params) {
    agent::planner::PlannerParams params;
    if (!o.params_file.empty()) params = agent::planner::loadParams(o.params_file);
    out << agent::planner::paramsToJson(params).dump(2) << "\n";
    return 0;
  }
  std::string text = o.state;
  if (text.empty() || text == "-") {
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const rules::GameState state = loadGameState(text);
  if (rules::isTerminal(state)) throw std::runtime_error("the game state is terminal: no move");
  if (rules::gameTypeName(state.game_type) != o.game) {
    throw std::runtime_error("the game state is a game of " +
                             std::string(rules::gameTypeName(state.game_type)) +
                             ", not of --game " + o.game);
  }
  agent::planner::PlannerParams params;
  if (!o.params_file.empty()) params = agent::planner::loadParams(o.params_file);
  agent::planner::JPoolPlanner planner(params, o.threads, o.seed);
  const physics::Noise noise =
      o.noise > 0.0 ? physics::Noise::fastfiz(o.noise) : physics::Noise::none();
  agent::Clock clock =
      o.seconds > 0.0 ? agent::Clock::in(o.seconds) : agent::Clock::fromState(state);
  const agent::planner::Plan plan = planner.plan(state, noise, clock);
  nlohmann::json j = planToJson(state, plan, o.noise);
  if (o.two_shot > 0) {
    TwoShotOptions t;
    t.variants = o.two_shot_variants;
    t.executions = o.two_shot;
    t.threads = o.threads;
    t.seed = o.two_shot_seed != 0 ? o.two_shot_seed : o.seed;
    j["two_shot"] = twoShotToJson(auditTwoShots(state, plan, params, noise, t));
  }
  out << j.dump() << "\n";
  return 0;
}

}  // namespace ghostball::cli
