#include "cli/match.h"

#include <poll.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>

#include "cli/child_process.h"
#include "cli/eval.h"
#include "protocol/admin_token.h"
#include "protocol/client_connection.h"
#include "protocol/display_text.h"
#include "protocol/messages.h"
#include "rules/names.h"

namespace ghostball::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using SteadyClock = std::chrono::steady_clock;

// --- Processes -------------------------------------------------------------------------------

struct Child {
  std::string label;
  process::ChildProcess proc;
  int out_fd = -1;  // its stdout, or -1
};

// Starts argv[0] (a path, or a name looked up in PATH) with stdout into a pipe (when `pipe_out`)
// or into `log`, and stderr into `log`.
Child spawn(const std::string& label, const std::vector<std::string>& args, const fs::path& log,
            bool pipe_out) {
  process::ChildIo io;
  io.stderr_path = log.string();
  io.stdout_pipe = pipe_out;
  io.stdout_to_stderr = !pipe_out;
  io.search_path = true;
  Child c{label, process::ChildProcess(args, io)};
  c.out_fd = c.proc.outFd();
  return c;
}

bool reap(Child& c) {
  return !c.proc.running();
}

void terminate(Child& c) {
  c.proc.stop(SIGTERM, std::chrono::seconds(5));
}

// Complete lines read so far from the child's stdout.
std::vector<std::string> readLines(Child& c) {
  return c.proc.readLines();
}

// key=value pairs of an agent event line.
std::map<std::string, std::string> parseEvent(const std::string& line) {
  std::map<std::string, std::string> kv;
  std::istringstream in(line);
  std::string tok;
  while (in >> tok) {
    const auto eq = tok.find('=');
    if (eq != std::string::npos) kv[tok.substr(0, eq)] = tok.substr(eq + 1);
  }
  return kv;
}

fs::path selfDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path(".") : exe.parent_path();
}

// The binary: the given path; else the build tree's (this executable lives in <build>/cli/);
// else the name for a PATH lookup.
std::string findBinary(const std::string& given, const char* name, const char* subdir) {
  if (!given.empty()) return given;
  const fs::path candidate = selfDir().parent_path() / subdir / name;
  if (fs::exists(candidate)) return candidate.string();
  const fs::path beside = selfDir() / name;
  if (fs::exists(beside)) return beside.string();
  return name;
}

// --- The admin connection --------------------------------------------------------------------

class AdminClient {
 public:
  AdminClient() : work_(boost::asio::make_work_guard(io_)), thread_([this] { io_.run(); }) {}
  ~AdminClient() {
    if (conn_) conn_->close();
    work_.reset();
    io_.stop();
    thread_.join();
  }

  void connect(const std::string& port, const std::string& admin_token) {
    protocol::ClientOptions o;
    o.keepalive_interval = std::chrono::milliseconds(5'000);
    conn_ = protocol::ClientConnection::create(io_.get_executor(), o);
    std::promise<std::optional<protocol::Error>> p;
    conn_->connect("127.0.0.1", port, [&p](std::optional<protocol::Error> e) { p.set_value(e); });
    if (auto e = p.get_future().get())
      throw std::runtime_error("admin connect: " + protocol::describe(*e));
    std::promise<protocol::Result<protocol::HelloResult>> h;
    protocol::Hello hello;
    hello.client = "ghostball-match/0.1.0";
    hello.admin_token = admin_token;
    conn_->hello(hello,
                 [&h](protocol::Result<protocol::HelloResult> r) { h.set_value(std::move(r)); });
    auto hr = h.get_future().get();
    if (!hr) throw std::runtime_error("admin hello: " + protocol::describe(hr.error()));
  }

  json call(const std::string& command, json args) {
    std::promise<protocol::Result<protocol::AdminResult>> p;
    protocol::Admin a;
    a.command = command;
    a.args = std::move(args);
    conn_->admin(a, [&p](protocol::Result<protocol::AdminResult> r) { p.set_value(std::move(r)); });
    auto r = p.get_future().get();
    if (!r) throw std::runtime_error(command + ": " + protocol::describe(r.error()));
    return r->result;
  }

 private:
  boost::asio::io_context io_;
  boost::asio::executor_work_guard<boost::asio::io_context::executor_type> work_;
  std::thread thread_;
  std::shared_ptr<protocol::ClientConnection> conn_;
};

std::string noiseArg(double factor) {
  if (factor <= 0.0) return "1";
  char buf[128];
  std::snprintf(buf, sizeof buf, "2 %.17g %.17g %.17g %.17g %.17g", 0.5 * factor, 0.5 * factor,
                0.1 * factor, 0.125 * factor, 0.075 * factor);
  return buf;
}

std::string agentName(int k, const std::string& player) {
  return "p" + std::to_string(k + 1) + "-" + player;
}

void printResults(const json& res) {
  std::printf("\n%-20s %6s %6s %9s %7s %6s %11s\n", "agent", "games", "wins", "off-break", "shots",
              "fouls", "think/shot");
  for (const json& a : res.value("agents", json::array())) {
    std::printf("%-20s %6lld %6lld %9lld %7lld %6lld %9.3f s\n",
                protocol::escapeForDisplay(a.value("name", std::string("?"))).c_str(),
                static_cast<long long>(a.value("games", 0)),
                static_cast<long long>(a.value("wins", 0)),
                static_cast<long long>(a.value("off_break_wins", 0)),
                static_cast<long long>(a.value("shots", 0)),
                static_cast<long long>(a.value("fouls", 0)), a.value("mean_think_s", 0.0));
  }
}

struct GameLine {
  std::int64_t game_id = 0;
  int game_no = 0;
  int shots = 0;
  bool ended = false;
  std::string winner;
  rules::EndReason end_reason = rules::EndReason::kNone;
  SteadyClock::time_point started = SteadyClock::now();  // its first event
  std::optional<SteadyClock::time_point> finished;       // its game_ended notice
};

// How long each agent thought: the think_ms of its accepted submissions (its own clock, the
// decision's wall time), by agent name, summarised as eval's decision times are.
void printThinkTimes(const std::string names[2],
                     const std::map<std::string, std::vector<double>>& think_ms) {
  std::printf("\nthinking (each decision's wall time, as the agent measured it):\n");
  std::printf("%-20s %9s %11s %11s %11s\n", "agent", "decisions", "median", "max", "total");
  for (int k = 0; k < 2; ++k) {
    const auto it = think_ms.find(names[k]);
    std::vector<double> seconds;
    if (it != think_ms.end())
      for (const double ms : it->second) seconds.push_back(ms / 1000.0);
    if (seconds.empty()) {
      std::printf("%-20s %9d %11s %11s %11s\n", names[k].c_str(), 0, "-", "-", "-");
      continue;
    }
    const double total = std::accumulate(seconds.begin(), seconds.end(), 0.0);
    const TimeStats t = timeStats(std::move(seconds));
    std::printf("%-20s %9zu %9.3f s %9.3f s %9.1f s\n", names[k].c_str(), t.count, t.median, t.max,
                total);
  }
}

volatile std::sig_atomic_t g_interrupted = 0;
void onInterrupt(int) {
  g_interrupted = 1;
}

// Until SIGINT or SIGTERM.
void waitForInterrupt() {
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  while (g_interrupted == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
}

}  // namespace

int runMatch(const MatchOptions& o) {
  const std::string server_bin = findBinary(o.server_bin, "ghostball-server", "server-sim");
  const std::string agent_bin = findBinary(o.agent_bin, "ghostball-agent", "agent/client");

  // Where everything goes: the records (database) and the processes' logs.
  fs::path dir;
  fs::path db;
  if (o.db.empty()) {
    std::string tmpl = (fs::temp_directory_path() / "ghostball-match-XXXXXX").string();
    if (::mkdtemp(tmpl.data()) == nullptr) {
      std::perror("ghostball match: mkdtemp");
      return 1;
    }
    dir = tmpl;
    db = dir / "match.db";
  } else {
    db = fs::absolute(o.db);
    dir = db.parent_path() / (db.filename().string() + ".logs");
    fs::create_directories(dir);
  }
  const fs::path port_file = dir / "server.port";
  const fs::path http_port_file = dir / "http.port";  // the replay viewer's port
  fs::remove(port_file);
  fs::remove(http_port_file);

  std::vector<Child> children;
  const auto cleanup = [&children] {
    for (auto it = children.rbegin(); it != children.rend(); ++it) terminate(*it);  // agents first
  };
  const auto fail = [&](const std::string& msg) {
    std::fprintf(stderr, "\nghostball match: %s (logs in %s)\n", msg.c_str(), dir.c_str());
    cleanup();
    return 1;
  };

  try {
    std::vector<std::string> server_args = {server_bin,
                                            "serve",
                                            "--db",
                                            db.string(),
                                            "--host",
                                            "127.0.0.1",
                                            "--port",
                                            "0",
                                            "--port-file",
                                            port_file.string(),
                                            "--log-level",
                                            o.log_level == "warn" ? "info" : o.log_level,
                                            "--http-port",
                                            "0",
                                            "--http-port-file",
                                            http_port_file.string()};
    if (o.fast_kdf) server_args.push_back("--fast-kdf");
    children.push_back(spawn("server", server_args, dir / "server.log", false));

    std::string port;
    for (const auto until = SteadyClock::now() + std::chrono::seconds(15); port.empty();) {
      if (reap(children[0])) return fail("the server exited at start-up");
      if (SteadyClock::now() > until) return fail("the server did not start within 15 s");
      std::ifstream in(port_file);
      if (in) in >> port;
      if (port.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::string http_port;
    for (const auto until = SteadyClock::now() + std::chrono::seconds(5); http_port.empty();) {
      if (SteadyClock::now() > until) return fail("the server's HTTP port did not appear");
      std::ifstream in(http_port_file);
      if (in) in >> http_port;
      if (http_port.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    const std::string viewer = "http://127.0.0.1:" + http_port + "/";
    std::printf("server on 127.0.0.1:%s, records %s\nviewer: %s (while the match runs)\n",
                port.c_str(), db.c_str(), viewer.c_str());

    const std::string players[2] = {o.p1, o.p2};
    std::string names[2];
    for (int k = 0; k < 2; ++k) {
      names[k] = agentName(k, players[k]);
      children.push_back(spawn(
          names[k],
          {agent_bin, "--host", "127.0.0.1", "--port", port, "--name", names[k], "--password",
           "ghostball-match-" + names[k], "--player", players[k], "--seed",
           std::to_string(o.seed * 2 + static_cast<std::uint64_t>(k)), "--log-level", o.log_level},
          dir / (names[k] + ".log"), true));
    }

    // Wait until both agents have registered (create_match names registered agents).
    std::map<std::int64_t, GameLine> games;
    std::map<std::string, std::vector<double>> think;  // ms, by agent name
    int registered = 0;
    const auto pump = [&](int timeout_ms) -> std::optional<std::string> {
      std::vector<pollfd> fds;
      for (std::size_t k = 1; k < children.size(); ++k)
        fds.push_back({children[k].out_fd, POLLIN, 0});
      ::poll(fds.data(), static_cast<nfds_t>(fds.size()), timeout_ms);
      for (std::size_t k = 0; k < children.size(); ++k) {
        if (reap(children[k])) return children[k].label + " exited";
      }
      for (std::size_t k = 1; k < children.size(); ++k) {
        for (const std::string& line : readLines(children[k])) {
          auto ev = parseEvent(line);
          const std::string& kind = ev["event"];
          if (kind == "registered") ++registered;
          if (kind == "fatal") return children[k].label + ": " + line;
          if (kind == "submitted" && ev["status"] == "accepted") {
            auto& g = games[std::atoll(ev["game_id"].c_str())];
            ++g.shots;
            think[children[k].label].push_back(std::atof(ev["think_ms"].c_str()));
          }
          if (kind == "game_ended") {
            auto& g = games[std::atoll(ev["game_id"].c_str())];
            g.ended = true;
            if (!g.finished) g.finished = SteadyClock::now();
            g.end_reason = rules::endReasonFromInt(std::atoi(ev["end_reason"].c_str()))
                               .value_or(rules::EndReason::kNone);
            if (ev["won"] == "1") g.winner = children[k].label;
          }
        }
      }
      return std::nullopt;
    };
    for (const auto until = SteadyClock::now() + std::chrono::seconds(20); registered < 2;) {
      if (auto err = pump(100)) return fail(*err);
      if (SteadyClock::now() > until) return fail("the agents did not register within 20 s");
    }

    AdminClient admin;
    // The server wrote its admin token beside the database before it listened.
    admin.connect(port, protocol::readAdminToken(protocol::adminTokenPath(db.string())));
    const json created = admin.call("create_match", {{"agents", {names[0], names[1]}},
                                                     {"games", o.games},
                                                     {"clock", o.clock},
                                                     {"noise", noiseArg(o.noise)},
                                                     {"game", o.game},
                                                     {"ruleset", o.ruleset},
                                                     {"seed", o.seed}});
    const std::int64_t match_id = created.at("match_id").get<std::int64_t>();
    std::printf("match %lld: %s vs %s, %d game%s of %s-ball, clock %g s, noise factor %g\n",
                static_cast<long long>(match_id), names[0].c_str(), names[1].c_str(), o.games,
                o.games == 1 ? "" : "s", o.game.c_str(), o.clock, o.noise);

    const bool tty = ::isatty(1) != 0;
    const double limit = o.timeout > 0.0 ? o.timeout
                         : o.clock > 0.0 ? o.games * 2.0 * o.clock + 60.0
                                         : 3600.0;
    const auto deadline = SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                                   std::chrono::duration<double>(limit));
    std::map<std::int64_t, int> game_no;  // game id -> 1-based number
    std::int64_t printed_upto = 0;        // game numbers whose final line is out
    auto last_status = SteadyClock::now() - std::chrono::seconds(1);
    std::string live;
    for (;;) {
      if (auto err = pump(100)) return fail(*err);
      if (SteadyClock::now() > deadline) return fail("the match did not finish in time");
      if (SteadyClock::now() - last_status < std::chrono::milliseconds(250)) continue;
      last_status = SteadyClock::now();
      const json st = admin.call("match_status", {{"match_id", match_id}});
      // The server's match_status: {status, games (count), games_done, game_list: [...]}.
      const json list = st.contains("game_list") ? st.at("game_list") : json::array();
      for (const json& g : list) {
        const auto id = g.at("game_id").get<std::int64_t>();
        game_no[id] = static_cast<int>(g.at("game_no").get<std::int64_t>()) + 1;
        auto& line = games[id];
        if (g.value("status", "") == "finished") {
          line.ended = true;
          if (!g.at("end_reason").is_null())
            line.end_reason = rules::endReasonFromInt(g.at("end_reason").get<std::int64_t>())
                                  .value_or(rules::EndReason::kNone);
        }
      }
      // Finished games, in order, one line each; the game in progress on a live line.
      for (;;) {
        std::int64_t id = 0;
        for (const auto& [gid, no] : game_no) {
          if (no == printed_upto + 1) id = gid;
        }
        if (id == 0 || !games[id].ended) {
          if (id != 0 && tty) {
            char buf[160];
            const double secs =
                std::chrono::duration<double>(SteadyClock::now() - games[id].started).count();
            std::snprintf(buf, sizeof buf, "game %d/%d: playing, %d shots, %.0f s", game_no[id],
                          o.games, games[id].shots, secs);
            live = buf;
            std::printf("\r%-72s", live.c_str());
            std::fflush(stdout);
          }
          break;
        }
        const GameLine& g = games[id];
        const double secs =
            std::chrono::duration<double>(g.finished.value_or(SteadyClock::now()) - g.started)
                .count();
        std::printf("%sgame %d/%d: %s (%s), %d shots, %.2f s\n", tty ? "\r" : "", game_no[id],
                    o.games, g.winner.empty() ? "no winner" : ("winner " + g.winner).c_str(),
                    std::string(rules::endReasonName(g.end_reason)).c_str(), g.shots, secs);
        std::fflush(stdout);
        ++printed_upto;
      }
      if (st.value("status", "") == "finished" && printed_upto >= o.games) break;
    }

    printResults(admin.call("results", {{"match_id", match_id}}));
    printThinkTimes(names, think);
    // The server stops with the match unless --view; any server on the file shows the games.
    std::printf("\nreplays%s:\n", o.view ? ""
                                         : " (the server stops now: --view keeps it up, or run "
                                           "`ghostball-server serve --db FILE --http-port 8080`)");
    for (const auto& [id, no] : game_no) {
      std::printf("  game %d: %s#game=%lld\n", no, viewer.c_str(), static_cast<long long>(id));
    }
    std::printf(
        "\nrecords: %s (SQLite; `ghostball-server results --db %s --match %lld`, "
        "`ghostball-server export-game --db %s <game_id>`)\nlogs:    %s\n",
        db.c_str(), db.c_str(), static_cast<long long>(match_id), db.c_str(), dir.c_str());
    if (o.view) {
      for (std::size_t k = children.size(); k-- > 1;) terminate(children[k]);  // the agents
      children.resize(1);
      std::printf("\nviewer: %s — Ctrl-C to stop the server\n", viewer.c_str());
      std::fflush(stdout);
      waitForInterrupt();
    }
  } catch (const std::exception& e) {
    return fail(e.what());
  }
  cleanup();
  return 0;
}

}  // namespace ghostball::cli
