#include "cli/selfplay.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "agent/local_game.h"
#include "agent/planner/jpool_player.h"
#include "agent/player.h"
#include "rules/game_codec.h"
#include "rules/names.h"

namespace ghostball::cli {
namespace {

// Wraps a player to time its decisions (wall clock, s), for the decision-time figures.
class TimedPlayer final : public agent::Player {
 public:
  explicit TimedPlayer(std::unique_ptr<agent::Player> p) : inner_(std::move(p)) {}
  std::string_view name() const override { return inner_->name(); }
  rules::GameShot decide(const rules::GameState& s, const physics::Noise& n,
                         const agent::Clock& c) override {
    const auto t0 = std::chrono::steady_clock::now();
    rules::GameShot shot = inner_->decide(s, n, c);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (const auto* j = dynamic_cast<const agent::planner::JPoolPlayer*>(inner_.get())) {
      naive_failed += j->lastPlan().naive_failed;
      repaired += j->lastPlan().repaired;
      if (j->lastPlan().kind == "pot") ++pots;
      if (j->lastPlan().position) ++position_pots;
    }
    if (trace) {
      if (const auto* j = dynamic_cast<const agent::planner::JPoolPlayer*>(inner_.get())) {
        const agent::planner::Plan& p = j->lastPlan();
        std::printf(
            "  %s turn %d: %s ball %d pocket %d, est. success %.3f value %.2f (%d "
            "samples, %d variants, %ld total), %.3f s\n",
            name().data(), static_cast<int>(s.turn_type), p.kind.c_str(),
            static_cast<int>(shot.ball), static_cast<int>(shot.pocket), p.success, p.value,
            p.samples, p.variants, p.total_samples, p.seconds);
        if (p.kind == "safety" || p.kind == "fallback") {
          std::printf("    state: %s\n", rules::formatGameState(s).c_str());
        }
      }
    }
    return shot;
  }
  std::vector<double> seconds;
  bool trace = false;
  long naive_failed = 0;   // jpool: aimed variants whose geometric φ did not pot
  long repaired = 0;       // of those, repaired by the φ scan
  long pots = 0;           // jpool: decisions that chose a pot
  long position_pots = 0;  // of those, a position-speed variant (position_speed.h)

 protected:
  rules::GameShot breakShot(const rules::GameState&, const physics::Noise&,
                            const agent::Clock&) override {
    return agent::concession();
  }
  rules::GameShot shot(const rules::GameState&, const physics::Noise&,
                       const agent::Clock&) override {
    return agent::concession();
  }

 private:
  std::unique_ptr<agent::Player> inner_;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int runSelfplay(const SelfplayOptions& o) {
  agent::PlayerOptions po;
  po.params_file = o.params_file;
  po.threads = o.threads;
  std::unique_ptr<agent::Player> pa, pb;
  try {
    pa = agent::makePlayer(o.p1, o.seed * 2 + 1, po);
    pb = agent::makePlayer(o.p2, o.seed * 2 + 2, po);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "ghostball selfplay: %s\n", e.what());
    return 2;
  }
  if (!pa || !pb) {
    std::fprintf(stderr, "ghostball selfplay: unknown player\n");
    return 2;
  }
  auto a = std::make_unique<TimedPlayer>(std::move(pa));
  auto b = std::make_unique<TimedPlayer>(std::move(pb));
  a->trace = b->trace = o.verbose;
  agent::LocalGameOptions lo;
  lo.game = *rules::gameTypeFromName(o.game);
  lo.noise = o.noise > 0.0 ? physics::Noise::fastfiz(o.noise) : physics::Noise::none();
  const auto t0 = std::chrono::steady_clock::now();
  agent::LocalMatchResult m;
  for (int g = 0; g < o.games; ++g) {
    const bool p1_breaks = o.p1_breaks_all || g % 2 == 0;
    const agent::LocalMatchResult one =
        agent::playLocalMatch(p1_breaks ? *a : *b, p1_breaks ? *b : *a, 1,
                              o.seed * 100'003 + static_cast<std::uint64_t>(g), lo);
    const int p1 = p1_breaks ? 0 : 1;  // index of o.p1 in `one`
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
      std::printf("game %3d: %s broke, winner %s, shots %d/%d\n", g + 1, p1_breaks ? "p1" : "p2",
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
  for (int k = 0; k < 2; ++k) {
    const std::vector<double>& t = (k == 0 ? a : b)->seconds;
    const double worst = t.empty() ? 0.0 : *std::max_element(t.begin(), t.end());
    std::printf("%s decisions %zu, median %.3f s, max %.3f s\n", names[k].c_str(), t.size(),
                median(t), worst);
    const TimedPlayer& tp = k == 0 ? *a : *b;
    if (tp.naive_failed > 0) {
      std::printf("%s aiming: %ld naive shots failed, %ld repaired (%.1f%%)\n", names[k].c_str(),
                  tp.naive_failed, tp.repaired,
                  100.0 * static_cast<double>(tp.repaired) / static_cast<double>(tp.naive_failed));
      std::printf("%s position speeds: %ld of %ld pots chosen (%.1f%%)\n", names[k].c_str(),
                  tp.position_pots, tp.pots,
                  tp.pots
                      ? 100.0 * static_cast<double>(tp.position_pots) / static_cast<double>(tp.pots)
                      : 0.0);
    }
  }
  std::printf("draws %d; %s win rate %.1f%%; game %s; noise factor %g; %.1f s\n", m.draws,
              o.p1.c_str(), m.games ? 100.0 * m.wins[0] / m.games : 0.0, o.game.c_str(), o.noise,
              secs);
  return 0;
}

}  // namespace ghostball::cli
