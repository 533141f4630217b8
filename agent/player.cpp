#include "agent/player.h"

#include <cmath>
#include <limits>

#include "agent/planner/jpool_player.h"
#include "agent/players.h"
#include "rules/game.h"

namespace ghostball::agent {

Clock Clock::in(double seconds) {
  Clock c;
  const auto now = std::chrono::steady_clock::now();
  const double s = std::max(0.0, seconds);
  c.deadline = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(s));
  c.time_left = s;
  return c;
}

Clock Clock::fromState(const rules::GameState& s, double margin) {
  Clock c;
  if (s.time_left > 0.0) c = in(s.time_left - margin);
  c.time_left = s.time_left;
  c.time_left_opp = s.time_left_opp;
  return c;
}

double Clock::remainingSeconds() const {
  if (!limited()) return std::numeric_limits<double>::infinity();
  const auto left = deadline - std::chrono::steady_clock::now();
  return std::max(0.0, std::chrono::duration<double>(left).count());
}

rules::GameShot concession() {
  return decisionShot(rules::Decision::kConcede);
}

rules::GameShot decisionShot(rules::Decision d) {
  rules::GameShot s;
  s.decision = d;
  s.ball = physics::kUnknownBall;
  s.pocket = physics::Pocket::kUnknown;
  return s;
}

rules::GameShot Player::decide(const rules::GameState& state, const physics::Noise& noise,
                               const Clock& budget) {
  if (rules::isShotRequired(state)) {
    return state.turn_type == rules::TurnType::kBreak ? breakShot(state, noise, budget)
                                                      : shot(state, noise, budget);
  }
  if (rules::isDecisionAllowed(state)) return decision(state, budget);
  return concession();  // terminal: nothing to decide; a concession is the harmless answer
}

rules::GameShot Player::decision(const rules::GameState& state, const Clock&) {
  switch (state.turn_type) {
    case rules::TurnType::kEightBallFoulOnBreak:
    case rules::TurnType::kEightBallPocketedOnBreak:
      return decisionShot(rules::Decision::kRerack);
    case rules::TurnType::kNineBallPushOut:
      return decisionShot(rules::Decision::kKeepShooting);
    default:
      return concession();
  }
}

std::vector<std::string> playerNames() {
  return {"conceder", "random", "greedy", "jpool"};
}

std::unique_ptr<Player> makePlayer(std::string_view name, std::uint64_t seed) {
  return makePlayer(name, seed, PlayerOptions{});
}

std::unique_ptr<Player> makePlayer(std::string_view name, std::uint64_t seed,
                                   const PlayerOptions& options) {
  if (name == "jpool") return planner::makeJPoolPlayer(seed, options);
  if (name == "conceder") return std::make_unique<ConcederPlayer>();
  if (name == "random") return std::make_unique<RandomPlayer>(seed);
  if (name == "greedy") return std::make_unique<GreedyPlayer>();
  return nullptr;
}

rules::GameShot ConcederPlayer::decide(const rules::GameState&, const physics::Noise&,
                                       const Clock&) {
  return concession();
}

}  // namespace ghostball::agent
