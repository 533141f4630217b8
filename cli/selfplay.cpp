#include "cli/selfplay.h"

#include <chrono>
#include <cstdio>

#include "agent/local_game.h"
#include "agent/player.h"

namespace ghostball::cli {

int runSelfplay(const SelfplayOptions& o) {
  auto a = agent::makePlayer(o.p1, o.seed * 2 + 1);
  auto b = agent::makePlayer(o.p2, o.seed * 2 + 2);
  if (!a || !b) {
    std::fprintf(stderr, "ghostball selfplay: unknown player\n");
    return 2;
  }
  agent::LocalGameOptions lo;
  lo.noise = o.noise > 0.0 ? physics::Noise::fastfiz(o.noise) : physics::Noise::none();
  const auto t0 = std::chrono::steady_clock::now();
  agent::LocalMatchResult m;
  for (int g = 0; g < o.games; ++g) {
    const agent::LocalMatchResult one =
        agent::playLocalMatch(g % 2 == 0 ? *a : *b, g % 2 == 0 ? *b : *a, 1,
                              o.seed * 100'003 + static_cast<std::uint64_t>(g), lo);
    const int p1 = g % 2 == 0 ? 0 : 1;  // index of o.p1 in `one`
    ++m.games;
    m.draws += one.draws;
    for (int k = 0; k < 2; ++k) {
      const int side = k == 0 ? p1 : 1 - p1;
      m.wins[k] += one.wins[side];
      m.off_break_wins[k] += one.off_break_wins[side];
      m.shots[k] += one.shots[side];
      m.fouls[k] += one.fouls[side];
      m.bad_params[k] += one.bad_params[side];
    }
    if (o.verbose) {
      std::printf("game %3d: %s broke, winner %s, shots %d/%d\n", g + 1, g % 2 == 0 ? "p1" : "p2",
                  one.draws ? "none (draw)" : (one.wins[p1] ? "p1" : "p2"), one.shots[p1],
                  one.shots[1 - p1]);
    }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%-10s %6s %6s %9s %7s %6s %10s\n", "player", "games", "wins", "off-break", "shots",
              "fouls", "bad-params");
  const std::string names[2] = {"p1 " + o.p1, "p2 " + o.p2};
  for (int k = 0; k < 2; ++k) {
    std::printf("%-10s %6d %6d %9d %7d %6d %10d\n", names[k].c_str(), m.games, m.wins[k],
                m.off_break_wins[k], m.shots[k], m.fouls[k], m.bad_params[k]);
  }
  std::printf("draws %d; %s win rate %.1f%%; noise factor %g; %.1f s\n", m.draws, o.p1.c_str(),
              m.games ? 100.0 * m.wins[0] / m.games : 0.0, o.noise, secs);
  return 0;
}

}  // namespace ghostball::cli
