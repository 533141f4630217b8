// ghostball-server: the reference server (serve) and its administration on the database file
// (create-match, create-tournament, results, export-game). A running server picks up matches
// created by the admin subcommands within its poll interval.
#include <sys/resource.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "server-sim/game_store.h"
#include "server-sim/http/http_server.h"
#include "server-sim/records.h"
#include "server-sim/server.h"
#include "server-sim/viewer/viewer_api.h"
#include "server-sim/xmlrpc/api_pl_route.h"
#include "server-sim/xmlrpc/server_backend.h"

using namespace ghostball;
using namespace ghostball::server;
using nlohmann::json;

namespace {

struct MatchArgs {
  int games = 2;
  std::string ruleset = "fastfiz";
  std::string noise = "2 0.5 0.5 0.1 0.125 0.075";
  std::string noise2;
  double clock = 600.0;
  std::string mode = "normal";
  std::uint64_t seed = 1;
};

void addMatchOptions(CLI::App* app, MatchArgs& m) {
  app->add_option("--games", m.games, "games per match")->check(CLI::Range(1, 100000));
  app->add_option("--ruleset", m.ruleset, "fastfiz | bca")
      ->check(CLI::IsMember({"fastfiz", "bca"}));
  app->add_option("--noise", m.noise,
                  "FastFiz noise string for both players (\"1\": none, \"2 a b theta phi v\")");
  app->add_option("--noise2", m.noise2, "the second agent's noise (default: --noise)");
  app->add_option("--clock", m.clock, "seconds per player per game (0: no limit)")
      ->check(CLI::Range(0.0, 1e6));
  app->add_option("--mode", m.mode, "normal | win_off_break")
      ->check(CLI::IsMember({"normal", "win_off_break"}));
  app->add_option("--seed", m.seed, "the match's seed (racks and noise)");
}

json matchJson(const MatchArgs& m) {
  json j{{"games", m.games}, {"ruleset", m.ruleset}, {"noise", m.noise},
         {"clock", m.clock}, {"mode", m.mode},       {"seed", m.seed}};
  if (!m.noise2.empty()) j["noise2"] = m.noise2;
  return j;
}

// Atomically (write, then rename), so a reader never sees a partial number.
void writePortFile(const std::string& path, unsigned port) {
  if (path.empty()) return;
  const std::string tmp = path + ".tmp";
  std::ofstream(tmp) << port << "\n";
  std::rename(tmp.c_str(), path.c_str());
}

// The HTTP routes of `serve`.
void mountRoutes(http::HttpServer& web, const std::string& db_path) {
  web.route("/api/health",
            [](const http::Request&) { return http::Response::json(R"({"ok":true})"); });
  viewer::mountViewer(web, db_path);
}

// The soft RLIMIT_NOFILE raised to the hard limit; returns the limit now in force. Every
// connection is a descriptor: with the default soft limit (often 1024) an idle-socket flood
// reaches it long before any cap would.
std::size_t raiseFdLimit() {
  rlimit r{};
  if (::getrlimit(RLIMIT_NOFILE, &r) != 0) return 1024;
  if (r.rlim_cur < r.rlim_max) {
    rlimit want = r;
    want.rlim_cur = r.rlim_max;
    if (::setrlimit(RLIMIT_NOFILE, &want) == 0) r = want;
  }
  return r.rlim_cur == RLIM_INFINITY ? std::size_t{1} << 20 : static_cast<std::size_t>(r.rlim_cur);
}

// Keeps both listeners' total caps below the descriptor limit, with room for the database,
// the threads and refusals, so the caps (not EMFILE) decide who is turned away.
void fitCapsToFds(std::size_t fds, std::size_t& json_total, std::size_t& http_total) {
  const std::size_t reserve = std::min<std::size_t>(128, fds / 4);
  const std::size_t budget = fds - reserve;
  if (json_total + http_total <= budget) return;
  http_total = std::max<std::size_t>(1, std::min(http_total, budget / 4));
  json_total = std::max<std::size_t>(1, budget - http_total);
  spdlog::warn("descriptor limit {}: connection caps lowered to {} (JSON) and {} (HTTP)", fds,
               json_total, http_total);
}

std::atomic<int> g_signal{0};
void onSignal(int s) {
  g_signal.store(s);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ghostball-server: the reference 8-ball tournament server"};
  app.require_subcommand(1);
  std::string db = "ghostball.db";
  std::string log_level = "info";

  auto* serve = app.add_subcommand("serve", "run the server");
  std::string host = "127.0.0.1";
  int port = 4590;
  int workers = 2;
  std::string port_file;
  bool fast_kdf = false;
  // HTTP (the viewer, the XML-RPC API): off unless --http-port is given; 0 picks a free port.
  int http_port = -1;
  std::string http_address = "127.0.0.1";
  std::string http_port_file;
  serve->add_option("--db", db, "SQLite database file (created if missing)");
  serve->add_option("--host", host, "address to listen on");
  serve->add_option("--port", port, "port (0: any free port)")->check(CLI::Range(0, 65535));
  serve->add_option("--workers", workers, "simulation and database threads")
      ->check(CLI::Range(1, 256));
  serve->add_option("--port-file", port_file, "write the bound port to this file");
  serve
      ->add_option("--http-port", http_port,
                   "HTTP port for the viewer and APIs (0: any free port; default: no HTTP)")
      ->check(CLI::Range(0, 65535));
  serve->add_option("--http-address", http_address, "address the HTTP port listens on");
  serve->add_option("--http-port-file", http_port_file, "write the bound HTTP port to this file");
  serve->add_option("--log-level", log_level, "trace|debug|info|warn|error|off");
  bool no_admin = false;
  serve->add_flag("--no-admin", no_admin,
                  "refuse admin requests on the agent port (use the subcommands on the file)");
  std::size_t max_conns = ServerOptions{}.connections.total;
  std::size_t max_conns_per_address = ServerOptions{}.connections.per_address;
  std::size_t http_max_conns = http::HttpOptions{}.max_connections;
  std::size_t http_max_conns_per_address = http::HttpOptions{}.max_connections_per_address;
  serve->add_option("--max-connections", max_conns, "JSON port: connections in all")
      ->check(CLI::Range(1, 1 << 20));
  serve
      ->add_option("--max-connections-per-address", max_conns_per_address,
                   "JSON port: connections from one address")
      ->check(CLI::Range(1, 1 << 20));
  serve->add_option("--http-max-connections", http_max_conns, "HTTP: connections in all")
      ->check(CLI::Range(1, 1 << 20));
  serve
      ->add_option("--http-max-connections-per-address", http_max_conns_per_address,
                   "HTTP: connections from one address")
      ->check(CLI::Range(1, 1 << 20));
  serve->add_flag("--fast-kdf", fast_kdf,
                  "hash passwords at libsodium's minimal cost (tests and benchmarks only)");

  auto* cm = app.add_subcommand("create-match", "schedule a match between two agents");
  std::string a1, a2;
  MatchArgs margs;
  cm->add_option("--db", db, "SQLite database file");
  cm->add_option("agent1", a1, "first agent's name (breaks game 1)")->required();
  cm->add_option("agent2", a2, "second agent's name")->required();
  addMatchOptions(cm, margs);

  auto* ct = app.add_subcommand("create-tournament", "schedule a round robin");
  std::vector<std::string> agents;
  std::string tname = "tournament";
  MatchArgs targs;
  ct->add_option("--db", db, "SQLite database file");
  ct->add_option("--name", tname, "tournament name");
  ct->add_option("agents", agents, "agent names")->required()->expected(2, 1000);
  addMatchOptions(ct, targs);

  auto* rs = app.add_subcommand("results", "print a results table");
  std::int64_t match_id = 0, tournament_id = 0;
  bool as_json = false;
  rs->add_option("--db", db, "SQLite database file");
  rs->add_option("--match", match_id, "only this match");
  rs->add_option("--tournament", tournament_id, "only this tournament");
  rs->add_flag("--json", as_json, "print JSON instead of a table");

  auto* eg = app.add_subcommand("export-game", "print a game as JSON");
  std::int64_t game_id = 0;
  std::string out_file;
  eg->add_option("--db", db, "SQLite database file");
  eg->add_option("game_id", game_id, "the game")->required();
  eg->add_option("-o,--output", out_file, "write to this file instead of stdout");

  CLI11_PARSE(app, argc, argv);

  auto logger = spdlog::stderr_color_mt("ghostball-server");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(log_level));

  try {
    if (serve->parsed()) {
      ServerOptions o;
      o.db_path = db;
      o.host = host;
      o.port = static_cast<std::uint16_t>(port);
      o.workers = workers;
      if (fast_kdf) o.kdf = KdfCost::minimal();
      o.allow_admin = !no_admin;
      fitCapsToFds(raiseFdLimit(), max_conns, http_max_conns);
      o.connections.total = max_conns;
      o.connections.per_address = max_conns_per_address;
      Server server(o);
      if (auto e = server.start()) {
        std::fprintf(stderr, "ghostball-server: %s\n", protocol::describe(*e).c_str());
        return 1;
      }
      // FastFiz's XML-RPC agent API at /api.pl, over the same server core as the JSON protocol.
      std::optional<xmlrpc::ServerBackend> xmlrpc_backend;
      std::optional<xmlrpc::XmlRpcApi> xmlrpc_api;
      std::optional<http::HttpServer> web;
      if (http_port >= 0) {
        http::HttpOptions ho;
        ho.address = http_address;
        ho.port = static_cast<std::uint16_t>(http_port);
        ho.max_connections = http_max_conns;
        ho.max_connections_per_address = http_max_conns_per_address;
        web.emplace(ho);
        mountRoutes(*web, db);
        xmlrpc_backend.emplace(server);
        xmlrpc_api.emplace(*xmlrpc_backend);
        web->route(xmlrpc::kApiPath, xmlrpc::apiPlHandler(*xmlrpc_api));
        if (auto e = web->start()) {
          std::fprintf(stderr, "ghostball-server: %s\n", e->c_str());
          return 1;
        }
        writePortFile(http_port_file, web->port());
      }
      writePortFile(port_file, server.port());
      std::printf("ghostball-server listening on %s:%u\n", host.c_str(), server.port());
      if (web) {
        std::printf("ghostball-server viewer at http://%s:%u/\n", http_address.c_str(),
                    web->port());
      }
      std::fflush(stdout);
      std::signal(SIGINT, onSignal);
      std::signal(SIGTERM, onSignal);
      while (g_signal.load() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (web) web->stop();
      server.stop();
      return 0;
    }
    Db database(db);
    migrateSchema(database);
    if (cm->parsed()) {
      json j = matchJson(margs);
      j["agents"] = json::array({a1, a2});
      std::printf("%lld\n", static_cast<long long>(createMatch(database, matchSpecFromJson(j))));
    } else if (ct->parsed()) {
      json j = matchJson(targs);
      j["agents"] = json::array({"_a", "_b"});
      std::printf("%lld\n", static_cast<long long>(
                                createTournament(database, tname, agents, matchSpecFromJson(j))));
    } else if (rs->parsed()) {
      auto r = results(database, match_id ? std::optional(match_id) : std::nullopt,
                       tournament_id ? std::optional(tournament_id) : std::nullopt);
      if (as_json)
        std::printf("%s\n", r.dump(2).c_str());
      else {
        std::printf("%s", formatResultsTable(r).c_str());
        for (const auto& m : r["matches"])
          std::printf("match %lld: %s vs %s, %lld/%lld games, %s\n",
                      static_cast<long long>(m["match_id"].get<std::int64_t>()),
                      m["agent1"].get<std::string>().c_str(),
                      m["agent2"].get<std::string>().c_str(),
                      static_cast<long long>(m["games_done"].get<std::int64_t>()),
                      static_cast<long long>(m["games"].get<std::int64_t>()),
                      m["status"].get<std::string>().c_str());
      }
    } else if (eg->parsed()) {
      auto g = exportGame(database, game_id);
      if (!g) {
        std::fprintf(stderr, "ghostball-server: no game %lld\n", static_cast<long long>(game_id));
        return 1;
      }
      if (out_file.empty())
        std::printf("%s\n", g->dump(1).c_str());
      else
        std::ofstream(out_file) << g->dump(1) << "\n";
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ghostball-server: %s\n", e.what());
    return 1;
  }
  return 0;
}
