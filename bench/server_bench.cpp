// server_bench: the reference server under load, over real loopback TCP. A benchmark, not a test.
//
//   build/release/bench/server_bench [games=64] [rtt_games=2]
//
// Phase 1: `games` matches of one game each run at once, random vs random (two Bot connections
// per game), on one in-process Server with a temporary database; prints games/s and checks that
// every game finished. Phase 2: `rtt_games` games alone, and the median / p90 of a turn's round
// trip — get_shot → submit_shot (the server's simulation and its SQLite transaction included)
// → the next get_shot issued — over the turns whose state was pending when asked (thinking and
// the opponent's turn excluded).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>

#include "server-sim/server.h"
#include "tests/support/bot.h"

using namespace ghostball;
using namespace ghostball::server;
using nlohmann::json;

namespace {

struct Run {
  double seconds = 0;
  int finished = 0;
  std::vector<double> turn_us;
};

Run play(int games, const std::string& tag) {
  const auto db = std::filesystem::temp_directory_path() /
                  ("ghostball-bench-" + tag + "-" + std::to_string(::getpid()) + ".db");
  std::filesystem::remove(db);
  ServerOptions o;
  o.db_path = db.string();
  o.port = 0;
  o.workers = 2;
  o.kdf = KdfCost::minimal();
  Server server(o);
  if (auto e = server.start()) {
    std::fprintf(stderr, "server: %s\n", protocol::describe(*e).c_str());
    std::exit(1);
  }
  boost::asio::io_context io;
  auto work = boost::asio::make_work_guard(io);
  std::thread client_thread([&] { io.run(); });

  std::vector<std::int64_t> matches;
  for (int i = 0; i < games; ++i) {
    const std::string a = "a" + std::to_string(i), b = "b" + std::to_string(i);
    const std::string pw = BotOptions{}.password;  // the bots log in with the default
    auto r = server.admin("create_match", json{{"agents", {a, b}},
                                               {"games", 1},
                                               {"seed", 1000 + i},
                                               {"credentials", {{a, pw}, {b, pw}}}});
    if (!r) std::exit(1);
    matches.push_back(r.value()["match_id"].get<std::int64_t>());
  }
  std::vector<std::shared_ptr<Bot>> bots;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < games; ++i) {
    for (const char* side : {"a", "b"}) {
      BotOptions b;
      b.port = std::to_string(server.port());
      b.name = side + std::to_string(i);
      b.seed = static_cast<std::uint64_t>(i * 2 + (side[0] == 'b'));
      bots.push_back(Bot::create(io.get_executor(), b));
      bots.back()->start();
    }
  }
  Run run;
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    int done = 0;
    for (auto id : matches) {
      auto s = server.admin("match_status", json{{"match_id", id}});
      if (s && s.value()["status"] == "finished") ++done;
    }
    run.finished = done;
    if (done == games) break;
    if (std::chrono::steady_clock::now() - t0 > std::chrono::minutes(10)) break;
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (auto& b : bots) {
    auto s = b->stats();
    run.turn_us.insert(run.turn_us.end(), s.turn_us.begin(), s.turn_us.end());
    b->stop();
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  work.reset();
  io.stop();
  client_thread.join();
  bots.clear();
  server.stop();
  std::filesystem::remove(db);
  std::filesystem::remove(db.string() + "-wal");
  std::filesystem::remove(db.string() + "-shm");
  return run;
}

double pct(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * double(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  const int games = argc > 1 ? std::atoi(argv[1]) : 64;
  const int rtt_games = argc > 2 ? std::atoi(argv[2]) : 2;
  spdlog::set_level(spdlog::level::warn);

  const Run load = play(games, "load");
  std::printf("%d concurrent games (random vs random): %d finished in %.2f s = %.2f games/s\n",
              games, load.finished, load.seconds, load.finished / load.seconds);
  std::printf("  turn round trip under that load: median %.0f us, p90 %.0f us (%zu turns)\n",
              pct(load.turn_us, 0.5), pct(load.turn_us, 0.9), load.turn_us.size());
  Run alone;
  for (int i = 0; i < rtt_games; ++i) {
    Run r = play(1, "rtt" + std::to_string(i));
    alone.turn_us.insert(alone.turn_us.end(), r.turn_us.begin(), r.turn_us.end());
  }
  std::printf(
      "turn round trip get_shot -> submit_shot -> next get_shot, one game alone: "
      "median %.0f us, p90 %.0f us (%zu turns)\n",
      pct(alone.turn_us, 0.5), pct(alone.turn_us, 0.9), alone.turn_us.size());
  return load.finished == games ? 0 : 1;
}
