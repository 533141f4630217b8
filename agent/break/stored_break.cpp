#include "agent/break/stored_break.h"

#include "physics/constants.h"

namespace ghostball::agent {

namespace {

// Placeholder until the offline search has run: FastFiz's default break (spec, AIBase), not
// measured.
StoredBreak defaultBreak() {
  StoredBreak b;
  b.shot.params = physics::ShotParams{0.0, 0.0, 5.0, 270.0, 6.0};
  b.shot.cue_x = 0.5 * physics::kTableWidth;
  b.shot.cue_y = physics::kHeadStringY;
  b.provenance = "FastFiz default break, not measured";
  return b;
}

}  // namespace

const StoredBreak& storedBreak(rules::GameType type) {
  static const StoredBreak eight = defaultBreak();
  static const StoredBreak nine = defaultBreak();
  return type == rules::GameType::kNineBall ? nine : eight;
}

}  // namespace ghostball::agent
