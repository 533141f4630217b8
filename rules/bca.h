// The checks the `bca` ruleset adds to FastFiz's 8-ball (docs/rules.md has the full list).
#pragma once

#include "physics/events.h"
#include "physics/table_state.h"
#include "rules/game_state.h"

namespace ghostball::rules::bca {

// Ball in hand (and the break / behind-the-line placements): the cue ball at (x, y) lies on the
// playing surface (R from every cushion line, FastFiz's 1e-11 band) and overlaps no other
// ball in play. `behind_line` additionally requires y >= 1.677 (on or behind the head string).
bool validCuePlacement(const physics::TableState& table, double x, double y, bool behind_line);

// The call is an explicit safety: ball = UNKNOWN_ID (16). A safety never earns another visit.
inline bool isSafetyCall(const GameShot& shot) { return shot.ball == physics::kUnknownBall; }

// A call other than a safety must name a ball in play that the shooter may pocket (any object
// ball but the 8 on an open table; the own group; the 8 once the group is cleared) and a real
// pocket (0–5).
bool validCall(const GameState& state, const GameShot& shot);

// TT_BEHIND_LINE done right: the first object ball hit lies in front of the head string
// (y < 1.677 at the start of the shot), or the cue ball crossed the head string (some event
// up to the first contact has it at y < 1.677) before the contact. False without a contact.
bool headStringRespected(const physics::TableState& placed, const physics::ShotSummary& summary);

}  // namespace ghostball::rules::bca
