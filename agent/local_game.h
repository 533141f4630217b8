// Games between two players in process, with no network: the referee (rules::executeShot),
// the physics and the server's noise model (noise applied to the submitted parameters when the
// state requires a shot, spec §11) and the agents' RetryPolicy after an impossible or refused
// shot. For offline measurement and tests.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "agent/player.h"
#include "agent/retry_policy.h"
#include "physics/noise.h"
#include "rules/game.h"
#include "rules/game_state.h"

namespace ghostball::agent {

// One decided turn as the loop executed it, handed to LocalGameOptions::on_shot (issue 8's
// evaluation counts shots, streaks and decision times from these).
struct ShotRecord {
  int shooter = 0;  // 0: player A (the breaker of a racked game), 1: the other
  int turn = 0;     // index of the decided turn in the game, from 0
  rules::TurnType turn_type = rules::TurnType::kBreak;  // before the shot
  bool shot_required = true;                            // false: a decision turn
  rules::GameShot decided;        // what the player answered (before noise, before any concession)
  rules::ShotReport report;       // of the last submission of the turn
  int attempts = 1;               // submissions (resubmissions of impossible shots included)
  double think_seconds = 0.0;     // s, wall time spent in decide()
  int object_balls_pocketed = 0;  // object balls in play before the turn and not after
  bool kept_turn = false;         // the shooter is to play again, or won the game
  bool game_over = false;
  bool shooter_won = false;
  bool timed_out = false;  // the submission overran the shooter's clock (SR_TIMEOUT)
  const rules::GameState* state_before = nullptr;  // the state the player decided on; valid in
                                                   // on_shot only (copied only when on_shot is set)
  const rules::GameState* state_after = nullptr;   // the state after the turn; valid in on_shot
};

struct LocalGameOptions {
  rules::GameType game = rules::GameType::kEightBall;
  rules::Ruleset ruleset = rules::Ruleset::kFastFiz;
  physics::Noise noise = physics::Noise::fastfiz(1.0);
  int max_shots = 400;  // submissions per game before it is called a draw
  RetryPolicy retry;    // after SR_SHOT_IMPOSSIBLE and SR_BAD_PARAMS, as the agents do
  // s per player per game, as the server's clock: when > 0 the racked state starts with it, the
  // wall time of each decide() is charged as the submission's time_spent and an overrun loses
  // the game (GameEnd::kTimeLoss). 0: no clock (the state's clocks are left alone, nothing is
  // charged beyond what the player writes into time_spent).
  double clock_seconds = 0.0;
  // Called after every decided turn; returning false ends the game there (GameEnd::kStopped).
  std::function<bool(const ShotRecord&)> on_shot;
};

// kTimeLoss: the shooter overran its clock (the opponent wins). kStopped: on_shot ended the game.
enum class GameEnd : std::uint8_t { kWon, kConceded, kDraw, kRulesError, kTimeLoss, kStopped };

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

// A game from a given non-terminal state: `a` plays player A's turns (cur_player_started), `b`
// the others; results are indexed the same way (0: A). The state's clocks are used as they are
// (options.clock_seconds only sets the clocks of a racked state). off_break_win stays false.
LocalGameResult playLocalGameFrom(const rules::GameState& start, Player& a, Player& b,
                                  std::uint64_t seed, const LocalGameOptions& options = {});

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
