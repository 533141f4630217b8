// End to end over real loopback TCP: `ghostball match` starts a ghostball-server process and two
// ghostball-agent processes, which play a full game; the match must finish with exit status 0,
// a line for the game and the results table; by default jpool plays greedy.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <regex>
#include <string>

#include "process_support.h"

namespace {

using test_support::Run;
using test_support::run;

bool serverBuilt() {
  const std::filesystem::path cli(GHOSTBALL_CLI_BIN);
  return std::filesystem::exists(cli.parent_path().parent_path() / "server-sim" /
                                 "ghostball-server");
}

}  // namespace

TEST_CASE("a full game between two agent processes and a server process", "[agent][e2e]") {
  if (!serverBuilt()) {
    WARN("ghostball-server is not built; skipped");
    return;
  }
  const std::filesystem::path db = std::filesystem::temp_directory_path() /
                                   ("ghostball-e2e-" + std::to_string(::getpid()) + ".db");
  const Run r = run(std::string(GHOSTBALL_CLI_BIN) + " match --games 1 --p1 greedy --p2 random" +
                    " --clock 120 --timeout 120 --db " + db.string());
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(r.output.find("game 1/1: winner p") != std::string::npos);
  CHECK(r.output.find("p1-greedy") != std::string::npos);
  CHECK(r.output.find("records: " + db.string()) != std::string::npos);
  CHECK(std::filesystem::exists(db));
  std::error_code ec;
  std::filesystem::remove(db, ec);
  std::filesystem::remove(db.string() + "-wal", ec);
  std::filesystem::remove(db.string() + "-shm", ec);
  std::filesystem::remove_all(db.string() + ".logs", ec);
}

TEST_CASE("a match against the conceder is won by the other player every game", "[agent][e2e]") {
  if (!serverBuilt()) {
    WARN("ghostball-server is not built; skipped");
    return;
  }
  const Run r = run(std::string(GHOSTBALL_CLI_BIN) +
                    " match --games 2 --p1 greedy --p2 conceder --clock 60 --timeout 120");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(r.output.find("game 1/2: winner p1-greedy") != std::string::npos);
  CHECK(r.output.find("game 2/2: winner p1-greedy") != std::string::npos);
}

TEST_CASE("ghostball match by default plays jpool against greedy and shows how long each thought",
          "[agent][e2e]") {
  if (!serverBuilt()) {
    WARN("ghostball-server is not built; skipped");
    return;
  }
  const Run r = run(std::string(GHOSTBALL_CLI_BIN) + " match --games 1 --timeout 300");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(r.output.find("match 1: p1-jpool vs p2-greedy") != std::string::npos);
  // The thinking table: a row per agent with its decisions, median, max and total; jpool made
  // at least its break.
  CHECK(std::regex_search(r.output, std::regex(R"(agent +decisions +median +max +total)")));
  CHECK(std::regex_search(r.output,
                          std::regex(R"(p1-jpool +[1-9][0-9]* +[0-9.]+ s +[0-9.]+ s +[0-9.]+ s)")));
  CHECK(r.output.find("  game 1: http://127.0.0.1:") != std::string::npos);
}
