#include "rules/game.h"

#include <utility>

#include "physics/rack.h"
#include "rules/detail.h"
#include "rules/eight_ball.h"
#include "rules/nine_ball.h"

namespace ghostball::rules {

namespace detail {

void placeCue(physics::TableState& table, double x, double y) {
  if (!table.setBall(physics::kCueBall, physics::BallState::kStationary, {x, y})) return;
  physics::Ball* cue = table.find(physics::kCueBall);
  cue->vel = {};
  cue->spin = {};
}

physics::BallState stateOf(const physics::TableState& table, physics::BallId id) {
  const physics::Ball* b = table.find(id);
  return b ? b->state : physics::BallState::kNotInPlay;
}

bool groupCleared(const physics::TableState& table, bool solids) {
  const physics::BallId first = solids ? 1 : 9;
  for (physics::BallId id = first; id < first + 7; ++id) {
    if (!physics::isPocketed(stateOf(table, id))) return false;
  }
  return true;
}

}  // namespace detail

bool isTerminal(const GameState& s) {
  return s.turn_type == TurnType::kReserved || s.turn_type == TurnType::kWin;
}

bool isPositionRequired(const GameState& s) {
  switch (s.turn_type) {
    case TurnType::kBreak:
    case TurnType::kBallInHand:
      return true;
    case TurnType::kBehindLine:
      return s.game_type == GameType::kEightBall;
    default:
      return false;
  }
}

bool isDecisionTurnType(GameType g, TurnType t) {
  if (g == GameType::kNineBall) return t == TurnType::kNineBallPushOut;
  return t == TurnType::kEightBallFoulOnBreak || t == TurnType::kEightBallPocketedOnBreak;
}

bool isShotRequired(const GameState& s) {
  return !isTerminal(s) && !isDecisionTurnType(s.game_type, s.turn_type);
}

bool isDecisionAllowed(const GameState& s) {
  return !isShotRequired(s) && !isTerminal(s);
}

bool isLegalTurnType(GameType g, TurnType t) {
  switch (t) {
    case TurnType::kNormal:
    case TurnType::kBallInHand:
    case TurnType::kBreak:
    case TurnType::kWin:
      return true;
    case TurnType::kReserved:  // terminal, but neither FastFiz parser accepts it
      return false;
    case TurnType::kBehindLine:
    case TurnType::kEightBallFoulOnBreak:
    case TurnType::kEightBallPocketedOnBreak:
      return g == GameType::kEightBall;
    case TurnType::kNineBallFirstShot:
    case TurnType::kNineBallPushOut:
      return g == GameType::kNineBall;
  }
  return false;
}

void switchSides(GameState& s) {
  const double outgoing = s.time_left;
  s.time_left = s.time_left_opp;
  s.time_left_opp = static_cast<double>(static_cast<int>(outgoing));  // FastFiz's (int)
  s.cur_player_started = !s.cur_player_started;
  s.solids = !s.solids;
  if (s.game_type == GameType::kNineBall) std::swap(s.fouls, s.fouls_opp);
}

GameState rackedState(GameType game, physics::Rng& rng) {
  GameState s;
  s.game_type = game;
  s.turn_type = TurnType::kBreak;
  s.table = game == GameType::kNineBall ? physics::rackNineBall(rng) : physics::rackEightBall(rng);
  return s;
}

ShotReport prepareShot(GameState& state, const GameShot& shot, Ruleset ruleset, physics::Rng& rng) {
  // §10.2 step 1: every submission is charged, decisions and bad parameters included.
  if (shot.time_spent != 0.0 && state.time_left != 0.0) {
    state.time_left -= shot.time_spent;
    if (state.time_left < 0.0) return detail::finished(ShotResult::kTimeout);
  }
  if (shot.decision == Decision::kConcede) {
    switchSides(state);
    state.turn_type = TurnType::kWin;  // the opponent, now current, has won
    return detail::finished(ShotResult::kOkLostTurn);
  }
  if (state.game_type == GameType::kNineBall) return nine_ball::prepare(state, shot);
  return eight_ball::prepare(state, shot, ruleset, rng);
}

Verdict judgeShot(const GameState& placed, const GameShot& shot,
                  const physics::ShotSummary& summary, const physics::TableState& post,
                  Ruleset ruleset) {
  if (placed.game_type == GameType::kNineBall) return nine_ball::judge(placed, shot, summary, post);
  return eight_ball::judge(placed, shot, summary, post, ruleset);
}

RulesError applyVerdict(GameState& state, const Verdict& v, const physics::TableState& post,
                        physics::Rng* rng) {
  state.table = post;
  RulesError error = RulesError::kNone;
  if (v.respot != physics::kUnknownBall) {
    switch (physics::spotBall(state.table, v.respot, rng)) {
      case physics::SpotError::kNone:
        break;
      case physics::SpotError::kOutOfBounds:
        error = RulesError::kSpotOutOfBounds;
        break;
      case physics::SpotError::kCouldNotSpot:
        error = RulesError::kCouldNotSpot;
        break;
    }
    if (error != RulesError::kNone) return error;
  }
  state.open_table = v.open_table;
  state.solids = v.shooter_solids;
  state.fouls = v.shooter_fouls;
  if (v.switch_sides) switchSides(state);
  state.turn_type = v.turn_type;
  return error;
}

ShotReport executeShot(GameState& state, const GameShot& shot, physics::Simulator& sim,
                       physics::Rng& rng, const ExecuteOptions& options) {
  const physics::TableState unplaced = state.table;
  ShotReport report = prepareShot(state, shot, options.ruleset, rng);
  if (options.tables) options.tables->placed = options.tables->post_physics = state.table;
  if (!report.needs_physics) return report;
  report.needs_physics = false;

  // The physics runs on a copy, so `state` keeps the placed pre-shot table for the judge
  // (object balls do not move before the first contact; the BCA head-string test uses that).
  physics::TableState table = state.table;
  if (options.log) options.log->clear();
  const physics::ShotOutcome out = sim.simulate(table, shot.params, options.log);
  report.physics_executed = true;
  report.physics_error = out.error;
  report.precondition_bits = out.precondition_bits;
  if (options.tables) options.tables->post_physics = table;
  if (!out.ok()) {
    // FastFiz leaves the cue placed and the balls possibly partly simulated (§16.6).
    state.table = options.on_impossible == FailureState::kFastFiz ? table : unplaced;
    report.result = ShotResult::kShotImpossible;
    return report;
  }
  report.summary = out.summary;
  report.verdict = judgeShot(state, shot, out.summary, table, options.ruleset);
  report.error = applyVerdict(state, report.verdict, table, &rng);
  report.result = report.verdict.result;
  return report;
}

}  // namespace ghostball::rules
