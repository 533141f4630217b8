#include "server-sim/match_engine.h"

#include "physics/rng.h"

namespace ghostball::server {
namespace {

// The draw's generator, keyed by the match's secret (match_secret.h: never physics::mixSeed of
// a known seed, which anyone holding the records could mirror).
physics::Rng seeded(const MatchSetup& match, Draw draw, const GameInPlay& game) {
  return physics::Rng(drawSeed(match.secret, draw, game.game_no, game.seq, game.attempts));
}

// The answer and the game's fate for a completed rules run (no concession, no rules error).
void judge(SubmitStep& step, const GameInPlay& game, const MatchSetup& match,
           const rules::ShotReport& report, const rules::GameState& after) {
  const std::int64_t shooter = game.toMove();
  switch (report.result) {
    case rules::ShotResult::kBadParams:
      step.error =
          protocol::Error{protocol::ErrorCode::kBadShotParams, "Bad shot information received!"};
      return;
    case rules::ShotResult::kShotImpossible:
      step.status = protocol::SubmitStatus::kShotImpossibleResubmit;
      return;
    case rules::ShotResult::kTimeout:
      step.status = protocol::SubmitStatus::kTimeExpired;
      step.over = GameOver{game.opponentOf(shooter), rules::EndReason::kTime};
      return;
    case rules::ShotResult::kOk:
    case rules::ShotResult::kOkLostTurn: {
      const bool lost_turn = report.result == rules::ShotResult::kOkLostTurn;
      step.next_state = after;
      if (rules::isTerminal(after)) {
        // The current player of a TT_WIN state is the winner.
        const std::int64_t winner = after.cur_player_started ? game.player[0] : game.player[1];
        step.over = GameOver{winner, lost_turn ? rules::EndReason::kLost : rules::EndReason::kWon};
      } else if (match.mode == MatchMode::kWinOffBreak && lost_turn) {
        step.over = GameOver{std::nullopt, rules::EndReason::kOffBreakTest};
      }
      return;
    }
  }
}

}  // namespace

const char* matchModeName(MatchMode m) {
  return m == MatchMode::kWinOffBreak ? "win_off_break" : "normal";
}

std::optional<MatchMode> matchModeFromName(std::string_view s) {
  if (s == "normal") return MatchMode::kNormal;
  if (s == "win_off_break") return MatchMode::kWinOffBreak;
  return std::nullopt;
}

NewGame newGame(const MatchSetup& match, int game_no) {
  const bool agent1_breaks = match.mode == MatchMode::kWinOffBreak || game_no % 2 == 0;
  NewGame g;
  g.game_no = game_no;
  g.player[0] = agent1_breaks ? match.agent[0] : match.agent[1];
  g.player[1] = agent1_breaks ? match.agent[1] : match.agent[0];
  physics::Rng rng(drawSeed(match.secret, Draw::kRack, game_no, 0, 0));
  g.state = rules::rackedState(match.game, rng);
  g.state.time_left = g.state.time_left_opp = match.clock;
  return g;
}

const physics::Noise& noiseFor(const MatchSetup& match, const GameInPlay& game) {
  return game.toMove() == match.agent[0] ? match.noise[0] : match.noise[1];
}

SubmitStep submit(const MatchSetup& match, const GameInPlay& game, const rules::GameShot& shot,
                  double time_spent, physics::Simulator& sim) {
  SubmitStep step;
  ShotRecord& rec = step.record;
  rec.intended = shot;
  rec.time_spent_client = shot.time_spent;
  rec.time_spent = time_spent;
  rules::GameShot executed = shot;
  executed.time_spent = time_spent;
  if (shot.decision == rules::Decision::kConcede) {
    rec.result = "concede";
    step.over = GameOver{game.opponentOf(game.toMove()), rules::EndReason::kConceded};
    return step;
  }
  if (rules::isShotRequired(game.state)) {
    physics::Rng noise_rng = seeded(match, Draw::kNoise, game);
    noiseFor(match, game).apply(executed.params, noise_rng);
    rec.executed = executed.params;
  }
  rules::GameState after = game.state;
  physics::Rng rules_rng = seeded(match, Draw::kRules, game);
  rules::ExecuteOptions options;
  options.ruleset = match.ruleset;
  const rules::ShotReport report = rules::executeShot(after, executed, sim, rules_rng, options);
  if (report.physics_executed && report.physics_error == physics::ShotError::kNone)
    rec.summary = report.summary;
  rec.foul = report.verdict.foul;
  if (report.error != rules::RulesError::kNone) {
    rec.result = "rules_error";
    step.error = protocol::Error{protocol::ErrorCode::kInternalError,
                                 "the rules could not complete the shot"};
    return step;
  }
  rec.result = rules::shotResultName(report.result);
  judge(step, game, match, report, after);
  return step;
}

std::optional<GameOver> deadlinePassed(const GameInPlay& game, const PendingClock& clock,
                                       double unclaimed_grace_s) {
  const double time_left = game.state.time_left;
  const std::int64_t winner = game.opponentOf(game.toMove());
  if (clock.handed_out) {
    if (time_left != 0.0 && clock.seconds_since_ready > time_left)
      return GameOver{winner, rules::EndReason::kTime};
    return std::nullopt;
  }
  if (clock.seconds_since_ready >= unclaimed_grace_s + std::max(0.0, time_left))
    return GameOver{winner, rules::EndReason::kCrashed};
  return std::nullopt;
}

std::vector<std::pair<std::int64_t, protocol::GameEnded>> endedNotices(const GameInPlay& game,
                                                                       const GameOver& over) {
  std::vector<std::pair<std::int64_t, protocol::GameEnded>> out;
  for (const std::int64_t player : game.player)
    out.emplace_back(
        player, protocol::GameEnded{game.id, over.winner && *over.winner == player, over.reason});
  return out;
}

}  // namespace ghostball::server
