// The game store (server-sim/game_store.h) on real SQLite files: what a restart reads back,
// a records file from before the schema had a version, and one from a newer build.
#include <catch2/catch.hpp>

#include "physics/simulator.h"
#include "server-sim/game_store.h"
#include "server-sim/records.h"
#include "server_test_support.h"

using namespace ghostball;
using server::GameInPlay;
using server::GameStore;

namespace {

// A match with its first game recorded and `shots` submissions on the game's first state.
std::int64_t recordOpening(GameStore& store, int shots) {
  server::AgentProvisioning provisioning;
  provisioning.kdf = server::KdfCost::minimal();
  const auto match_id = server::createMatch(
      store.db(), server::matchSpecFromJson(nlohmann::json{{"agents", {"a", "b"}}}), provisioning);
  auto loaded = store.loadMatch(match_id);
  REQUIRE(loaded.has_value());
  const server::NewGame fresh = server::newGame(loaded->setup, 0);
  GameInPlay g;
  g.match_id = match_id;
  g.player[0] = fresh.player[0];
  g.player[1] = fresh.player[1];
  g.state = fresh.state;
  g.id = store.insertGame(match_id, fresh);
  g.state_id = store.insertState(g);
  physics::Simulator sim;
  rules::GameShot concession;
  concession.decision = rules::Decision::kConcede;
  for (int k = 0; k < shots; ++k) {
    const server::SubmitStep step = server::submit(loaded->setup, g, concession, 0, sim);
    store.insertShot(g, g.toMove(), step.record);
  }
  store.markMatchRunning(match_id);
  return match_id;
}

void setVersion(const std::string& path, int version) {
  server::Db db(path);
  std::string pragma = "PRAGMA user_version = ";
  pragma += std::to_string(version);
  db.exec(pragma);
}

// A records file as version 1 (and the unversioned files before it) wrote a match: version 1's
// tables (as game_store.cpp creates them before migrating), with its integer seed.
void writeVersion1Match(const std::string& path, int user_version, std::int64_t seed) {
  server::Db db(path);
  db.exec(R"SQL(
CREATE TABLE IF NOT EXISTS agents(
  id INTEGER PRIMARY KEY, name TEXT NOT NULL, config TEXT NOT NULL DEFAULT '',
  owner TEXT NOT NULL DEFAULT '', pwhash TEXT, created_at REAL NOT NULL, UNIQUE(name, config));
CREATE TABLE IF NOT EXISTS tournaments(
  id INTEGER PRIMARY KEY, name TEXT NOT NULL, games_per_match INTEGER NOT NULL,
  created_at REAL NOT NULL);
CREATE TABLE IF NOT EXISTS matches(
  id INTEGER PRIMARY KEY, tournament_id INTEGER REFERENCES tournaments(id),
  agent1 INTEGER NOT NULL REFERENCES agents(id), agent2 INTEGER NOT NULL REFERENCES agents(id),
  games INTEGER NOT NULL, game_type INTEGER NOT NULL DEFAULT 1, ruleset TEXT NOT NULL,
  noise1 TEXT NOT NULL, noise2 TEXT NOT NULL, clock REAL NOT NULL, mode TEXT NOT NULL,
  seed INTEGER NOT NULL, status TEXT NOT NULL, created_at REAL NOT NULL, finished_at REAL);
CREATE TABLE IF NOT EXISTS games(
  id INTEGER PRIMARY KEY, match_id INTEGER NOT NULL REFERENCES matches(id),
  game_no INTEGER NOT NULL, player1 INTEGER NOT NULL, player2 INTEGER NOT NULL,
  status TEXT NOT NULL, winner INTEGER, end_reason INTEGER, started_at REAL NOT NULL,
  ended_at REAL, UNIQUE(match_id, game_no));
CREATE TABLE IF NOT EXISTS states(
  id INTEGER PRIMARY KEY, game_id INTEGER NOT NULL REFERENCES games(id), seq INTEGER NOT NULL,
  agent_id INTEGER, state_info TEXT NOT NULL, state_json TEXT NOT NULL,
  time_left REAL NOT NULL, time_left_opp REAL NOT NULL, created_at REAL NOT NULL,
  UNIQUE(game_id, seq));
CREATE TABLE IF NOT EXISTS shots(
  id INTEGER PRIMARY KEY, game_id INTEGER NOT NULL REFERENCES games(id),
  state_id INTEGER NOT NULL REFERENCES states(id), agent_id INTEGER NOT NULL,
  a REAL, b REAL, theta REAL, phi REAL, v REAL,
  na REAL, nb REAL, ntheta REAL, nphi REAL, nv REAL,
  cue_x REAL, cue_y REAL, ball INTEGER, pocket INTEGER, decision INTEGER,
  time_spent_client REAL, time_spent REAL, result TEXT NOT NULL, foul INTEGER NOT NULL DEFAULT 0,
  summary TEXT, created_at REAL NOT NULL);
CREATE INDEX IF NOT EXISTS shots_game ON shots(game_id);
CREATE INDEX IF NOT EXISTS states_game ON states(game_id);
CREATE INDEX IF NOT EXISTS games_match ON games(match_id);
INSERT INTO agents(id, name, created_at) VALUES(1, 'a', 0), (2, 'b', 0);
)SQL");
  db.prepare(
        "INSERT INTO matches(agent1, agent2, games, ruleset, noise1, noise2, clock, mode, seed, "
        "status, created_at) VALUES(1, 2, 2, 'fastfiz', '1', '1', 60, 'normal', ?1, "
        "'scheduled', 0)")
      .args(seed)
      .run();
  db.exec("PRAGMA user_version = " + std::to_string(user_version));
}

}  // namespace

TEST_CASE("game store: a game reads back at its last state with its attempts", "[store]") {
  const std::string path = server_test::tempDb("store");
  std::int64_t match_id = 0;
  rules::GameState racked;
  {
    GameStore store(path);
    CHECK(server::schemaVersion(store.db()) == server::kSchemaVersion);
    match_id = recordOpening(store, 2);
    racked = store.gamesInPlay(match_id).at(0).state;
  }
  GameStore reopened(path);
  const auto games = reopened.gamesInPlay(match_id);
  REQUIRE(games.size() == 1);
  CHECK(games[0].state == racked);
  CHECK(games[0].seq == 0);
  CHECK(games[0].attempts == 2);
  CHECK(reopened.matchIds("running") == std::vector<std::int64_t>{match_id});
}

TEST_CASE(
    "game store: records files of version 1 and from before the schema version open, their "
    "seeds become pinned secrets marked legacy, and one from a newer build is refused",
    "[store]") {
  for (const int old_version : {0, 1}) {
    INFO("version " << old_version);
    const std::string path = server_test::tempDb("store-old");
    writeVersion1Match(path, old_version, 5);
    {
      GameStore store(path);
      CHECK(server::schemaVersion(store.db()) == server::kSchemaVersion);
      const auto loaded = store.loadMatch(1);
      REQUIRE(loaded.has_value());
      CHECK(loaded->setup.secret == server::pinnedSecret(5));
      const auto status = store.matchStatus(1);
      REQUIRE(status.has_value());
      CHECK((*status)["seed_origin"] == "legacy");
      CHECK((*status)["seed_pinned"] == true);
      CHECK((*status)["seed_commitment"] == server::commitmentHex(server::pinnedSecret(5)));
      CHECK_FALSE(status->contains("seed"));  // not finished: not shown
      // The match plays on: a game records on the migrated file.
      const auto match_id = recordOpening(store, 1);
      CHECK(store.gamesInPlay(match_id).size() == 1);
    }
    setVersion(path, server::kSchemaVersion + 1);
    CHECK_THROWS_WITH(GameStore(path), Catch::Contains("schema version"));
  }
}
