// ghostball-server: the reference server (serve) and its administration on the database file
// (create-match, create-tournament, results, export-game, verify-match). A running server picks
// up matches created by the admin subcommands within its poll interval.
#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "protocol/admin_token.h"
#include "protocol/display_text.h"
#include "server-sim/agent_registry.h"
#include "server-sim/credentials.h"
#include "server-sim/game_store.h"
#include "server-sim/http/http_server.h"
#include "server-sim/records.h"
#include "server-sim/server.h"
#include "server-sim/verify_match.h"
#include "server-sim/viewer/viewer_api.h"
#include "server-sim/xmlrpc/api_pl_route.h"
#include "server-sim/xmlrpc/server_backend.h"

using namespace ghostball;
using namespace ghostball::server;
using nlohmann::json;

namespace {

struct MatchArgs {
  int games = 2;
  std::string game = "eight";
  std::string ruleset = "fastfiz";
  std::string noise = "2 0.5 0.5 0.1 0.125 0.075";
  std::string noise2;
  double clock = 600.0;
  std::string mode = "normal";
  std::uint64_t seed = 0;
  CLI::Option* seed_option = nullptr;  // given: the seed is pinned
};

void addMatchOptions(CLI::App* app, MatchArgs& m) {
  app->add_option("--games", m.games, "games per match")->check(CLI::Range(1, 100000));
  app->add_option("--game", m.game, "eight | nine (8-ball or 9-ball)")
      ->check(CLI::IsMember({"eight", "nine"}));
  app->add_option("--ruleset", m.ruleset, "fastfiz | bca (bca: 8-ball only)")
      ->check(CLI::IsMember({"fastfiz", "bca"}));
  app->add_option("--noise", m.noise,
                  "FastFiz noise string for both players (\"1\": none, \"2 a b theta phi v\")");
  app->add_option("--noise2", m.noise2, "the second agent's noise (default: --noise)");
  app->add_option("--clock", m.clock, "seconds per player per game (0: no limit)")
      ->check(CLI::Range(0.0, 1e6));
  app->add_option("--mode", m.mode, "normal | win_off_break")
      ->check(CLI::IsMember({"normal", "win_off_break"}));
  m.seed_option = app->add_option(
      "--seed", m.seed,
      "pin the match's racks and noise to this seed, for tests (recorded as pinned: not "
      "secret); default: a secret from the OS CSPRNG, revealed when the match ends");
}

json matchJson(const MatchArgs& m) {
  json j{{"games", m.games}, {"game", m.game},   {"ruleset", m.ruleset},
         {"noise", m.noise}, {"clock", m.clock}, {"mode", m.mode}};
  if (m.seed_option != nullptr && m.seed_option->count() > 0) j["seed"] = m.seed;
  if (!m.noise2.empty()) j["noise2"] = m.noise2;
  return j;
}

// A password from the environment variable `var` (never from argv, which `ps` shows).
std::string passwordFromEnv(const std::string& var, const std::string& option) {
  const char* value = std::getenv(var.c_str());
  if (value == nullptr || *value == '\0')
    throw std::invalid_argument(option + ": environment variable " + var + " is not set");
  return value;
}

// --credential REF=VAR: the password of agent REF, if the command creates it, from the
// environment variable VAR (a password on the command line would show in `ps`).
std::map<std::string, std::string> credentialsFromEnv(const std::vector<std::string>& specs) {
  std::map<std::string, std::string> out;
  for (const auto& spec : specs) {
    const auto eq = spec.rfind('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
      throw std::invalid_argument("--credential " + spec + ": expected NAME[:CONFIG]=ENVVAR");
    const AgentRef ref = parseAgentRef(spec.substr(0, eq));
    if (ref.id) throw std::invalid_argument("--credential: name an agent, not an id");
    out[ref.text()] = passwordFromEnv(spec.substr(eq + 1), "--credential");
  }
  return out;
}

// The agents a command created: on stderr (a generated password is shown this once) and, with
// --credentials-out, as JSON in a 0600 file.
void reportNewAgents(const AgentProvisioning& p, const std::string& out_file) {
  json all = json::array();
  for (const auto& c : p.created) {
    all.push_back(toJson(c));
    const std::string who =
        protocol::escapeForDisplay(AgentRef{std::nullopt, c.name, c.config}.text());
    if (c.generated)
      std::fprintf(stderr, "new agent %lld %s: password %s (shown once)\n",
                   static_cast<long long>(c.agent_id), who.c_str(), c.password.c_str());
    else
      std::fprintf(stderr, "new agent %lld %s: the password given with --credential\n",
                   static_cast<long long>(c.agent_id), who.c_str());
  }
  if (out_file.empty()) return;
  const int fd = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) throw std::runtime_error("--credentials-out " + out_file + ": cannot create");
  const std::string text = all.dump(1) + "\n";
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  ::close(fd);
  if (!ok) throw std::runtime_error("--credentials-out " + out_file + ": write failed");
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
  CLI::App app{"ghostball-server: the reference 8- and 9-ball tournament server"};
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
  std::string admin_token_file;
  serve->add_option("--admin-token-file", admin_token_file,
                    "the admin token (created 0600 if missing; default: <db>.admin-token); an "
                    "admin session says hello with it");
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

  // Agents are named NAME, NAME:CONFIG (FastFiz's identity) or #ID. One that does not exist is
  // created with the password from --credential, else a generated one printed once.
  std::vector<std::string> credential_specs;
  std::string credentials_out;
  const auto addCredentialOptions = [&](CLI::App* sub) {
    sub->add_option("--credential", credential_specs,
                    "NAME[:CONFIG]=ENVVAR: a new agent's password from the environment");
    sub->add_option("--credentials-out", credentials_out,
                    "write the new agents and their passwords here (JSON, mode 0600)");
  };
  auto* cm = app.add_subcommand("create-match", "schedule a match between two agents");
  std::string a1, a2;
  MatchArgs margs;
  cm->add_option("--db", db, "SQLite database file");
  cm->add_option("agent1", a1, "first agent: NAME[:CONFIG] or #ID (breaks game 1)")->required();
  cm->add_option("agent2", a2, "second agent: NAME[:CONFIG] or #ID")->required();
  addMatchOptions(cm, margs);
  addCredentialOptions(cm);

  auto* ct = app.add_subcommand("create-tournament", "schedule a round robin");
  std::vector<std::string> agents;
  std::string tname = "tournament";
  MatchArgs targs;
  ct->add_option("--db", db, "SQLite database file");
  ct->add_option("--name", tname, "tournament name");
  ct->add_option("agents", agents, "agents: NAME[:CONFIG] or #ID")->required()->expected(2, 1000);
  addMatchOptions(ct, targs);
  addCredentialOptions(ct);

  auto* aa = app.add_subcommand("add-agent", "create an agent with a password (or reset one's)");
  std::string new_agent;
  std::string password_env;
  bool reset_password = false;
  aa->add_option("--db", db, "SQLite database file");
  aa->add_option("agent", new_agent, "NAME[:CONFIG] (or #ID with --reset)")->required();
  aa->add_option("--password-env", password_env,
                 "take the password from this environment variable (default: generate one)");
  aa->add_flag("--reset", reset_password, "set a new password for an existing agent");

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

  auto* vm = app.add_subcommand(
      "verify-match",
      "check a finished match: its revealed secret against the commitment, and every shot "
      "re-simulated from its records (exit 0: all agree, 1: a difference, 2: cannot verify)");
  std::int64_t verify_id = 0;
  vm->add_option("--db", db, "SQLite database file");
  vm->add_option("match_id", verify_id, "the match")->required();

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
      // A records file the server cannot write is the first thing to report (the token file
      // beside it would fail too, less clearly).
      Db::checkWritable(db);
      if (o.allow_admin) {
        if (admin_token_file.empty()) admin_token_file = protocol::adminTokenPath(db);
        o.admin_token = loadOrCreateAdminToken(admin_token_file);
      }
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
      std::optional<protocol::xmlrpc::XmlRpcApi> xmlrpc_api;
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
      if (o.allow_admin)
        std::printf("ghostball-server admin token in %s\n", admin_token_file.c_str());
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
    if (vm->parsed()) {
      GameStore store(db);
      const VerifyReport r = verifyMatch(store, verify_id);
      switch (r.outcome) {
        case VerifyReport::Outcome::kAgree:
          std::printf("verified %s\n", r.message.c_str());
          return 0;
        case VerifyReport::Outcome::kMismatch:
          std::printf("MISMATCH after %d games, %d shots, %d states: %s\n", r.games, r.shots,
                      r.states, r.message.c_str());
          return 1;
        case VerifyReport::Outcome::kRefused:
          std::fprintf(stderr, "ghostball-server: cannot verify: %s\n", r.message.c_str());
          return 2;
      }
    }
    Db database(db);
    migrateSchema(database);
    if (cm->parsed()) {
      json j = matchJson(margs);
      j["agents"] = json::array({a1, a2});
      AgentProvisioning provisioning;
      provisioning.passwords = credentialsFromEnv(credential_specs);
      const auto id = createMatch(database, matchSpecFromJson(j), provisioning);
      reportNewAgents(provisioning, credentials_out);
      std::printf("%lld\n", static_cast<long long>(id));
    } else if (ct->parsed()) {
      json j = matchJson(targs);
      j["agents"] = json::array({"_a", "_b"});
      std::vector<AgentRef> refs;
      for (const auto& a : agents) refs.push_back(parseAgentRef(a));
      AgentProvisioning provisioning;
      provisioning.passwords = credentialsFromEnv(credential_specs);
      const auto id = createTournament(database, tname, refs, matchSpecFromJson(j), provisioning);
      reportNewAgents(provisioning, credentials_out);
      std::printf("%lld\n", static_cast<long long>(id));
    } else if (aa->parsed()) {
      const AgentRef ref = parseAgentRef(new_agent);
      const bool generated = password_env.empty();
      const std::string password =
          generated ? newAgentPassword() : passwordFromEnv(password_env, "--password-env");
      std::int64_t id = 0;
      if (reset_password) {
        id = setAgentPassword(database, ref, password, KdfCost::interactive());
      } else {
        if (ref.id) throw std::invalid_argument("add-agent: name the new agent, not an id");
        AgentProvisioning provisioning;
        provisioning.passwords[ref.text()] = password;
        Db::Tx tx(database);
        if (findAgent(database, ref.name, ref.config))
          throw std::invalid_argument("agent " + protocol::escapeForDisplay(ref.text()) +
                                      " exists (use --reset for a new password)");
        id = resolveAgent(database, ref, provisioning);
        tx.commit();
      }
      if (generated)
        std::fprintf(stderr, "agent %lld: password %s (shown once)\n", static_cast<long long>(id),
                     password.c_str());
      std::printf("%lld\n", static_cast<long long>(id));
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
                      protocol::escapeForDisplay(m["agent1"].get<std::string>()).c_str(),
                      protocol::escapeForDisplay(m["agent2"].get<std::string>()).c_str(),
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
