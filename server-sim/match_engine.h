// The match engine: the game rules of a tournament match as pure functions of the match, the
// game in play and a submission — FastFiz's server (spec §14) without sockets, SQL, threads or
// a clock of its own. The server (server.h) keeps the games in memory, times them and writes
// what a step returns to the records (game_store.h); tests drive the same functions directly.
//
//  * a match is N games between two agents; game k is broken by agent1 when k is even, agent2
//    when odd (win_off_break: agent1 breaks every game, and a lost turn ends the game with no
//    winner, the thesis's off-break test against a partner that never shoots);
//  * noise (the current player's, seeded by the match's secret keyed over game, state and
//    attempt: match_secret.h) is applied only when the state requires a shot; intended and
//    executed parameters are both recorded;
//  * SR_SHOT_IMPOSSIBLE and SR_BAD_PARAMS keep nothing: the same state stays pending (the next
//    attempt draws fresh noise); SR_TIMEOUT loses on time; a concession ends the game at once.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "physics/events.h"
#include "physics/noise.h"
#include "physics/shot_params.h"
#include "physics/simulator.h"
#include "protocol/errors.h"
#include "protocol/messages.h"
#include "rules/game.h"
#include "rules/game_state.h"
#include "rules/names.h"
#include "server-sim/match_secret.h"

namespace ghostball::server {

enum class MatchMode : std::uint8_t { kNormal = 0, kWinOffBreak = 1 };
const char* matchModeName(MatchMode m);
std::optional<MatchMode> matchModeFromName(std::string_view s);

struct MatchSetup {
  std::int64_t id = 0;
  std::int64_t agent[2] = {0, 0};  // agent1, agent2
  int games = 0;
  rules::GameType game = rules::GameType::kEightBall;
  rules::Ruleset ruleset = rules::Ruleset::kFastFiz;  // 8-ball only
  physics::Noise noise[2];                            // agent1's, agent2's
  double clock = 0.0;                                 // s per player per game; 0: no limit
  MatchMode mode = MatchMode::kNormal;
  MatchSecret secret{};  // seeds every rack and noise draw (match_secret.h)
};

// A game being played, as the records hold it: its last state and how many submissions that
// state has seen (which seeds the next one's noise).
struct GameInPlay {
  std::int64_t id = 0;
  std::int64_t match_id = 0;
  int game_no = 0;
  std::int64_t player[2] = {0, 0};  // player[0] broke ("player A")
  rules::GameState state;
  std::int64_t state_id = 0;  // the records' id of `state`
  int seq = 0;                // its index in the game
  int attempts = 0;           // submissions on this state so far

  std::int64_t toMove() const { return state.cur_player_started ? player[0] : player[1]; }
  std::int64_t opponentOf(std::int64_t agent) const {
    return agent == player[0] ? player[1] : player[0];
  }
};

// Game `game_no` of the match: who breaks, and the racked state with the match's clocks.
struct NewGame {
  int game_no = 0;
  std::int64_t player[2] = {0, 0};
  rules::GameState state;
};
NewGame newGame(const MatchSetup& match, int game_no);

// The noise of the player to move in `game`.
const physics::Noise& noiseFor(const MatchSetup& match, const GameInPlay& game);

// How a game ended; winner nullopt: nobody (the off-break test).
struct GameOver {
  std::optional<std::int64_t> winner;
  rules::EndReason reason = rules::EndReason::kNone;
};

// One submission as the records keep it (the shots table).
struct ShotRecord {
  rules::GameShot intended;                     // as submitted
  std::optional<physics::ShotParams> executed;  // after noise; set when the state required a shot
  double time_spent_client = 0.0;               // s, the agent's own figure (recorded only)
  double time_spent = 0.0;                      // s, the server's measurement (charged)
  std::string_view result;                      // rules::shotResultName, "concede" or "rules_error"
  bool foul = false;
  std::optional<physics::ShotSummary> summary;  // when the physics ran
};

// What one submission does to its game.
struct SubmitStep {
  ShotRecord record;                           // always written
  std::optional<rules::GameState> next_state;  // a new state to record (seq + 1)
  std::optional<GameOver> over;                // the game ends (after next_state, if any)
  protocol::SubmitStatus status = protocol::SubmitStatus::kAccepted;
  std::optional<protocol::Error> error;  // the answer is this error instead of `status`
};

// The step: `shot` submitted by the player to move on `game`'s pending state, charged
// `time_spent` seconds. Deterministic in (match.secret, game, attempt); `sim` is scratch space.
SubmitStep submit(const MatchSetup& match, const GameInPlay& game, const rules::GameShot& shot,
                  double time_spent, physics::Simulator& sim);

// Whether a pending state's deadline has passed. The clock runs from the moment the state was
// ready (recorded and announced), as a chess clock does, whoever read it and whenever the
// shooter asked: the shooter, having collected it, overran its clock (kTime), or nobody collected
// it within its clock plus `unclaimed_grace_s` (kCrashed, FastFiz's rule, spec §14). Seconds are
// measured by the caller; nullopt: not yet.
struct PendingClock {
  bool handed_out = false;  // the shooter has collected the state (get_shot or a submission)
  double seconds_since_ready = 0.0;
};
std::optional<GameOver> deadlinePassed(const GameInPlay& game, const PendingClock& clock,
                                       double unclaimed_grace_s);

// The game_ended notice for each of the game's players.
std::vector<std::pair<std::int64_t, protocol::GameEnded>> endedNotices(const GameInPlay& game,
                                                                       const GameOver& over);

}  // namespace ghostball::server
