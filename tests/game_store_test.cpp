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
    "game store: a records file from before the schema version opens, one from a newer "
    "build is refused",
    "[store]") {
  const std::string path = server_test::tempDb("store-old");
  std::int64_t match_id = 0;
  {
    GameStore store(path);
    match_id = recordOpening(store, 1);
  }
  setVersion(path, 0);  // as every file written before the schema had a version
  {
    GameStore store(path);
    CHECK(server::schemaVersion(store.db()) == server::kSchemaVersion);
    CHECK(store.gamesInPlay(match_id).size() == 1);
  }
  setVersion(path, server::kSchemaVersion + 1);
  CHECK_THROWS_WITH(GameStore(path), Catch::Contains("schema version"));
}
