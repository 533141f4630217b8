#include "server-sim/viewer/recorded_shot.h"

#include <nlohmann/json.hpp>

#include "protocol/state_json.h"
#include "rules/names.h"

namespace ghostball::server::viewer {

std::variant<RecordedShot, RecordError> loadRecordedShot(Db& db, std::int64_t game_id,
                                                         std::int64_t k) {
  auto g =
      db.prepare("SELECT m.ruleset FROM games g JOIN matches m ON m.id=g.match_id WHERE g.id=?1");
  g.args(game_id);
  if (!g.step()) return RecordError{404, "no game " + std::to_string(game_id)};
  RecordedShot r;
  r.ruleset = rules::rulesetFromName(g.text(0)).value_or(rules::Ruleset::kFastFiz);
  if (k < 1) return RecordError{404, "shots are numbered from 1"};
  auto h = db.prepare(
      "SELECT st.state_json, s.na, s.nb, s.ntheta, s.nphi, s.nv, s.cue_x, s.cue_y, s.ball, "
      "s.pocket, s.decision, s.time_spent FROM shots s JOIN states st ON st.id=s.state_id "
      "WHERE s.game_id=?1 ORDER BY s.id LIMIT 1 OFFSET ?2");
  h.args(game_id, k - 1);
  if (!h.step()) {
    return RecordError{404,
                       "game " + std::to_string(game_id) + " has no shot " + std::to_string(k)};
  }
  nlohmann::json state_json = nlohmann::json::parse(h.text(0), nullptr, false);
  auto state = protocol::gameStateFromJson(state_json);
  if (!state)
    return RecordError{500, "the recorded state of shot " + std::to_string(k) +
                                " does not decode: " + state.error().message};
  r.before = state.value();
  r.ran = !h.isNull(1);
  if (r.ran) {
    r.executed.params = {h.real(1), h.real(2), h.real(3), h.real(4), h.real(5)};
    r.executed.cue_x = h.real(6);
    r.executed.cue_y = h.real(7);
    r.executed.ball = static_cast<physics::BallId>(h.integer(8));
    r.executed.pocket = static_cast<physics::Pocket>(h.integer(9));
    r.executed.decision = static_cast<rules::Decision>(h.integer(10));
    r.executed.time_spent = h.real(11);
  }
  return r;
}

}  // namespace ghostball::server::viewer
