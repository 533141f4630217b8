// rules::GameState as structured JSON: the same content as FastFiz's GameState string (spec
// §12), every enumeration as its FastFiz integer, positions at full double precision:
//
//   {"game_type":1,"turn_type":4,"time_left":600.0,"time_left_opp":600.0,
//    "cur_player_started":true,"open_table":true,"solids":true,"fouls":0,"fouls_opp":0,
//    "balls":[{"id":0,"state":1,"x":0.5588,"y":1.6764}, ...]}
//
// All fields are always present. open_table/solids matter for 8-ball, fouls/fouls_opp for
// 9-ball; the others carry whatever the state holds. Balls appear in table (vector) order, which
// matters to the physics. Only positions are carried (as in the string form): velocities and
// spins decode as zero, which is what a pending state has.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "protocol/errors.h"
#include "rules/game_state.h"

namespace ghostball::protocol {

nlohmann::json gameStateToJson(const rules::GameState& state);

// Strict: every field present with its type, no unknown fields; game_type 1|2; turn_type legal
// for the game (the same sets as rules/game_codec.h); at most 16 balls with ids 0..15 and ball
// states 0..13; finite coordinates |x| ≤ kMaxMagnitude; clocks |t| ≤ kMaxSeconds (a timeout can
// leave them negative); fouls 0..1000. `path` prefixes error messages.
Result<rules::GameState> gameStateFromJson(const nlohmann::json& j,
                                           const std::string& path = "state");

}  // namespace ghostball::protocol
