// RandomPlayer: legal random shots.
#include <cmath>

#include "agent/players.h"
#include "physics/constants.h"
#include "physics/preconditions.h"
#include "rules/game.h"

namespace ghostball::agent {
namespace {

using physics::kBallRadius;

constexpr double kPlacementMargin = 1e-6;  // m, inside the checkBallPlacement bounds
constexpr double kPushOutShare = 0.3;      // of the 9-ball first shots played as a push-out

bool behindLineRequired(const rules::GameState& s) {
  return s.turn_type == rules::TurnType::kBreak || s.turn_type == rules::TurnType::kBehindLine;
}

}  // namespace

physics::Vec2 RandomPlayer::placement(const rules::GameState& state) {
  const double y_lo = behindLineRequired(state) ? physics::kHeadStringY : kBallRadius;
  for (int attempt = 0; attempt < 10'000; ++attempt) {
    const physics::Vec2 p{
        uniform(kBallRadius + kPlacementMargin,
                physics::kTableWidth - kBallRadius - kPlacementMargin),
        uniform(y_lo + kPlacementMargin, physics::kTableLength - kBallRadius - kPlacementMargin)};
    physics::TableState t = state.table;
    t.setBall(physics::kCueBall, physics::BallState::kStationary, p);
    if (physics::checkBallPlacement(t) == 0) return p;
  }
  // A full kitchen is not reachable in 8-ball; fall back to the head spot.
  return {0.5 * physics::kTableWidth, physics::kHeadStringY};
}

rules::GameShot RandomPlayer::breakShot(const rules::GameState& state, const physics::Noise& noise,
                                        const Clock& budget) {
  rules::GameShot s = shot(state, noise, budget);
  s.ball = physics::kUnknownBall;
  s.pocket = physics::Pocket::kUnknown;
  return s;
}

rules::GameShot RandomPlayer::shot(const rules::GameState& state, const physics::Noise&,
                                   const Clock& budget) {
  rules::GameShot s;
  physics::TableState t = state.table;
  if (rules::isPositionRequired(state)) {
    const physics::Vec2 p = placement(state);
    s.cue_x = p.x;
    s.cue_y = p.y;
    t.setBall(physics::kCueBall, physics::BallState::kStationary, p);
  }
  constexpr double r_mm = kBallRadius * 1000.0 * 0.95;
  bool found = false;
  for (int attempt = 0; attempt < 10'000 && !found; ++attempt) {
    physics::ShotParams p;
    const double rho = r_mm * std::sqrt(uniform(0.0, 1.0));
    const double ang = uniform(0.0, 2.0 * physics::kPi);
    p.a = rho * std::cos(ang);
    p.b = rho * std::sin(ang);
    p.theta = uniform(0.0, 60.0);
    p.phi = uniform(0.0, 360.0);
    p.v = uniform(0.5, 8.0);
    if (physics::checkShotPreconditions(t, p) == 0) {
      s.params = p;
      found = true;
    }
    if ((attempt & 255) == 255 && budget.expired()) break;
  }
  if (!found) s.params = {0.0, 0.0, 60.0, uniform(0.0, 360.0), 2.0};  // steep: clears the rails
  // 9-ball: the first shot after the break may be a push-out (spec §10.5); sometimes take it.
  if (state.turn_type == rules::TurnType::kNineBallFirstShot && uniform(0.0, 1.0) < kPushOutShare) {
    s.decision = rules::Decision::kNineBallPushOut;
  }

  // A random call: an object ball in play and a pocket, or nothing (16/6).
  std::vector<physics::BallId> in_play;
  for (const physics::Ball& b : state.table) {
    if (b.id != physics::kCueBall && physics::isInPlay(b.state)) in_play.push_back(b.id);
  }
  if (!in_play.empty() && uniform(0.0, 1.0) < 0.8) {
    s.ball =
        in_play[static_cast<std::size_t>(uniform(0.0, 1.0) * static_cast<double>(in_play.size())) %
                in_play.size()];
    s.pocket = static_cast<physics::Pocket>(static_cast<int>(uniform(0.0, 6.0)) % 6);
  } else {
    s.ball = physics::kUnknownBall;
    s.pocket = physics::Pocket::kUnknown;
  }
  return s;
}

rules::GameShot RandomPlayer::decision(const rules::GameState& state, const Clock&) {
  std::vector<rules::Decision> options;
  switch (state.turn_type) {
    case rules::TurnType::kEightBallFoulOnBreak:
      options = {rules::Decision::kKeepShooting, rules::Decision::kRerack,
                 rules::Decision::kEightBallRerackOppShoot};
      break;
    case rules::TurnType::kEightBallPocketedOnBreak:
      options = {rules::Decision::kKeepShooting, rules::Decision::kRerack};
      break;
    case rules::TurnType::kNineBallPushOut:
      options = {rules::Decision::kKeepShooting, rules::Decision::kNineBallPushOut};
      break;
    default:
      return concession();
  }
  const auto k = static_cast<std::size_t>(uniform(0.0, static_cast<double>(options.size())));
  return decisionShot(options[std::min(k, options.size() - 1)]);
}

}  // namespace ghostball::agent
