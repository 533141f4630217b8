// Games between two players in process, with no network: the referee (rules::executeShot),
// the physics and the server's noise model (noise applied to the submitted parameters when the
// state requires a shot, spec §11), FastFiz's resubmission rule (an impossible shot may be
// resubmitted; after 10 retries the player concedes). For offline measurement and tests.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "agent/player.h"
#include "physics/noise.h"
#include "rules/game_state.h"

namespace ghostball::agent {

struct LocalGameOptions {
  rules::GameType game = rules::GameType::kEightBall;
  rules::Ruleset ruleset = rules::Ruleset::kFastFiz;
  physics::Noise noise = physics::Noise::fastfiz(1.0);
  int max_shots = 400;   // submissions per game before it is called a draw
  int max_retries = 10;  // resubmissions of an impossible or refused shot, then a concession
};

enum class GameEnd : std::uint8_t { kWon, kConceded, kDraw, kRulesError };

struct LocalGameResult {
  int winner = -1;  // 0: the player who broke, 1: the other, -1: draw / error
  GameEnd end = GameEnd::kDraw;
  int shots[2] = {0, 0};  // executed submissions (decisions included) per player
  int fouls[2] = {0, 0};
  int impossible[2] = {0, 0};  // SR_SHOT_IMPOSSIBLE after noise
  int bad_params[2] = {0, 0};  // SR_BAD_PARAMS (a player bug)
  bool off_break_win = false;  // the breaker won without the opponent ever shooting
};

// One game: `breaker` breaks. `seed` drives the rack, the noise and re-spotting.
LocalGameResult playLocalGame(Player& breaker, Player& other, std::uint64_t seed,
                              const LocalGameOptions& options = {});

struct LocalMatchResult {
  int games = 0;
  int wins[2] = {0, 0};  // per player of the match (p1, p2)
  int draws = 0;
  int off_break_wins[2] = {0, 0};
  int shots[2] = {0, 0};
  int fouls[2] = {0, 0};
  int bad_params[2] = {0, 0};
};

// N games, breaks alternating (p1 breaks game 0), seeds seed, seed+1, ...
LocalMatchResult playLocalMatch(Player& p1, Player& p2, int games, std::uint64_t seed,
                                const LocalGameOptions& options = {});

}  // namespace ghostball::agent
