#include "rules/nine_ball.h"

#include "physics/constants.h"
#include "rules/detail.h"

namespace ghostball::rules::nine_ball {

using physics::BallId;
using physics::kCueBall;
using physics::kUnknownBall;

namespace {
constexpr BallId kNineBall = 9;
constexpr int kFoulsToLose = 3;
}  // namespace

BallId lowestBall(const physics::TableState& table) {
  BallId lowest = kUnknownBall;
  for (const physics::Ball& b : table) {
    if (b.id == kCueBall || !physics::isInPlay(b.state)) continue;
    if (b.id < lowest) lowest = b.id;
  }
  return lowest;
}

ShotReport prepare(GameState& state, const GameShot& shot) {
  switch (state.turn_type) {
    case TurnType::kNineBallPushOut:  // the incoming player answers the push-out
      switch (shot.decision) {
        case Decision::kKeepShooting:
          state.turn_type = TurnType::kNormal;
          return detail::finished(ShotResult::kOk);
        case Decision::kNineBallPushOut:  // hand the table back to the player who pushed
          switchSides(state);
          state.turn_type = TurnType::kNormal;
          return detail::finished(ShotResult::kOkLostTurn);
        default:
          return detail::finished(ShotResult::kBadParams);
      }
    case TurnType::kBreak:
      if (shot.cue_y < physics::kHeadStringY) return detail::finished(ShotResult::kBadParams);
      detail::placeCue(state.table, shot.cue_x, shot.cue_y);
      break;
    case TurnType::kBallInHand:
      detail::placeCue(state.table, shot.cue_x, shot.cue_y);
      break;
    case TurnType::kNormal:
    case TurnType::kNineBallFirstShot:
      break;
    default:
      return detail::failed(RulesError::kNoCase);
  }
  return detail::physicsNeeded();
}

Verdict judge(const GameState& placed, const GameShot& shot, const physics::ShotSummary& sum,
              const physics::TableState& post) {
  (void)post;
  const bool is_break = placed.turn_type == TurnType::kBreak;
  const bool push_out =
      placed.turn_type == TurnType::kNineBallFirstShot && shot.decision == Decision::kNineBallPushOut;
  const BallId lowest = lowestBall(placed.table);
  bool pocketed = false;
  bool nine = false;
  for (int k = 0; k < sum.num_pocketed; ++k) {
    const BallId id = sum.pocketed[k].ball;
    if (id == kCueBall) continue;
    pocketed = true;
    if (id == kNineBall) nine = true;
  }
  const bool rails_ok =
      is_break ? sum.object_rail_contacts >= 4 : sum.rail_contacts_after_first_contact >= 1;
  const bool foul = sum.scratch || (!push_out && (sum.firstBallHit() != lowest ||
                                                  (!rails_ok && !pocketed)));

  Verdict v;
  v.open_table = placed.open_table;
  v.shooter_solids = placed.solids;
  v.foul = foul;
  const TurnType next = is_break ? TurnType::kNineBallFirstShot : TurnType::kNormal;
  if (foul) {
    v.shooter_fouls = static_cast<std::int8_t>(placed.fouls + 1);
    v.switch_sides = true;
    if (v.shooter_fouls >= kFoulsToLose) {
      v.turn_type = TurnType::kWin;  // the opponent wins on the third consecutive foul
    } else {
      v.turn_type = TurnType::kBallInHand;
      if (nine) v.respot = kNineBall;
    }
  } else {
    v.shooter_fouls = 0;
    if (push_out) {
      v.switch_sides = true;
      v.turn_type = TurnType::kNineBallPushOut;
      if (nine) v.respot = kNineBall;
    } else if (nine) {
      v.turn_type = TurnType::kWin;
      v.legal_pocket = true;
    } else if (pocketed) {
      v.turn_type = next;
      v.legal_pocket = true;
    } else {
      v.switch_sides = true;
      v.turn_type = next;
    }
  }
  v.result = v.switch_sides ? ShotResult::kOkLostTurn : ShotResult::kOk;
  v.game_over = v.turn_type == TurnType::kWin;
  v.shooter_wins = v.game_over && !v.switch_sides;
  return v;
}

}  // namespace ghostball::rules::nine_ball
