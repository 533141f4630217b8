// Internals shared by the referees (not part of the rules API).
#pragma once

#include "physics/table_state.h"
#include "rules/game.h"

namespace ghostball::rules::detail {

// Places the cue ball at (x, y), STATIONARY, at rest, without any check (FastFiz's setBall:
// the entry is changed in place, or appended when the table has no cue ball).
void placeCue(physics::TableState& table, double x, double y);

// A finished submission with this result.
inline ShotReport finished(ShotResult r) {
  ShotReport report;
  report.result = r;
  return report;
}
inline ShotReport failed(RulesError e) {
  ShotReport report;
  report.error = e;
  return report;
}
inline ShotReport physicsNeeded() {
  ShotReport report;
  report.needs_physics = true;
  return report;
}

// The ball's state in `table`, or NOTINPLAY when the table does not hold it.
physics::BallState stateOf(const physics::TableState& table, physics::BallId id);

// Every ball of the group (1–7 for solids, 9–15 for stripes) is pocketed in `table`.
bool groupCleared(const physics::TableState& table, bool solids);

inline bool isSolid(physics::BallId id) { return id >= 1 && id <= 7; }
inline bool isStripe(physics::BallId id) { return id >= 9 && id <= 15; }
inline bool inGroup(physics::BallId id, bool solids) { return solids ? isSolid(id) : isStripe(id); }

}  // namespace ghostball::rules::detail
