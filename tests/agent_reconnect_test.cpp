// End to end over real loopback TCP, with a crash in the middle: a ghostball-server process on a
// fixed port, two ghostball-agent processes (greedy vs random) and a match created with
// `ghostball-server create-match`. Once a game has finished the server is killed with SIGKILL
// (the agents are frozen with SIGSTOP around the kill, so that the fast match cannot end first)
// and restarted on the same database and port. The match must then complete — every game
// finished, every game finished before the kill unchanged (`export-game` byte for byte) — and
// it must be the same two agent processes, never restarted, that finish it: they reconnect on
// their own and carry on.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/child_process.h"
#include "process_support.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace std::chrono_literals;
using SteadyClock = std::chrono::steady_clock;

using Proc = ghostball::process::ChildProcess;

// A child process with stdout and stderr appended to files.
Proc spawn(const std::vector<std::string>& args, const fs::path& out, const fs::path& err) {
  ghostball::process::ChildIo io;
  io.stdout_path = out.string();
  io.stderr_path = err.string();
  return Proc(args, io);
}

using test_support::freePort;
using test_support::Run;

// `args` (quoted for the shell): their standard output only.
Run run(const std::vector<std::string>& args) {
  std::string cmd;
  for (const std::string& a : args) cmd += "'" + a + "' ";
  return test_support::capture(cmd + "2>/dev/null");
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

template <class Pred>
bool waitFor(Pred pred, std::chrono::seconds limit, std::chrono::milliseconds step = 20ms) {
  const auto until = SteadyClock::now() + limit;
  while (!pred()) {
    if (SteadyClock::now() > until) return false;
    std::this_thread::sleep_for(step);
  }
  return true;
}

// The agent event lines (key=value) of one stdout, from byte `from` on.
std::vector<std::map<std::string, std::string>> events(const fs::path& out, std::size_t from = 0) {
  const std::string text = slurp(out);
  std::vector<std::map<std::string, std::string>> evs;
  std::istringstream lines(from < text.size() ? text.substr(from) : std::string());
  for (std::string line; std::getline(lines, line);) {
    std::map<std::string, std::string> kv;
    std::istringstream in(line);
    for (std::string tok; in >> tok;) {
      const auto eq = tok.find('=');
      if (eq != std::string::npos) kv[tok.substr(0, eq)] = tok.substr(eq + 1);
    }
    if (kv.count("event")) evs.push_back(std::move(kv));
  }
  return evs;
}

int countEvents(const std::vector<std::map<std::string, std::string>>& evs, const std::string& kind,
                const std::string& status = "") {
  int n = 0;
  for (const auto& e : evs)
    if (e.at("event") == kind &&
        (status.empty() || (e.count("status") && e.at("status") == status)))
      ++n;
  return n;
}

}  // namespace

TEST_CASE("agent processes reconnect after the server is killed -9 and finish the match",
          "[agent][e2e][reconnect]") {
  const std::string server_bin = GHOSTBALL_SERVER_BIN;
  const std::string agent_bin = GHOSTBALL_AGENT_BIN;
  if (!fs::exists(server_bin) || !fs::exists(agent_bin)) {
    WARN("ghostball-server or ghostball-agent is not built; skipped");
    return;
  }
  std::string tmpl = (fs::temp_directory_path() / "ghostball-reconnect-XXXXXX").string();
  REQUIRE(::mkdtemp(tmpl.data()) != nullptr);
  const fs::path dir = tmpl;
  INFO("logs and records in " << dir.string());
  const std::string db = (dir / "match.db").string();
  const fs::path port_file = dir / "server.port";
  // Enough games that the match cannot finish between the first game_ended and the freeze,
  // even on a loaded machine. With 8 games one run failed under load; its failing assertion
  // was not captured, so this is the likeliest cause, not a proven one.
  const int games = 24;

  const std::uint16_t port = freePort();
  REQUIRE(port != 0);
  const std::string port_s = std::to_string(port);
  const std::vector<std::string> server_args = {server_bin,    "serve",
                                                "--db",        db,
                                                "--host",      "127.0.0.1",
                                                "--port",      port_s,
                                                "--port-file", port_file.string(),
                                                "--fast-kdf",  "--log-level",
                                                "info"};

  Proc server, agents[2];  // whatever still runs when the test leaves early is stopped

  // The server is up when it has written its port file (our fixed port).
  const auto startServer = [&] {
    std::error_code ec;
    fs::remove(port_file, ec);
    server = spawn(server_args, dir / "server.out", dir / "server.log");
    REQUIRE(server.pid() > 0);
    REQUIRE(waitFor([&] { return fs::exists(port_file) || !server.running(); }, 15s));
    REQUIRE(server.running());
    std::string bound;
    std::ifstream(port_file) >> bound;
    REQUIRE(bound == port_s);
  };
  startServer();

  const char* players[2] = {"greedy", "random"};
  std::string names[2];
  fs::path outs[2];
  for (int k = 0; k < 2; ++k) {
    names[k] = std::string("rc-") + players[k];
    outs[k] = dir / (names[k] + ".out");
    agents[k] = spawn({agent_bin, "--host", "127.0.0.1", "--port", port_s, "--name", names[k],
                       "--password", "pw-" + names[k], "--player", players[k], "--seed",
                       std::to_string(k + 1), "--log-level", "info"},
                      outs[k], dir / (names[k] + ".log"));
    REQUIRE(agents[k].pid() > 0);
  }
  REQUIRE(waitFor(
      [&] {
        return countEvents(events(outs[0]), "registered") >= 1 &&
               countEvents(events(outs[1]), "registered") >= 1;
      },
      20s));

  // The match, created on the file while the server runs (it picks it up within its poll).
  const Run created = run({server_bin, "create-match", "--db", db, "--games", std::to_string(games),
                           "--clock", "60", "--seed", "11", names[0], names[1]});
  REQUIRE(created.status == 0);
  const std::string match_id = std::to_string(std::atoll(created.output.c_str()));
  REQUIRE(match_id != "0");

  const auto matchResults = [&]() -> json {
    const Run r = run({server_bin, "results", "--db", db, "--match", match_id, "--json"});
    if (r.status != 0) return json();
    const json j = json::parse(r.output, nullptr, false);
    if (j.is_discarded() || !j.contains("matches") || j["matches"].empty()) return json();
    return j["matches"][0];
  };
  // Every game of the file, by id, as `export-game` prints it.
  const auto exportAll = [&] {
    std::map<int, std::string> out;
    for (int id = 1;; ++id) {
      const Run r = run({server_bin, "export-game", "--db", db, std::to_string(id)});
      if (r.status != 0) break;
      out[id] = r.output;
    }
    return out;
  };
  const auto finished = [](const std::string& exported) {
    const json j = json::parse(exported, nullptr, false);
    return !j.is_discarded() && j.value("status", "") == "finished";
  };

  // As soon as an agent reports a finished game, freeze both agents (a game takes only tens of
  // milliseconds, and the match must not run to its end before the kill), kill the server
  // without warning, then let the agents run on against no server (connect failures, backoff).
  const auto gamesEnded = [&] {
    return countEvents(events(outs[0]), "game_ended") + countEvents(events(outs[1]), "game_ended");
  };
  REQUIRE(waitFor([&] { return gamesEnded() >= 1 || !server.running(); }, 60s, 2ms));
  for (auto& a : agents) a.signal(SIGSTOP);
  REQUIRE(server.running());
  const int killed = server.stop(SIGKILL);
  REQUIRE(WIFSIGNALED(killed));
  REQUIRE(WTERMSIG(killed) == SIGKILL);
  std::size_t out_at_kill[2];
  for (int k = 0; k < 2; ++k) out_at_kill[k] = slurp(outs[k]).size();  // frozen: all so far
  for (auto& a : agents) a.signal(SIGCONT);

  // The records as the crash left them.
  const json before = matchResults();
  REQUIRE(before.is_object());
  const auto done_before = before.value("games_done", 0);
  CHECK(done_before >= 1);
  INFO("games finished at the kill: " << done_before);
  REQUIRE(done_before < games);  // something is left to play after the restart
  const std::map<int, std::string> exported_before = exportAll();
  std::map<int, std::string> finished_before;
  for (const auto& [id, text] : exported_before)
    if (finished(text)) finished_before[id] = text;
  CHECK(static_cast<int>(finished_before.size()) == done_before);
  for (auto& a : agents) REQUIRE(a.running());

  // Restart on the same file and port; the agents find it again by themselves.
  startServer();
  REQUIRE(waitFor(
      [&] {
        const json m = matchResults();
        return (m.is_object() && m.value("status", "") == "finished") || !server.running() ||
               !agents[0].running() || !agents[1].running();
      },
      120s, 50ms));
  REQUIRE(server.running());
  // The same two processes, never restarted, are still there.
  REQUIRE(agents[0].running());
  REQUIRE(agents[1].running());

  const json after = matchResults();
  REQUIRE(after.is_object());
  CHECK(after.value("status", "") == "finished");
  CHECK(after.value("games_done", 0) == games);
  CHECK(after.value("games", 0) == games);
  const std::map<int, std::string> exported_after = exportAll();
  CHECK(exported_after.size() == static_cast<std::size_t>(games));
  std::map<std::int64_t, int> shots_after_kill;  // agent id -> shots in games that ended later
  for (const auto& [id, text] : exported_after) {
    INFO("game " << id);
    CHECK(finished(text));
    const auto it = finished_before.find(id);
    if (it != finished_before.end()) {
      // No finished game lost or changed. Its export also shows the match's status and, once the
      // match has finished, the match's revealed secret (issue 15): those belong to the match.
      const auto gameOnly = [](const std::string& t) {
        json j = json::parse(t);
        j.erase("match_status");
        j.erase("seed");
        return j;
      };
      CHECK(gameOnly(text) == gameOnly(it->second));
    } else {
      const json g = json::parse(text);
      for (const json& s : g["shots"]) ++shots_after_kill[s["agent_id"].get<std::int64_t>()];
    }
  }
  for (const auto& [id, text] : finished_before) CHECK(exported_after.count(id) == 1);

  // Both agents lost the connection at the kill, connected again and played on: the games that
  // ended after the restart have shots of both, and each process reported, after the kill, a
  // disconnection, then a connection, then accepted shots and game ends.
  CHECK(shots_after_kill.size() == 2);
  for (int k = 0; k < 2; ++k) {
    INFO(names[k] << " after the kill:\n" << slurp(outs[k]).substr(out_at_kill[k]));
    const auto evs = events(outs[k], out_at_kill[k]);
    std::size_t i = 0;
    while (i < evs.size() && evs[i].at("event") != "disconnected") ++i;
    while (i < evs.size() && evs[i].at("event") != "connected") ++i;
    REQUIRE(i < evs.size());
    const std::vector<std::map<std::string, std::string>> later(
        evs.begin() + static_cast<std::ptrdiff_t>(i), evs.end());
    CHECK(countEvents(later, "submitted", "accepted") >= 1);
    CHECK(countEvents(later, "game_ended") >= 1);
    CHECK(countEvents(evs, "fatal") == 0);
  }

  // A clean stop of everything.
  for (auto& a : agents) {
    const int st = a.stop(SIGTERM);
    CHECK(WIFEXITED(st));
    CHECK(WEXITSTATUS(st) == 0);
  }
  const int st = server.stop(SIGTERM);
  CHECK(WIFEXITED(st));
  CHECK(WEXITSTATUS(st) == 0);

  std::error_code ec;
  fs::remove_all(dir, ec);  // kept when a REQUIRE failed, for its logs
}
