// The one retry policy after SR_SHOT_IMPOSSIBLE (agent/retry_policy.h), as the in-process games
// of eval and selfplay apply it; the agents' use of it is covered over loopback (agent e2e and
// the XML-RPC client tests).
#include <catch2/catch.hpp>

#include "agent/local_game.h"
#include "agent/player.h"
#include "agent/players.h"
#include "agent/retry_policy.h"
#include "physics/constants.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "rules/game.h"

using namespace ghostball;

namespace {

// A shot FastFiz's preconditions always reject: the cue lies flat on the cloth.
rules::GameShot flatCue() {
  rules::GameShot s;
  s.params = {0.0, 0.0, 0.0, 270.0, 2.0};
  s.ball = 1;
  s.pocket = physics::Pocket::kSW;
  return s;
}

class FlatCuePlayer : public agent::Player {
 public:
  int decisions = 0;
  std::string_view name() const override { return "flat-cue"; }

 protected:
  rules::GameShot breakShot(const rules::GameState&, const physics::Noise&,
                            const agent::Clock&) override {
    ++decisions;
    return flatCue();
  }
  rules::GameShot shot(const rules::GameState&, const physics::Noise&,
                       const agent::Clock&) override {
    ++decisions;
    return flatCue();
  }
};

rules::GameState twoBalls() {
  rules::GameState s;
  s.turn_type = rules::TurnType::kNormal;
  s.table.setBall(physics::kCueBall, physics::BallState::kStationary, {0.5, 1.0});
  s.table.setBall(1, physics::BallState::kStationary, {0.5, 0.5});
  return s;
}

agent::LocalGameResult playImpossible(FlatCuePlayer& p, const agent::RetryPolicy& retry) {
  agent::ConcederPlayer other;
  agent::LocalGameOptions o;
  o.noise = physics::Noise::none();
  o.retry = retry;
  return agent::playLocalGameFrom(twoBalls(), p, other, 1, o);
}

}  // namespace

TEST_CASE("retry policy: the same shot up to max_retries times, then a concession", "[retry]") {
  const agent::RetryPolicy policy;
  CHECK(policy.afterImpossible(1) == agent::RetryAction::kResubmit);
  CHECK(policy.afterImpossible(10) == agent::RetryAction::kResubmit);
  CHECK(policy.afterImpossible(11) == agent::RetryAction::kConcede);
  CHECK(policy.maxSubmissions() == 11);
  agent::RetryPolicy again;
  again.recompute = agent::RetryPolicy::Recompute::kDecideAgain;
  CHECK(again.afterImpossible(3) == agent::RetryAction::kDecideAgain);

  {  // the shot really is impossible
    rules::GameState s = twoBalls();
    physics::Simulator sim;
    physics::Rng rng(1);
    CHECK(rules::executeShot(s, flatCue(), sim, rng).result == rules::ShotResult::kShotImpossible);
  }
}

TEST_CASE("retry policy: an in-process game resubmits an impossible shot as the agents do",
          "[retry]") {
  FlatCuePlayer same;
  const agent::LocalGameResult r = playImpossible(same, agent::RetryPolicy{});
  CHECK(r.impossible[0] == 11);
  CHECK(same.decisions == 1);  // FastFiz's reComputeShot: the same shot again
  CHECK(r.end == agent::GameEnd::kConceded);
  CHECK(r.winner == 1);

  FlatCuePlayer asked;
  agent::RetryPolicy again;
  again.recompute = agent::RetryPolicy::Recompute::kDecideAgain;
  again.max_retries = 3;
  const agent::LocalGameResult r2 = playImpossible(asked, again);
  CHECK(r2.impossible[0] == 4);
  CHECK(asked.decisions == 4);
  CHECK(r2.end == agent::GameEnd::kConceded);
}
