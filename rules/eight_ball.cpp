#include "rules/eight_ball.h"

#include "physics/constants.h"
#include "physics/rack.h"
#include "rules/bca.h"
#include "rules/detail.h"

namespace ghostball::rules::eight_ball {

namespace {

using physics::BallId;
using physics::kCueBall;
using physics::kEightBall;
using physics::kHeadStringY;
using physics::kUnknownBall;

void rerack(GameState& state, physics::Rng& rng) {
  state.table = physics::rackEightBall(rng);
  state.turn_type = TurnType::kBreak;
}

// §10.3. FastFiz counts every rail event (cue ball included); bca counts the distinct object
// balls that reached a cushion, as the rule is written.
Verdict judgeBreak(const physics::ShotSummary& sum, Ruleset ruleset) {
  int pocketed = 0;
  bool eight = false;
  for (int k = 0; k < sum.num_pocketed; ++k) {
    const BallId id = sum.pocketed[k].ball;
    if (id == kCueBall) continue;
    ++pocketed;
    if (id == kEightBall) eight = true;
  }
  const bool scratch = sum.scratch;
  const int rails = ruleset == Ruleset::kBca ? sum.objectBallsOnRails() : sum.rail_contacts;

  Verdict v;
  v.open_table = true;
  if (eight) {
    v.turn_type = TurnType::kEightBallPocketedOnBreak;
    v.respot = kEightBall;
    v.switch_sides = scratch;
    v.foul = scratch;
  } else if (scratch) {
    v.turn_type = TurnType::kBehindLine;
    v.switch_sides = true;
    v.foul = true;
  } else if (rails >= 4 || pocketed >= 1) {
    v.turn_type = TurnType::kNormal;
    v.legal_pocket = pocketed >= 1;
  } else {
    v.turn_type = TurnType::kEightBallFoulOnBreak;
    v.switch_sides = true;
    v.foul = true;
  }
  return v;
}

// §10.4, FastFiz exactly: the pocketed balls are walked in order, as its event walk does.
Verdict judgeFastFiz(const GameState& s, const GameShot& shot, const physics::ShotSummary& sum,
                     const physics::TableState& post) {
  const bool open = s.open_table;
  const bool solids = s.solids;
  // "all_sunk": the shooter's group is down in the post-shot table; any group ball pocketed
  // during the shot resets it, so it ends up meaning "cleared before this shot".
  bool all_sunk = !open && detail::groupCleared(post, solids);
  bool legal_pocket = false;
  bool eight = false;
  for (int k = 0; k < sum.num_pocketed; ++k) {
    const BallId id = sum.pocketed[k].ball;
    const bool as_called = id == shot.ball && sum.pocketed[k].pocket == shot.pocket;
    if (detail::isSolid(id)) {
      if (solids) all_sunk = false;
      if (as_called && (open || solids)) legal_pocket = true;
    } else if (id == kEightBall) {
      eight = true;
      if (all_sunk && as_called) legal_pocket = true;
    } else if (detail::isStripe(id)) {
      if (!solids) all_sunk = false;
      if (as_called && (open || !solids)) legal_pocket = true;
    }
  }
  const bool scratch = sum.scratch;
  const bool rail = sum.rail_contacts_after_first_contact > 0;
  const BallId first = sum.firstBallHit();
  // Inverted in FastFiz (§16.9): "past" is set by an event that still has the ball behind.
  const bool past_head_string = sum.max_ball1_y_to_first_contact > kHeadStringY;

  bool foul = first == kUnknownBall;
  if (!rail && !legal_pocket) foul = true;
  if (s.turn_type == TurnType::kBehindLine && !past_head_string) foul = true;
  if (!open && !all_sunk && !detail::inGroup(first, solids)) foul = true;
  if (all_sunk && first != kEightBall) foul = true;

  Verdict v;
  v.open_table = open;
  v.shooter_solids = solids;
  v.foul = foul;
  v.legal_pocket = legal_pocket && !foul;
  if (eight) {
    v.turn_type = TurnType::kWin;
    v.switch_sides = !all_sunk || scratch || foul;
    v.game_over = true;
    v.shooter_wins = !v.switch_sides;
  } else if (scratch || foul) {
    v.turn_type = TurnType::kBallInHand;
    v.switch_sides = true;
  } else if (legal_pocket) {
    v.turn_type = TurnType::kNormal;
    if (open) {
      v.open_table = false;
      v.shooter_solids = shot.ball < kEightBall;
    }
  } else {
    v.turn_type = TurnType::kNormal;
    v.switch_sides = true;
  }
  return v;
}

// §10.4 with the bca differences (docs/rules.md).
Verdict judgeBca(const GameState& s, const GameShot& shot, const physics::ShotSummary& sum) {
  const bool open = s.open_table;
  const bool solids = s.solids;
  const bool cleared = !open && detail::groupCleared(s.table, solids);  // before the shot
  const bool safety = bca::isSafetyCall(shot);
  bool called_made = false;
  bool eight = false;
  bool any_object = false;
  bool foreign = false;  // a ball not of the shooter's group (closed table, 8 aside)
  BallId first_object = kUnknownBall;  // first object ball other than the 8 to drop
  for (int k = 0; k < sum.num_pocketed; ++k) {
    const BallId id = sum.pocketed[k].ball;
    if (id == kCueBall) continue;
    any_object = true;
    if (id == shot.ball && sum.pocketed[k].pocket == shot.pocket && !safety) called_made = true;
    if (id == kEightBall) {
      eight = true;
      continue;
    }
    if (first_object == kUnknownBall) first_object = id;
    if (!open && !detail::inGroup(id, solids)) foreign = true;
  }
  const bool scratch = sum.scratch;
  const bool rail = sum.rail_contacts_after_first_contact > 0;
  const BallId first = sum.firstBallHit();

  bool foul = first == kUnknownBall || scratch;
  if (!rail && !any_object) foul = true;
  if (s.turn_type == TurnType::kBehindLine && !bca::headStringRespected(s.table, sum)) foul = true;
  if (open && first == kEightBall) foul = true;
  if (!open && !cleared && !detail::inGroup(first, solids)) foul = true;
  if (cleared && first != kEightBall) foul = true;
  if (foreign) foul = true;

  Verdict v;
  v.open_table = open;
  v.shooter_solids = solids;
  v.foul = foul;
  if (eight) {
    v.turn_type = TurnType::kWin;
    const bool won = cleared && shot.ball == kEightBall && called_made && !foul;
    v.switch_sides = !won;
    v.game_over = true;
    v.shooter_wins = won;
    v.legal_pocket = won;
  } else if (foul) {
    v.turn_type = TurnType::kBallInHand;
    v.switch_sides = true;
  } else if (called_made) {
    v.turn_type = TurnType::kNormal;
    v.legal_pocket = true;
    if (open) {
      v.open_table = false;
      v.shooter_solids = detail::isSolid(first_object);
    }
  } else {
    v.turn_type = TurnType::kNormal;
    v.switch_sides = true;
  }
  return v;
}

}  // namespace

ShotReport prepare(GameState& state, const GameShot& shot, Ruleset ruleset, physics::Rng& rng) {
  const bool bca = ruleset == Ruleset::kBca;
  bool place = false;
  switch (state.turn_type) {
    case TurnType::kEightBallFoulOnBreak:
      switch (shot.decision) {
        case Decision::kEightBallRerackOppShoot:
          switchSides(state);
          rerack(state, rng);
          return detail::finished(ShotResult::kOkLostTurn);
        case Decision::kRerack:
          rerack(state, rng);
          return detail::finished(ShotResult::kOk);
        case Decision::kKeepShooting:
          state.turn_type = TurnType::kBehindLine;
          return detail::finished(ShotResult::kOk);
        default:
          return detail::finished(ShotResult::kBadParams);
      }
    case TurnType::kEightBallPocketedOnBreak:
      switch (shot.decision) {
        case Decision::kRerack:
          rerack(state, rng);
          return detail::finished(ShotResult::kOk);
        case Decision::kKeepShooting:
          state.turn_type = physics::isInPlay(detail::stateOf(state.table, kCueBall))
                                ? TurnType::kNormal
                                : TurnType::kBehindLine;
          return detail::finished(ShotResult::kOk);
        default:
          return detail::finished(ShotResult::kBadParams);
      }
    case TurnType::kBreak:
    case TurnType::kBehindLine:
      if (shot.cue_y < kHeadStringY) return detail::finished(ShotResult::kBadParams);
      if (bca && !bca::validCuePlacement(state.table, shot.cue_x, shot.cue_y, true)) {
        return detail::finished(ShotResult::kBadParams);
      }
      place = true;
      break;
    case TurnType::kBallInHand:
      if (bca && !bca::validCuePlacement(state.table, shot.cue_x, shot.cue_y, false)) {
        return detail::finished(ShotResult::kBadParams);
      }
      place = true;
      break;
    case TurnType::kNormal:
      break;
    default:  // TT_WIN, TT_RESERVED and the 9-ball types: FastFiz throws
      return detail::failed(RulesError::kNoCase);
  }
  if (state.turn_type != TurnType::kBreak) {
    const int pocket = static_cast<int>(shot.pocket);
    if (shot.ball < 0 || shot.ball > kUnknownBall || pocket < 0 || pocket > 6) {
      return detail::finished(ShotResult::kBadParams);
    }
    if (bca && !bca::isSafetyCall(shot) && !bca::validCall(state, shot)) {
      return detail::finished(ShotResult::kBadParams);
    }
  }
  if (place) detail::placeCue(state.table, shot.cue_x, shot.cue_y);
  return detail::physicsNeeded();
}

Verdict judge(const GameState& placed, const GameShot& shot, const physics::ShotSummary& summary,
              const physics::TableState& post, Ruleset ruleset) {
  Verdict v;
  if (placed.turn_type == TurnType::kBreak) {
    v = judgeBreak(summary, ruleset);
    v.shooter_solids = placed.solids;
  } else if (ruleset == Ruleset::kBca) {
    v = judgeBca(placed, shot, summary);
  } else {
    v = judgeFastFiz(placed, shot, summary, post);
  }
  v.shooter_fouls = static_cast<std::int8_t>(placed.fouls);
  v.result = v.switch_sides ? ShotResult::kOkLostTurn : ShotResult::kOk;
  v.game_over = v.turn_type == TurnType::kWin;
  v.shooter_wins = v.game_over && !v.switch_sides;
  return v;
}

}  // namespace ghostball::rules::eight_ball
