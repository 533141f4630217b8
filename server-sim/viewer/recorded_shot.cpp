#include "server-sim/viewer/recorded_shot.h"

#include <nlohmann/json.hpp>

#include "protocol/state_json.h"
#include "rules/names.h"
#include "server-sim/game_store_reads.h"

namespace ghostball::server::viewer {

std::variant<RecordedShot, RecordError> loadRecordedShot(Db& db, std::int64_t game_id,
                                                         std::int64_t k) {
  const auto game = readGame(db, game_id);
  const auto match = game ? readMatch(db, game->match_id) : std::nullopt;
  if (!match) return RecordError{404, "no game " + std::to_string(game_id)};
  RecordedShot r;
  r.ruleset = rules::rulesetFromName(match->ruleset).value_or(rules::Ruleset::kFastFiz);
  if (k < 1) return RecordError{404, "shots are numbered from 1"};
  const std::vector<ShotRow> shots = readShots(db, game_id);
  const auto before = k <= static_cast<std::int64_t>(shots.size())
                          ? readState(db, shots[std::size_t(k - 1)].state_id)
                          : std::nullopt;
  if (!before) {
    return RecordError{404,
                       "game " + std::to_string(game_id) + " has no shot " + std::to_string(k)};
  }
  const ShotRow& shot = shots[std::size_t(k - 1)];
  r.agent_id = shot.agent_id;
  r.result = shot.result;
  nlohmann::json state_json = nlohmann::json::parse(before->state_json, nullptr, false);
  auto state = protocol::gameStateFromJson(state_json);
  if (!state)
    return RecordError{500, "the recorded state of shot " + std::to_string(k) +
                                " does not decode: " + state.error().message};
  r.before = state.value();
  r.ran = shot.executed.has_value();
  if (r.ran) {
    r.executed = shot.intended;
    r.executed.params = *shot.executed;
    r.executed.time_spent = shot.time_spent;
  }
  return r;
}

}  // namespace ghostball::server::viewer
