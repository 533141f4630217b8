// kill -9 of a real ghostball-server process mid-match, then a restart on the same database:
// no finished game is lost and the match completes. The agents are in-process Bots that
// reconnect with backoff to the same port.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>

#include <fstream>

#include "cli/child_process.h"
#include "process_support.h"
#include "server-sim/db.h"
#include "server_test_support.h"
#include "tests/support/bot.h"

using namespace server_test;
using namespace ghostball;
using nlohmann::json;

namespace {

namespace process = ghostball::process;
using test_support::freePort;

process::ChildProcess spawnServer(const std::string& db, std::uint16_t port) {
  return process::ChildProcess({GHOSTBALL_SERVER_EXE, "serve", "--db", db, "--port",
                                std::to_string(port), "--log-level", "error", "--fast-kdf"});
}

int runAdmin(const std::vector<std::string>& args) {
  std::string cmd = GHOSTBALL_SERVER_EXE;
  for (const auto& a : args) cmd += " '" + a + "'";
  return process::capture(cmd + " > /dev/null").status;
}

// (game id, winner) of the finished games, straight from the file.
std::vector<std::pair<std::int64_t, std::int64_t>> finishedGames(const std::string& db) {
  server::Db d(db);
  auto s = d.prepare("SELECT id, IFNULL(winner, 0) FROM games WHERE status='finished' ORDER BY id");
  std::vector<std::pair<std::int64_t, std::int64_t>> out;
  while (s.step()) out.emplace_back(s.integer(0), s.integer(1));
  return out;
}

std::string matchStatus(const std::string& db) {
  server::Db d(db);
  auto s = d.prepare("SELECT status FROM matches WHERE id=1");
  return s.step() ? s.text(0) : std::string();
}

}  // namespace

TEST_CASE("server: kill -9 mid-match, restart, the match completes", "[server][kill]") {
  const std::string db = tempDb("kill");
  const int games = 12;
  // New agents: their password (the bots' default) comes with the match, from the environment.
  ::setenv("GB_TEST_BOT_PW", server::BotOptions{}.password.c_str(), 1);
  REQUIRE(runAdmin({"create-match", "--db", db, "--games", std::to_string(games), "--clock", "60",
                    "--seed", "5", "k1", "k2", "--credential", "k1=GB_TEST_BOT_PW", "--credential",
                    "k2=GB_TEST_BOT_PW"}) == 0);
  const auto port = freePort();
  process::ChildProcess server = spawnServer(db, port);
  REQUIRE(server.pid() > 0);

  IoThread io;
  std::vector<std::shared_ptr<server::Bot>> bots;
  for (const char* name : {"k1", "k2"}) {
    server::BotOptions o;
    o.port = std::to_string(port);
    o.name = name;
    o.seed = name[1] == '1' ? 1 : 2;
    bots.push_back(server::Bot::create(io.io.get_executor(), o));
    bots.back()->start();
  }
  // Wait until at least two games are finished, then kill the server without warning.
  const auto until = std::chrono::steady_clock::now() + 120s;
  std::vector<std::pair<std::int64_t, std::int64_t>> before;
  while (std::chrono::steady_clock::now() < until) {
    before = finishedGames(db);
    if (before.size() >= 2) break;
    std::this_thread::sleep_for(20ms);
  }
  REQUIRE(before.size() >= 2);
  REQUIRE(WIFSIGNALED(server.stop(SIGKILL)));
  const auto at_kill = finishedGames(db);
  REQUIRE(at_kill.size() >= before.size());
  if (at_kill.size() < static_cast<std::size_t>(games)) CHECK(matchStatus(db) == "running");

  // Restart on the same file and port: the bots reconnect and the match finishes.
  server = spawnServer(db, port);
  REQUIRE(server.pid() > 0);
  const auto until2 = std::chrono::steady_clock::now() + 180s;
  while (std::chrono::steady_clock::now() < until2 && matchStatus(db) != "finished")
    std::this_thread::sleep_for(50ms);
  CHECK(matchStatus(db) == "finished");
  const auto after = finishedGames(db);
  CHECK(after.size() == static_cast<std::size_t>(games));
  // No finished game lost or changed.
  for (const auto& g : at_kill) CHECK(std::find(after.begin(), after.end(), g) != after.end());
  for (auto& b : bots) b->stop();
  CHECK(WIFEXITED(server.stop(SIGTERM)));
  CHECK(runAdmin({"results", "--db", db}) == 0);
  CHECK(runAdmin({"export-game", "--db", db, std::to_string(after.front().first)}) == 0);
}

// Issue 15's bar: ten kill -9s spread over a 40-game match lose no finished game and change
// none, and the match completes with all 40.
TEST_CASE("server: 10 kill -9s during a 40-game match lose 0 games", "[server][kill]") {
  const std::string db = tempDb("kill10");
  const int games = 40;
  ::setenv("GB_TEST_BOT_PW", server::BotOptions{}.password.c_str(), 1);
  REQUIRE(runAdmin({"create-match", "--db", db, "--games", std::to_string(games), "--clock", "60",
                    "--seed", "11", "q1", "q2", "--credential", "q1=GB_TEST_BOT_PW", "--credential",
                    "q2=GB_TEST_BOT_PW"}) == 0);
  const auto port = freePort();
  process::ChildProcess server = spawnServer(db, port);
  REQUIRE(server.pid() > 0);
  IoThread io;
  std::vector<std::shared_ptr<server::Bot>> bots;
  for (const char* name : {"q1", "q2"}) {
    server::BotOptions o;
    o.port = std::to_string(port);
    o.name = name;
    o.seed = name[1] == '1' ? 3 : 4;
    bots.push_back(server::Bot::create(io.io.get_executor(), o));
    bots.back()->start();
  }
  std::vector<std::pair<std::int64_t, std::int64_t>> seen;  // every finished game ever seen
  int kills = 0;
  for (int k = 0; k < 10; ++k) {
    // Each kill after a few more games (one in every four of the match), mid-game or not.
    const auto want = static_cast<std::size_t>(std::min(games - 1, 3 * (k + 1)));
    const auto until = std::chrono::steady_clock::now() + 60s;
    while (finishedGames(db).size() < want && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(5ms);
    REQUIRE(WIFSIGNALED(server.stop(SIGKILL)));
    ++kills;
    const auto now = finishedGames(db);
    for (const auto& g : seen) CHECK(std::find(now.begin(), now.end(), g) != now.end());
    seen = now;
    server = spawnServer(db, port);
    REQUIRE(server.pid() > 0);
  }
  const auto until = std::chrono::steady_clock::now() + 180s;
  while (std::chrono::steady_clock::now() < until && matchStatus(db) != "finished")
    std::this_thread::sleep_for(20ms);
  CHECK(kills == 10);
  CHECK(matchStatus(db) == "finished");
  const auto after = finishedGames(db);
  CHECK(after.size() == static_cast<std::size_t>(games));
  for (const auto& g : seen) CHECK(std::find(after.begin(), after.end(), g) != after.end());
  for (auto& b : bots) b->stop();
  CHECK(WIFEXITED(server.stop(SIGTERM)));
}
