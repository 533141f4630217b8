#include "rules/shot_replay.h"

#include "physics/rng.h"
#include "physics/simulator.h"
#include "rules/game.h"
#include "rules/names.h"

namespace ghostball::rules {

ShotReplay replayShot(const GameState& before, const GameShot& executed, Ruleset ruleset) {
  ShotReplay r;
  GameState after = before;
  // The generator feeds re-racks and re-spots, which change nothing before or during the physics.
  physics::Rng rng(0);
  physics::Simulator sim;
  ShotTables tables;
  ExecuteOptions options;
  options.ruleset = ruleset;
  options.log = &r.events;
  options.tables = &tables;
  const ShotReport report = executeShot(after, executed, sim, rng, options);
  r.start = tables.placed;
  r.end = tables.post_physics;
  if (!report.physics_executed) {
    r.error = std::string("the rules ran no physics (result ") +
              std::string(shotResultName(report.result)) +
              "; bad_params: the parameters or the cue placement are not allowed)";
    return r;
  }
  if (!report.simulated()) {
    r.error = "the simulator failed: " + std::string(physics::shotErrorName(report.physics_error));
    return r;
  }
  r.summary = report.summary;
  r.simulated = true;
  return r;
}

}  // namespace ghostball::rules
