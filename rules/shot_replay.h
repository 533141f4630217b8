// A recorded shot, simulated again: the physics is deterministic, so the pre-shot state and the
// executed (post-noise) parameters the records hold give back every event of the shot, through
// the same rules::executeShot every submission takes. The viewer and `ghostball render` draw it.
#pragma once

#include <string>

#include "physics/events.h"
#include "physics/replay.h"
#include "physics/table_state.h"
#include "rules/game_state.h"

namespace ghostball::rules {

struct ShotReplay {
  bool simulated = false;  // false: the submission needed no physics, or it failed (see error)
  std::string error;
  physics::TableState start;  // the placed table just before the strike
  physics::EventLog events;   // CUE_STRIKE first
  physics::TableState end;    // after the physics (before any re-spot by the rules)
  physics::ShotSummary summary;
};

// rules::executeShot with the event log and the tables on.
ShotReplay replayShot(const GameState& before, const GameShot& executed, Ruleset ruleset);

// Every ball at `t_s` seconds after the strike (physics::positionsAt on the replay).
inline physics::TableState positionsAt(const ShotReplay& replay, double t_s) {
  return physics::positionsAt(replay.start, replay.events, t_s);
}

}  // namespace ghostball::rules
