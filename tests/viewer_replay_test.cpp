// The shot replay (rules/shot_replay.h, physics/replay.h) against the simulator itself: the
// positions it serves between events must be where the physics puts the balls.
#include <cmath>

#include <catch2/catch.hpp>

#include "physics/rng.h"
#include "physics/simulator.h"
#include "rules/game.h"
#include "rules/shot_replay.h"
#include "server-sim/viewer/shot_replay.h"

using namespace ghostball;

namespace {

double maxDistance(const physics::TableState& a, const physics::TableState& b) {
  double worst = 0.0;
  for (int i = 0; i < a.count; ++i) {
    worst = std::max(worst, std::hypot(a.balls[i].pos.x - b.balls[i].pos.x,
                                       a.balls[i].pos.y - b.balls[i].pos.y));
  }
  return worst;
}

}  // namespace

TEST_CASE(
    "viewer replay: a break replays to the simulator's final table, and every event's "
    "balls are where the log says",
    "[viewer]") {
  physics::Rng rng(11);
  rules::GameState state = rules::rackedState(rules::GameType::kEightBall, rng);
  rules::GameShot shot;
  // FastFiz's default break (centre ball, 5° elevation, straight at the rack, 6 m/s) from
  // behind the head string.
  shot.params = {0.0, 0.0, 5.0, 270.0, 6.0};
  shot.cue_x = 0.558;
  shot.cue_y = 1.9;
  const rules::ShotReplay r = rules::replayShot(state, shot, rules::Ruleset::kFastFiz);
  REQUIRE(r.simulated);
  REQUIRE(r.events.size() > 20);

  // The same shot run by the simulator directly, on the placed table.
  physics::TableState direct = r.start;
  physics::Simulator sim;
  physics::EventLog log;
  const physics::ShotOutcome out = sim.simulate(direct, shot.params, &log);
  REQUIRE(out.ok());
  CHECK(direct == r.end);
  CHECK(log.size() == r.events.size());

  // At the end every ball is at rest where the simulator left it.
  const physics::TableState at_end = rules::positionsAt(r, out.summary.duration + 1.0);
  CHECK(maxDistance(at_end, direct) < 1e-12);
  // At each event, the balls involved are in the state the event log gives them (advanced from
  // their own previous event, so this checks the analytic motion between events).
  double worst = 0.0;
  for (const physics::Event& e : log) {
    const physics::TableState at = rules::positionsAt(r, e.time);
    const physics::Ball* b1 = at.find(e.ball1);
    REQUIRE(b1 != nullptr);
    CHECK(b1->state == e.ball1_after.state);
    worst = std::max(worst,
                     std::hypot(b1->pos.x - e.ball1_after.pos.x, b1->pos.y - e.ball1_after.pos.y));
  }
  CHECK(worst < 1e-12);
  // Between events positions move continuously: in 1 ms no ball moves further than the cue
  // ball's speed just after the strike allows (friction and collisions only slow balls down).
  const double top_speed = std::hypot(log[0].ball1_after.vel.x, log[0].ball1_after.vel.y);  // m/s
  REQUIRE(top_speed > 6.0);
  for (double t = 0.0; t < out.summary.duration; t += 0.001) {
    const double step = maxDistance(rules::positionsAt(r, t), rules::positionsAt(r, t + 0.001));
    REQUIRE(step <= top_speed * 0.001 * (1 + 1e-9));
  }

  // The JSON carries every ball at every event.
  const auto j = server::viewer::replayJson(r);
  CHECK(j["events"].size() == log.size());
  CHECK(j["events"][0]["type"] == "CUE_STRIKE");
  CHECK(j["events"][0]["balls"].size() == 16);
  CHECK(j["duration"].get<double>() == out.summary.duration);
}

TEST_CASE("viewer replay: a shot the rules refuse is reported, not simulated", "[viewer]") {
  physics::Rng rng(2);
  rules::GameState state = rules::rackedState(rules::GameType::kEightBall, rng);
  rules::GameShot shot;
  shot.params = {0.0, 0.0, 5.0, 270.0, 6.0};
  shot.cue_x = 0.558;
  shot.cue_y = 0.3;  // in front of the head string: not allowed on the break
  const auto r = rules::replayShot(state, shot, rules::Ruleset::kFastFiz);
  CHECK_FALSE(r.simulated);
  CHECK(r.error.find("bad_params") != std::string::npos);
  CHECK(r.events.empty());
}
