#include "agent/local_game.h"

#include <algorithm>
#include <chrono>

#include "physics/rng.h"
#include "physics/simulator.h"
#include "rules/game.h"

namespace ghostball::agent {

namespace {

int objectBallsInPlay(const physics::TableState& t) {
  int n = 0;
  for (const physics::Ball& b : t) {
    if (b.id != physics::kCueBall && physics::isInPlay(b.state)) ++n;
  }
  return n;
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The submission after an impossible one. A resubmission's thinking was charged already.
rules::GameShot nextAttempt(RetryAction action, rules::GameShot shot, Player& player,
                            const rules::GameState& state, const LocalGameOptions& options) {
  switch (action) {
    case RetryAction::kResubmit:
      shot.time_spent = 0.0;
      return shot;
    case RetryAction::kDecideAgain: {
      const auto t0 = std::chrono::steady_clock::now();
      shot = player.decide(state, options.noise, Clock::fromState(state));
      if (options.clock_seconds > 0.0) shot.time_spent = secondsSince(t0);
      return shot;
    }
    case RetryAction::kConcede:
      break;
  }
  return concession();
}

// The game loop shared by both entry points. `rng` has already drawn the rack (if any); it
// feeds re-racks and re-spotting from here on.
LocalGameResult playLoop(rules::GameState state, Player* players[2], physics::Rng& rng,
                         physics::Rng& noise_rng, bool from_break,
                         const LocalGameOptions& options) {
  LocalGameResult res;
  physics::Simulator sim;
  bool other_shot = false;
  int submissions = 0;
  rules::GameState before;  // reused: the turn's starting state for on_shot
  for (int turn = 0; !rules::isTerminal(state); ++turn) {
    if (submissions >= options.max_shots) return res;  // a draw
    const int cur = state.cur_player_started ? 0 : 1;
    if (cur == 1) other_shot = true;
    ShotRecord rec;
    rec.shooter = cur;
    rec.turn = turn;
    rec.turn_type = state.turn_type;
    rec.shot_required = rules::isShotRequired(state);
    const int balls_before = objectBallsInPlay(state.table);
    if (options.on_shot) {
      before = state;
      rec.state_before = &before;
    }
    const auto t0 = std::chrono::steady_clock::now();
    rules::GameShot shot = players[cur]->decide(state, options.noise, Clock::fromState(state));
    rec.think_seconds = secondsSince(t0);
    rec.decided = shot;
    if (options.clock_seconds > 0.0) shot.time_spent = rec.think_seconds;
    rules::ShotReport report;
    rules::GameShot executed;
    int attempt = 0;
    for (;; ++attempt) {
      executed = shot;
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
        shot = nextAttempt(options.retry.afterImpossible(attempt + 1), shot, *players[cur], state,
                           options);
        continue;
      }
      if (report.result == rules::ShotResult::kBadParams) {
        ++res.bad_params[cur];
        shot = concession();  // the server refuses the same shot again
        continue;
      }
      break;
    }
    ++res.shots[cur];
    rec.attempts = attempt + 1;
    rec.report = report;
    if (report.physics_executed && report.verdict.foul) ++res.fouls[cur];
    rec.object_balls_pocketed = std::max(0, balls_before - objectBallsInPlay(state.table));
    if (report.result == rules::ShotResult::kTimeout) {
      // The server ends the game for the opponent (spec §10.2 step 1).
      rec.timed_out = true;
      rec.game_over = true;
      res.winner = 1 - cur;
      res.end = GameEnd::kTimeLoss;
      rec.state_after = &state;
      if (options.on_shot) options.on_shot(rec);
      return res;
    }
    if (rules::isTerminal(state)) {
      const int winner = state.cur_player_started ? 0 : 1;
      res.winner = winner;
      res.end = executed.decision == rules::Decision::kConcede ? GameEnd::kConceded : GameEnd::kWon;
      res.off_break_win = from_break && winner == 0 && !other_shot;
      rec.game_over = true;
      rec.shooter_won = winner == cur;
      rec.kept_turn = rec.shooter_won;
    } else {
      rec.kept_turn = (state.cur_player_started ? 0 : 1) == cur;
    }
    rec.state_after = &state;
    if (options.on_shot && !options.on_shot(rec) && !rec.game_over) {
      res.end = GameEnd::kStopped;
      return res;
    }
  }
  return res;
}

}  // namespace

LocalGameResult playLocalGame(Player& breaker, Player& other, std::uint64_t seed,
                              const LocalGameOptions& options) {
  physics::Rng rng(seed);
  physics::Rng noise_rng(seed * 7919 + 17);
  rules::GameState state = rules::rackedState(options.game, rng);
  if (options.clock_seconds > 0.0) {
    state.time_left = options.clock_seconds;
    state.time_left_opp = options.clock_seconds;
  }
  Player* players[2] = {&breaker, &other};
  return playLoop(state, players, rng, noise_rng, true, options);
}

LocalGameResult playLocalGameFrom(const rules::GameState& start, Player& a, Player& b,
                                  std::uint64_t seed, const LocalGameOptions& options) {
  physics::Rng rng(seed);
  physics::Rng noise_rng(seed * 7919 + 17);
  Player* players[2] = {&a, &b};
  return playLoop(start, players, rng, noise_rng, false, options);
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
