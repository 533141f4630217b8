// One submission from the server's records, as the viewer and `ghostball render --db` replay it:
// the pre-shot state and the executed (post-noise) shot. Shots are numbered 1, 2, ... in
// submission order within their game, as the viewer shows them.
#pragma once

#include <cstdint>
#include <string>
#include <variant>

#include "rules/game_state.h"
#include "server-sim/db.h"

namespace ghostball::server::viewer {

struct RecordedShot {
  rules::GameState before;   // the recorded state the shot was played on
  rules::GameShot executed;  // the parameters after noise; valid when `ran`
  bool ran = false;          // the submission ran the physics (no concession, decision, ...)
  rules::Ruleset ruleset = rules::Ruleset::kFastFiz;
  std::int64_t agent_id = 0;  // who submitted it
  std::string result;         // as recorded (rules/names.h)
};

// What went wrong: 404 for no such game or shot, 500 for records that do not decode.
struct RecordError {
  int status = 404;
  std::string message;
};

std::variant<RecordedShot, RecordError> loadRecordedShot(Db& db, std::int64_t game_id,
                                                         std::int64_t k);

}  // namespace ghostball::server::viewer
