// The referee: FastFiz's GameState::executeShot (spec §10) for 8-ball and 9-ball, plus the
// `bca` ruleset for 8-ball (docs/rules.md). No I/O, no exceptions, no heap.
//
// A submission goes through three stages, which callers may also run one by one:
//   1. prepareShot   time charging, concession, the decision turn types, parameter checks and
//                    the cue placement (spec §10.2 steps 1–3);
//   2. the physics   physics::Simulator::simulate on state.table (step 4);
//   3. judgeShot     a pure function of (placed state, shot, shot summary, post-physics table)
//                    that decides the result (§10.3–10.5); applyVerdict writes it into the state.
// executeShot runs all three and reports everything a caller keeps of a submission (the
// records' summary, the viewer's tables and events): the server, the viewer's replay, the
// in-process games and the planner's decisions all go through it. The planner's Monte-Carlo
// samples call judgeShot alone: it takes no generator, allocates nothing and copies no table.
#pragma once

#include <cstdint>

#include "physics/events.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "physics/table_state.h"
#include "rules/game_state.h"

namespace ghostball::rules {

// --- Predicates (spec §10.1) ---
bool isTerminal(const GameState& s);          // TT_RESERVED or TT_WIN (current player won)
bool isPositionRequired(const GameState& s);  // the cue ball is placed by the shooter
bool isShotRequired(const GameState& s);      // not terminal, not a decision turn type
bool isDecisionAllowed(const GameState& s);   // not shot required and not terminal
bool isDecisionTurnType(GameType g, TurnType t);
bool isLegalTurnType(GameType g, TurnType t);  // what FastFiz's parser accepts for the game
// The current player is "player A" (the one who broke first).
inline bool currentPlayerIsA(const GameState& s) {
  return s.cur_player_started;
}

// FastFiz's side switch: the clocks swap with the outgoing player's time truncated towards zero
// to whole seconds, curPlayerStarted and solids flip. 9-ball also swaps the foul counters.
void switchSides(GameState& s);

// GameState::RackedState: TT_BREAK, clocks 0/0, player A to break, open table, solids = 1,
// the dithered rack. FastFiz only supports 8-ball here; the 9-ball version is ours (same
// conventions, fouls 0/0, the 9-ball diamond).
GameState rackedState(GameType game, physics::Rng& rng);

// Failures FastFiz signals by throwing a C string rather than by a ShotResult.
enum class RulesError : std::uint8_t {
  kNone = 0,
  kNoCase,  // a shot on a state with no shot case: "No case in preProcess of EightBallState"
  kSpotOutOfBounds,  // spotting failed: "Could not spot ball, ball out of bounds"
  kCouldNotSpot,     // spotting failed: "Could not spot ball"
};

// What judgeShot decided about an executed shot. Everything is from the shooter's side.
struct Verdict {
  ShotResult result = ShotResult::kOk;     // kOkLostTurn iff switch_sides
  TurnType turn_type = TurnType::kNormal;  // the next turn type
  bool switch_sides = false;
  bool open_table = true;      // after the shot (8-ball)
  bool shooter_solids = true;  // the shooter's group after the shot (8-ball, closed table)
  bool foul = false;
  bool legal_pocket = false;  // the shot earned another visit by pocketing (8-ball called)
  bool game_over = false;     // turn_type == TT_WIN
  bool shooter_wins = false;  // game_over and the shooter is the winner
  physics::BallId respot = physics::kUnknownBall;  // ball to spot on the foot spot, if any
  std::int8_t shooter_fouls = 0;  // 9-ball: the shooter's consecutive fouls after the shot
};

// Outcome of a whole submission.
struct ShotReport {
  ShotResult result = ShotResult::kOk;
  RulesError error = RulesError::kNone;  // when set, `result` is meaningless (FastFiz threw)
  bool needs_physics = false;            // prepareShot: the shot must now be simulated
  bool physics_executed = false;         // the simulator ran (successfully or not)
  physics::ShotError physics_error = physics::ShotError::kNone;
  std::uint32_t precondition_bits = 0;
  Verdict verdict;               // valid when the physics ran without error
  physics::ShotSummary summary;  // likewise: pocketed balls, first ball hit, rails, duration
  bool simulated() const { return physics_executed && physics_error == physics::ShotError::kNone; }
};

// The tables around the physics, for a caller that draws or replays the shot.
struct ShotTables {
  physics::TableState placed;        // after stage 1: the cue placed, just before the strike
  physics::TableState post_physics;  // after the physics, before the rules re-spot anything
};

// What the state holds after SR_SHOT_IMPOSSIBLE. FastFiz leaves the cue placed and the balls
// possibly partly simulated (spec §16.6), and its server rolls that back. By default we roll the
// table back (the time charged in step 1 stays charged); kFastFiz reproduces FastFiz's object
// exactly, which is what the fixtures' state_after records.
enum class FailureState : std::uint8_t { kRollBack = 0, kFastFiz = 1 };

struct ExecuteOptions {
  Ruleset ruleset = Ruleset::kFastFiz;  // 8-ball only; 9-ball has one ruleset
  physics::EventLog* log = nullptr;     // receives the shot's events when given
  ShotTables* tables = nullptr;         // receives the tables around the physics when given
  FailureState on_impossible = FailureState::kRollBack;
};

// The whole of FastFiz's GameState::executeShot. The shot's parameters are used as given
// (the server applies noise beforehand, spec §11). `rng` feeds re-racks and re-spotting.
ShotReport executeShot(GameState& state, const GameShot& shot, physics::Simulator& sim,
                       physics::Rng& rng, const ExecuteOptions& options = {});

// Stage 1. Returns a report with needs_physics set when the cue is placed (if required) and
// the shot is to be simulated on state.table; otherwise the submission is finished and
// `state` is final.
ShotReport prepareShot(GameState& state, const GameShot& shot, Ruleset ruleset, physics::Rng& rng);

// Stage 3, pure. `placed` is the state prepareShot left (cue placed, time charged), `post` the
// table after the physics. Needs only the summary, never the event list.
Verdict judgeShot(const GameState& placed, const GameShot& shot,
                  const physics::ShotSummary& summary, const physics::TableState& post,
                  Ruleset ruleset = Ruleset::kFastFiz);

// Writes a verdict into `state` (which holds the placed pre-shot state): the post-physics table,
// re-spotting (dithered with `rng`, or undithered when it is null), groups, side switch, turn
// type and foul counters. Returns kNone or the spotting failure (the state is then as FastFiz
// leaves it when it throws: the table updated, the ball where the last try put it).
RulesError applyVerdict(GameState& state, const Verdict& verdict, const physics::TableState& post,
                        physics::Rng* rng);

}  // namespace ghostball::rules
