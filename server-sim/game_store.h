// The game store: every SQL statement on the records and the schema they live in. This header is
// the write side and the server's reads (into match-engine types); game_store_reads.h is every
// other read, as plain rows (the viewer, render, results, export-game, verify-match). The schema
// carries a version (SQLite's user_version) and the migrations from each older version, so a
// records file written by an older build opens, and one from a newer build is refused rather than
// misread.
//
// Not thread-safe: the server calls it with its mutex held. Writes go into the caller's
// transaction (transaction()), so a game's transition commits or rolls back as one.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server-sim/db.h"
#include "server-sim/match_engine.h"
#include "server-sim/match_secret.h"

namespace ghostball::server {

// 1: issues 4 to 8. 2: a match's integer seed replaced by its secret, commitment and pinned flag
// (issue 15, match_secret.h).
inline constexpr int kSchemaVersion = 2;

// Brings `db` to kSchemaVersion: creates the tables in a new file, runs the migrations of an
// older one. Throws DbError for a file of a newer version.
void migrateSchema(Db& db);
int schemaVersion(Db& db);

struct StoredMatch {
  MatchSetup setup;
  std::string status;  // scheduled | running | finished
  int games_done = 0;  // finished games
};

struct AgentLogin {
  std::int64_t id = 0;
  std::optional<std::string> pwhash;  // nullopt: a password-less agent of an older build
};

// The recorded summary of a shot's physics, as insertShot writes it (verify_match.h compares).
nlohmann::json shotSummaryJson(const physics::ShotSummary& s);

struct MatchSpec;  // records.h

class GameStore {
 public:
  explicit GameStore(const std::string& path);  // opens and migrates

  Db& db() { return *db_; }
  Db::Tx transaction() { return Db::Tx(*db_); }

  // Matches
  std::vector<std::int64_t> matchIds(std::string_view status);
  std::optional<StoredMatch> loadMatch(std::int64_t match_id);
  void markMatchRunning(std::int64_t match_id);
  void markMatchFinished(std::int64_t match_id);
  // The match's unfinished games at their last recorded state, with the submissions recorded on
  // that state as attempts (a resubmission after a restart draws fresh noise).
  std::vector<GameInPlay> gamesInPlay(std::int64_t match_id);

  // Games
  std::int64_t insertGame(std::int64_t match_id, const NewGame& game);
  std::int64_t insertState(const GameInPlay& game);  // game.state as game.seq; returns its id
  void finishGame(std::int64_t game_id, const GameOver& over);
  void insertShot(const GameInPlay& game, std::int64_t agent_id, const ShotRecord& shot);
  // (player1, player2) of any game, finished or not.
  std::optional<std::pair<std::int64_t, std::int64_t>> gamePlayers(std::int64_t game_id);

  // Agents
  std::optional<AgentLogin> agentLogin(const std::string& name, const std::string& config);
  std::optional<std::pair<std::string, std::string>> agentIdentity(std::int64_t agent_id);
  void insertAgentIfNew(const std::string& name, const std::string& config,
                        const std::string& owner, const std::string& pwhash);

  // Administration reads: {match_id, status, games, games_done, game_list, seed_commitment,
  // seed_pinned, seed (only when finished)}, or nullopt.
  std::optional<nlohmann::json> matchStatus(std::int64_t match_id);
  nlohmann::json listAgents();

 private:
  std::unique_ptr<Db> db_;
};

// The writes of the administration that works on the file alone (records.h, agent_registry.h),
// into the caller's transaction. Each returns the new row's id.
std::int64_t insertMatchRow(Db& db, const MatchSpec& spec, std::int64_t agent1, std::int64_t agent2,
                            const MatchSecret& secret);
std::int64_t insertTournamentRow(Db& db, const std::string& name, int games_per_match);
std::int64_t insertAgent(Db& db, const std::string& name, const std::string& config,
                         const std::string& pwhash);
void setAgentPwhash(Db& db, std::int64_t agent_id, const std::string& pwhash);

}  // namespace ghostball::server
