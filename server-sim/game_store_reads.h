// The game store's read side: every query of the records that the viewer, `ghostball render`,
// the administration (results, export-game), verify-match and the agent registry make, each
// returning rows as plain structs. The columns are given back as recorded (names, JSON texts);
// what they mean is the caller's business. The write side, the schema and the reads the server
// makes into match-engine types are game_store.h.
//
// In ghostball_records, beside the SQLite layer and below the server, so a tool that reads a
// records file (render) needs no server. Every function expects the caller to serialise access
// to the Db.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "physics/shot_params.h"
#include "rules/game_state.h"
#include "server-sim/db.h"

namespace ghostball::server {

struct MatchRow {
  std::int64_t id = 0;
  std::optional<std::int64_t> tournament_id;
  std::int64_t agent1 = 0, agent2 = 0;
  std::string agent1_name, agent2_name;
  std::int64_t games = 0;
  std::int64_t game_type = 1;  // rules::GameType as recorded (gameColumnName, records.h)
  std::string ruleset, noise1, noise2;
  double clock = 0.0;
  std::string mode;
  std::string status;                                // scheduled | running | finished
  std::string secret, seed_commitment, seed_origin;  // see putSeedFields (records.h)
  std::int64_t games_done = 0;                       // finished games
};

struct GameRow {
  std::int64_t id = 0, match_id = 0, game_no = 0;
  std::int64_t player1 = 0, player2 = 0;  // player1 breaks
  std::string player1_name, player2_name;
  std::string status;  // playing | finished
  std::optional<std::int64_t> winner;
  std::optional<std::string> winner_name;
  std::optional<std::int64_t> end_reason;  // rules::EndReason as recorded
  double started_at = 0.0;
  std::optional<double> ended_at;
  std::int64_t submissions = 0;  // shots recorded in the game
};

struct StateRow {
  std::int64_t id = 0;
  std::int64_t seq = 0;
  std::optional<std::int64_t> to_move;  // none when terminal
  std::string state_info;               // rules/game_codec.h's text
  std::string state_json;               // protocol/state_json.h's JSON, as text
  double time_left = 0.0, time_left_opp = 0.0;
  double created_at = 0.0;
};

// One submission as insertShot (game_store.h) wrote it.
struct ShotRow {
  std::int64_t id = 0;
  std::int64_t state_id = 0;
  std::int64_t state_seq = 0;  // the seq of the state it was made on
  std::int64_t agent_id = 0;
  rules::GameShot intended;                     // as submitted, with the client's time_spent
  std::optional<physics::ShotParams> executed;  // after noise; none when no physics ran
  double time_spent = 0.0;                      // the server's, charged
  std::string result;                           // rules/names.h's spelling
  bool foul = false;
  std::optional<std::string> summary;  // shotSummaryJson's JSON, as text
  double created_at = 0.0;
};

struct AgentRow {
  std::int64_t id = 0;
  std::string name, config, owner;
};

// Matches by id, filtered by match and tournament when given.
std::vector<MatchRow> readMatches(Db& db, std::optional<std::int64_t> match_id = std::nullopt,
                                  std::optional<std::int64_t> tournament_id = std::nullopt);
std::optional<MatchRow> readMatch(Db& db, std::int64_t match_id);
// Games by match and number: one match's, or every match's.
std::vector<GameRow> readGames(Db& db, std::optional<std::int64_t> match_id = std::nullopt);
std::optional<GameRow> readGame(Db& db, std::int64_t game_id);
std::vector<StateRow> readStates(Db& db, std::int64_t game_id);  // by seq
std::optional<StateRow> readState(Db& db, std::int64_t state_id);
std::vector<ShotRow> readShots(Db& db, std::int64_t game_id);  // in submission order

std::vector<AgentRow> readAgents(Db& db);  // by id
std::optional<AgentRow> readAgent(Db& db, std::int64_t agent_id);
bool agentExists(Db& db, std::int64_t agent_id);
std::optional<std::int64_t> findAgent(Db& db, const std::string& name,
                                      const std::string& config = "");

// What results() sums per match, counted in SQL rather than by reading every shot.
struct FinishedGameRow {
  std::int64_t player1 = 0, player2 = 0;
  std::optional<std::int64_t> winner;
  std::int64_t player2_shots = 0;  // shots that ran (ok, ok_lost_turn) by the player not breaking
};
std::vector<FinishedGameRow> finishedGames(Db& db, std::int64_t match_id);
struct AgentShotTotals {
  std::int64_t agent_id = 0;
  std::int64_t shots = 0, fouls = 0;  // of the shots that ran
  double think_s = 0.0;               // the server's time_spent summed
};
std::vector<AgentShotTotals> shotTotals(Db& db, std::int64_t match_id);

}  // namespace ghostball::server
