#include "agent/local_game.h"

#include "physics/rng.h"
#include "physics/simulator.h"
#include "rules/game.h"

namespace ghostball::agent {

LocalGameResult playLocalGame(Player& breaker, Player& other, std::uint64_t seed,
                              const LocalGameOptions& options) {
  LocalGameResult res;
  physics::Rng rng(seed);
  physics::Rng noise_rng(seed * 7919 + 17);
  physics::Simulator sim;
  rules::GameState state = rules::rackedState(options.game, rng);
  Player* players[2] = {&breaker, &other};
  bool other_shot = false;
  int submissions = 0;
  while (!rules::isTerminal(state)) {
    if (submissions >= options.max_shots) return res;  // a draw
    const int cur = state.cur_player_started ? 0 : 1;
    if (cur == 1) other_shot = true;
    rules::GameShot shot = players[cur]->decide(state, options.noise, Clock::fromState(state));
    rules::ShotReport report;
    rules::GameShot executed;
    for (int attempt = 0;; ++attempt) {
      executed = shot;
      if (attempt > options.max_retries) executed = concession();
      if (rules::isShotRequired(state) && executed.decision != rules::Decision::kConcede) {
        options.noise.apply(executed.params, noise_rng);
      }
      rules::ExecuteOptions eo;
      eo.ruleset = options.ruleset;
      report = rules::executeShot(state, executed, sim, rng, eo);
      ++submissions;
      if (report.error != rules::RulesError::kNone) {
        res.end = GameEnd::kRulesError;
        return res;
      }
      if (report.result == rules::ShotResult::kShotImpossible) {
        ++res.impossible[cur];
        continue;
      }
      if (report.result == rules::ShotResult::kBadParams) {
        ++res.bad_params[cur];
        if (attempt < options.max_retries) shot = concession();  // the server refuses it
        continue;
      }
      break;
    }
    ++res.shots[cur];
    if (report.physics_executed && report.verdict.foul) ++res.fouls[cur];
    if (rules::isTerminal(state)) {
      const int winner = state.cur_player_started ? 0 : 1;
      res.winner = winner;
      res.end = executed.decision == rules::Decision::kConcede ? GameEnd::kConceded : GameEnd::kWon;
      res.off_break_win = winner == 0 && !other_shot;
    }
  }
  return res;
}

LocalMatchResult playLocalMatch(Player& p1, Player& p2, int games, std::uint64_t seed,
                                const LocalGameOptions& options) {
  LocalMatchResult m;
  for (int g = 0; g < games; ++g) {
    const bool p1_breaks = g % 2 == 0;
    const LocalGameResult r =
        p1_breaks ? playLocalGame(p1, p2, seed + static_cast<std::uint64_t>(g), options)
                  : playLocalGame(p2, p1, seed + static_cast<std::uint64_t>(g), options);
    ++m.games;
    const auto who = [&](int side) { return p1_breaks ? side : 1 - side; };  // side -> p index
    for (int side = 0; side < 2; ++side) {
      m.shots[who(side)] += r.shots[side];
      m.fouls[who(side)] += r.fouls[side];
      m.bad_params[who(side)] += r.bad_params[side];
    }
    if (r.winner < 0) {
      ++m.draws;
      continue;
    }
    ++m.wins[who(r.winner)];
    if (r.off_break_win) ++m.off_break_wins[who(r.winner)];
  }
  return m;
}

}  // namespace ghostball::agent
