// Hand-built shots for the rules tests: a summary assembled event by event (as the simulator
// folds its events) and the post-shot table it implies. Expected outcomes in the tests come
// from the rules text (spec §10, docs/rules.md), not from running the code.
#pragma once

#include "physics/events.h"
#include "physics/table_state.h"
#include "rules/game.h"
#include "rules/game_state.h"

namespace rules_test {

using namespace ghostball;
using physics::BallId;
using physics::Pocket;

class Shot {
 public:
  Shot() { add(physics::EventType::kCueStrike, physics::kCueBall, physics::kUnknownBall, 0.0); }
  // ball1 at height y (only the head-string tests look at it).
  Shot& roll(BallId b, double y = 1.0) { return add(physics::EventType::kStateChange, b, 16, y); }
  Shot& hit(BallId a, BallId b, double y = 1.0) {
    return add(physics::EventType::kBallCollision, a, b, y);
  }
  Shot& rail(BallId b, double y = 1.0) { return add(physics::EventType::kRailCollision, b, 16, y); }
  Shot& pocket(BallId b, Pocket p) {
    physics::Event e = make(physics::EventType::kPocketed, b, 16, 0.5);
    e.pocket = p;
    sum_.add(e);
    return *this;
  }
  const physics::ShotSummary& summary() const { return sum_; }

  // `before` with every pocketed ball in its pocket state.
  physics::TableState after(const physics::TableState& before) const {
    physics::TableState t = before;
    for (int k = 0; k < sum_.num_pocketed; ++k) {
      physics::Ball* b = t.find(sum_.pocketed[k].ball);
      if (b) b->state = physics::pocketedState(sum_.pocketed[k].pocket);
    }
    return t;
  }

 private:
  physics::Event make(physics::EventType type, BallId a, BallId b, double y) {
    physics::Event e;
    e.time = (t_ += 0.1);
    e.type = type;
    e.ball1 = a;
    e.ball2 = b;
    e.ball1_after.id = a;
    e.ball1_after.pos = {0.5, y};
    e.ball1_after.state = physics::BallState::kRolling;
    return e;
  }
  Shot& add(physics::EventType type, BallId a, BallId b, double y) {
    sum_.add(make(type, a, b, y));
    return *this;
  }
  physics::ShotSummary sum_;
  double t_ = 0.0;
};

// A table with the given balls stationary at distinct, non-overlapping spots (the cue at
// (0.558, 1.8)); every other id 1..15 (or 1..9) is pocketed in the SW pocket.
inline physics::TableState table(std::initializer_list<BallId> on_table, int max_id = 15) {
  physics::TableState t;
  t.setBall(physics::kCueBall, physics::BallState::kStationary, {0.558, 1.8});
  for (BallId id = 1; id <= max_id; ++id) {
    bool present = false;
    for (BallId p : on_table) present = present || p == id;
    const double x = 0.1 + 0.06 * (id % 8), y = 0.3 + 0.1 * (id / 8);
    t.setBall(id, present ? physics::BallState::kStationary : physics::BallState::kPocketedSW,
              {x, y});
  }
  return t;
}

inline rules::GameShot call(BallId ball, Pocket pocket) {
  rules::GameShot s;
  s.ball = ball;
  s.pocket = pocket;
  return s;
}

// prepareShot + judgeShot + applyVerdict on `state` with a hand-built shot.
inline rules::Verdict play(rules::GameState& state, const rules::GameShot& shot, const Shot& events,
                           rules::Ruleset ruleset = rules::Ruleset::kFastFiz) {
  physics::Rng rng(7);
  const rules::ShotReport r = rules::prepareShot(state, shot, ruleset, rng);
  if (!r.needs_physics) {
    rules::Verdict v;
    v.result = r.result;
    v.turn_type = state.turn_type;
    return v;
  }
  const physics::TableState post = events.after(state.table);
  const rules::Verdict v = rules::judgeShot(state, shot, events.summary(), post, ruleset);
  rules::applyVerdict(state, v, post, nullptr);
  return v;
}

}  // namespace rules_test
