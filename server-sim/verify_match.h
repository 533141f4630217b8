// verify-match (issue 15): a finished match checked against its own records by anyone holding
// the file. The revealed secret must hash to the commitment published at creation; every game's
// rack, every noise draw and every shot is then re-derived and re-simulated from the recorded
// states with the match engine — the very submit() the server ran — and must agree bit for bit
// with what was recorded: executed parameters, result, foul, physics summary, next state, and
// how and by whom each game ended.
#pragma once

#include <cstdint>
#include <string>

#include "server-sim/game_store.h"

namespace ghostball::server {

struct VerifyReport {
  enum class Outcome { kAgree, kMismatch, kRefused };
  Outcome outcome = Outcome::kRefused;
  std::string message;  // the first difference, or why the match cannot be verified
  int games = 0;        // games checked
  int shots = 0;        // submissions re-simulated
  int states = 0;       // recorded states compared
  int draws = 0;        // noise draws re-derived (shots whose state required one)
};

// Refused: no such match, not finished (its secret is not revealed), or a legacy match (its
// draws predate the secret, schema version 1).
VerifyReport verifyMatch(GameStore& store, std::int64_t match_id);

}  // namespace ghostball::server
