// flood_bench: the bar of issue 15 — a legitimate 5-game match under each flood takes at most
// 2x its time alone. A benchmark, not a test: it measures and prints, over real loopback TCP.
//
//   build/release/bench/flood_bench [games=5] [repeats=3] [only=substring of a flood's name]
//
// One in-process Server (2 game workers, the real Argon2 cost) with its HTTP port and /api.pl.
// The legitimate match is random vs random (tests/support Bot, the harshest case: no thinking
// time hides the server's latency) from 127.0.0.1; every attacker connects from 127.0.0.2. Each
// row is the median of `repeats` matches (same seed) with the flood running throughout; the
// baseline is the same match alone.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>

#include "hostile_support.h"  // tests/, on its include path
#include "protocol/xmlrpc/xmlrpc_api.h"
#include "server-sim/http/http_server.h"
#include "server-sim/server.h"
#include "server-sim/xmlrpc/api_pl_route.h"
#include "server-sim/xmlrpc/server_backend.h"
#include "tests/support/bot.h"

using namespace ghostball;
using namespace ghostball::server;
using namespace hostile;
using nlohmann::json;

namespace {

std::atomic<bool> g_stop{false};

struct Rig {
  std::filesystem::path db;
  std::optional<Server> server;
  std::optional<xmlrpc::ServerBackend> backend;
  std::optional<protocol::xmlrpc::XmlRpcApi> api;
  std::optional<http::HttpServer> web;
  std::int64_t victim_id = 0;
  int next_match = 0;

  Rig() {
    db = std::filesystem::temp_directory_path() /
         ("ghostball-flood-" + std::to_string(::getpid()) + ".db");
    for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(db.string() + s);
    ServerOptions o;
    o.db_path = db.string();
    o.port = 0;
    o.workers = 2;
    o.db_poll = std::chrono::milliseconds(50);
    server.emplace(o);
    if (auto e = server->start()) {
      std::fprintf(stderr, "server: %s\n", protocol::describe(*e).c_str());
      std::exit(1);
    }
    backend.emplace(*server);
    api.emplace(*backend);
    web.emplace(http::HttpOptions{});
    web->route(xmlrpc::kApiPath, xmlrpc::apiPlHandler(*api));
    if (auto e = web->start()) {
      std::fprintf(stderr, "http: %s\n", e->c_str());
      std::exit(1);
    }
    // The victim of the password floods, with a real (interactive cost) hash.
    server_test::IoThread io;
    server_test::SyncClient c(io, server->port());
    victim_id = c.login("victim", "the-right-one");
  }
  ~Rig() {
    web->stop();
    server->stop();
    for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(db.string() + s);
  }

  // One legitimate match of `games` games; its wall time from the bots' start to its end.
  double match(int games) {
    const int k = next_match++;
    // Appended rather than "literal" + string: GCC 12 warns falsely (-Wrestrict) on that.
    std::string a = "legit-a", b = "legit-b";
    a += std::to_string(k);
    b += std::to_string(k);
    const std::string pw = BotOptions{}.password;  // new agents get the bots' password
    auto r = server->admin("create_match", json{{"agents", {a, b}},
                                                {"games", games},
                                                {"clock", 60},
                                                {"seed", 7},
                                                {"credentials", {{a, pw}, {b, pw}}}});
    if (!r) {
      std::fprintf(stderr, "create_match: %s\n", protocol::describe(r.error()).c_str());
      std::exit(1);
    }
    const auto id = r.value()["match_id"].get<std::int64_t>();
    server_test::IoThread io;
    std::vector<std::shared_ptr<Bot>> bots;
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& name : {a, b}) {
      BotOptions o;
      o.port = std::to_string(server->port());
      o.name = name;
      o.seed = 1 + name.size();
      bots.push_back(Bot::create(io.io.get_executor(), o));
      bots.back()->start();
    }
    // The end as the agents see it (both told of every game's end), not through admin.
    for (;;) {
      if (bots[0]->stats().games_ended >= games && bots[1]->stats().games_ended >= games) break;
      if (secondsSince(t0) > 600) {
        std::fprintf(stderr, "match %lld did not finish\n", static_cast<long long>(id));
        std::exit(1);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    const double s = secondsSince(t0);
    if (std::getenv("FLOOD_DEBUG")) {
      auto st = bots[0]->stats();
      std::sort(st.turn_us.begin(), st.turn_us.end());
      std::fprintf(stderr, "  turns %zu, median %.0f us, max %.0f us, connects %d, errors %d\n",
                   st.turn_us.size(), st.turn_us.empty() ? 0.0 : st.turn_us[st.turn_us.size() / 2],
                   st.turn_us.empty() ? 0.0 : st.turn_us.back(), st.connects, st.errors);
    }
    for (auto& bot : bots) bot->stop();
    return s;
  }
};

std::string hello() {
  return R"({"type":"hello","id":1,"protocol":"ghostball","version":1})"
         "\n";
}

std::string xmlGetShot(std::int64_t id, const std::string& pw) {
  return "<?xml version=\"1.0\"?><methodCall><methodName>get_shot</methodName><params>"
         "<param><value><i4>" +
         std::to_string(id) + "</i4></value></param><param><value><string>" + pw +
         "</string></value></param></params></methodCall>";
}

// The floods: each runs in its threads until g_stop.
using Flood = std::function<void(Rig&, std::vector<std::thread>&)>;

// The issue's burst (300 wrong passwords for one agent in 22 KB), on a fresh connection every
// 100 ms: ~3000 bad logins a second.
void badRegisters(Rig& rig, std::vector<std::thread>& t) {
  t.emplace_back([&rig] {
    for (int round = 0; !g_stop.load(); ++round) {
      const auto next = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
      const int fd = connectFrom("127.0.0.2", rig.server->port(), std::chrono::seconds(2));
      if (fd < 0) continue;
      std::string burst = hello();
      for (int i = 0; i < 300; ++i)
        burst += json{{"type", "register_agent"},
                      {"id", 10 + i},
                      {"name", "victim"},
                      {"password", std::string("guess") += std::to_string(round * 1000 + i)},
                      {"owner", "x"},
                      {"config", ""}}
                     .dump() +
                 "\n";
      sendAll(fd, burst);
      for (int i = 0; i < 301 && !g_stop.load(); ++i)
        if (readLine(fd).empty()) break;
      ::close(fd);
      std::this_thread::sleep_until(next);
    }
  });
}

void xmlrpcWrongPasswords(Rig& rig, std::vector<std::thread>& t) {
  for (int c = 0; c < 8; ++c)
    t.emplace_back([&rig, c] {
      for (int i = 0; !g_stop.load(); ++i)
        httpPost(
            "127.0.0.2", rig.web->port(), "/api.pl",
            xmlGetShot(rig.victim_id, std::string("wrong") += std::to_string(c * 1000000 + i)));
    });
}

void idleSockets(Rig& rig, std::vector<std::thread>& t) {
  t.emplace_back([&rig] {
    std::vector<int> fds;
    while (!g_stop.load()) {
      // Hold 1030 idle sockets; replace those the server closes.
      while (fds.size() < 1030 && !g_stop.load()) {
        const int fd = connectFrom("127.0.0.2", rig.server->port(), std::chrono::seconds(1));
        if (fd < 0) break;
        fds.push_back(fd);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      std::erase_if(fds, [](int fd) {
        char c = 0;
        const auto n = ::recv(fd, &c, 1, MSG_DONTWAIT);
        if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) {
          ::close(fd);
          return true;
        }
        return false;
      });
    }
    for (int fd : fds) ::close(fd);
  });
}

void slowloris(Rig& rig, std::vector<std::thread>& t) {
  t.emplace_back([&rig] {
    std::vector<int> fds;
    while (!g_stop.load()) {
      while (fds.size() < 256 && !g_stop.load()) {
        const int fd = connectFrom("127.0.0.2", rig.web->port(), std::chrono::seconds(1));
        if (fd < 0) break;
        sendAll(fd, "POST /api.pl HTTP/1.1\r\nHost: x\r\n");
        fds.push_back(fd);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      std::erase_if(fds, [](int fd) {
        // A byte of header every round, as slowloris does; a closed one is replaced.
        if (!sendAll(fd, "X")) {
          ::close(fd);
          return true;
        }
        return false;
      });
    }
    for (int fd : fds) ::close(fd);
  });
}

// The operator's own load (admin is closed to agents): round robins of 64 agents, 2016
// matches each, scheduled again and again. The agents exist (made once, before the flood), so
// what is measured is the scheduling and the pick-up, not hashing 64 new agents' passwords.
void bigTournament(Rig& rig, std::vector<std::thread>& t) {
  std::vector<std::string> agents;
  for (int i = 0; i < 64; ++i) agents.push_back(std::string("t-") += std::to_string(i));
  rig.server->admin("create_tournament", json{{"agents", agents}, {"games", 1}});
  t.emplace_back([&rig, agents] {
    while (!g_stop.load()) {
      rig.server->admin("create_tournament", json{{"agents", agents}, {"games", 1}});
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
}

// Agents (no admin token) pipelining admin requests without reading the answers. The requests
// are built once: the attackers' own CPU (in this process, on the same cores) must not be what
// slows the match.
void exportPipeliners(Rig& rig, std::vector<std::thread>& t) {
  auto lines = std::make_shared<std::string>(hello());
  for (int i = 0; i < 2000; ++i)
    *lines += json{{"type", "admin"},
                   {"id", 100 + i},
                   {"command", "export_game"},
                   {"args", {{"game_id", 1}}}}
                  .dump() +
              "\n";
  for (int c = 0; c < 20; ++c)
    t.emplace_back([&rig, lines] {
      while (!g_stop.load()) {
        const int fd = connectFrom("127.0.0.2", rig.server->port(), std::chrono::seconds(1));
        if (fd < 0) continue;
        sendAll(fd, *lines);  // never reads; the send times out once the server stops reading
        ::close(fd);
      }
    });
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int games = argc > 1 ? std::atoi(argv[1]) : 5;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  const std::string only = argc > 3 ? argv[3] : "";
  spdlog::set_level(spdlog::level::off);
  Rig rig;
  rig.match(1);  // warm up, and game 1 exists for export_game
  std::vector<double> alone;
  for (int i = 0; i < repeats; ++i) alone.push_back(rig.match(games));
  const double base = median(alone);
  std::printf("%-34s %9s %7s\n", "flood", "match s", "ratio");
  std::printf("%-34s %9.3f %7.2f\n", "none (baseline)", base, 1.0);
  const std::vector<std::pair<const char*, Flood>> floods = {
      {"bad register_agent bursts", badRegisters},
      {"XML-RPC wrong passwords (8)", xmlrpcWrongPasswords},
      {"idle JSON sockets (1030)", idleSockets},
      {"slowloris HTTP (256)", slowloris},
      {"create_tournament 64 agents", bigTournament},
      {"export_game pipeliners (20)", exportPipeliners},
  };
  double worst = 0;
  for (const auto& [name, flood] : floods) {
    if (!only.empty() && std::string(name).find(only) == std::string::npos) continue;
    g_stop = false;
    std::vector<std::thread> threads;
    flood(rig, threads);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the flood under way
    std::vector<double> runs;
    for (int i = 0; i < repeats; ++i) runs.push_back(rig.match(games));
    g_stop = true;
    for (auto& t : threads) t.join();
    const double m = median(runs);
    worst = std::max(worst, m / base);
    std::printf("%-34s %9.3f %7.2f\n", name, m, m / base);
    std::fflush(stdout);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the server drain
  }
  std::printf("worst ratio %.2f (bar: 2.00)\n", worst);
  return worst <= 2.0 ? 0 : 1;
}
