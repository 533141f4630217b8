#include "server-sim/viewer/shot_replay.h"

#include <algorithm>
#include <array>

#include "physics/motion.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "rules/game.h"
#include "rules/names.h"

namespace ghostball::server::viewer {

using nlohmann::json;

ShotReplay replayShot(const rules::GameState& before, const rules::GameShot& executed,
                      rules::Ruleset ruleset) {
  ShotReplay r;
  rules::GameState after = before;
  // The generator feeds re-racks and re-spots, which change nothing before or during the physics.
  physics::Rng rng(0);
  physics::Simulator sim;
  rules::ShotTables tables;
  rules::ExecuteOptions options;
  options.ruleset = ruleset;
  options.log = &r.events;
  options.tables = &tables;
  const rules::ShotReport report = rules::executeShot(after, executed, sim, rng, options);
  r.start = tables.placed;
  r.end = tables.post_physics;
  if (!report.physics_executed) {
    r.error = std::string("the rules ran no physics (result ") +
              std::string(rules::shotResultName(report.result)) +
              "; bad_params: the parameters or the cue placement are not allowed)";
    return r;
  }
  if (!report.simulated()) {
    r.error = "the simulator failed: " + std::string(physics::shotErrorName(report.physics_error));
    return r;
  }
  r.summary = report.summary;
  r.simulated = true;
  return r;
}

namespace {

// The last known state of each ball (by table index) and when it was known.
struct Snapshots {
  std::array<physics::Ball, physics::kMaxBalls> ball{};
  std::array<double, physics::kMaxBalls> t{};  // s
  int count = 0;

  explicit Snapshots(const physics::TableState& start) : count(start.count) {
    for (int i = 0; i < count; ++i) ball[i] = start.balls[i];
  }
  void apply(const physics::TableState& table, const physics::Event& e) {
    set(table.indexOf(e.ball1), e.ball1_after, e.time);
    if (e.type == physics::EventType::kBallCollision)
      set(table.indexOf(e.ball2), e.ball2_after, e.time);
  }
  void set(int index, const physics::Ball& b, double time) {
    if (index < 0 || index >= count) return;
    ball[index] = b;
    t[index] = time;
  }
  physics::Ball at(int index, double time) const {
    physics::Ball b = ball[index];
    // A false return is a ball FastFiz could not move (zero velocity while "moving"); it stays.
    (void)physics::advance(b, std::max(0.0, time - t[index]));
    return b;
  }
};

}  // namespace

physics::TableState positionsAt(const ShotReplay& replay, double t_s) {
  t_s = std::max(0.0, t_s);
  Snapshots snap(replay.start);
  for (const physics::Event& e : replay.events) {
    if (e.time > t_s) break;
    snap.apply(replay.start, e);
  }
  physics::TableState out = replay.start;
  for (int i = 0; i < out.count; ++i) out.balls[i] = snap.at(i, t_s);
  return out;
}

json ballRow(const physics::Ball& b) {
  return json::array({b.id, static_cast<int>(b.state), b.pos.x, b.pos.y, b.vel.x, b.vel.y, b.spin.x,
                      b.spin.y, b.spin.z});
}

namespace {

json rows(const physics::TableState& t) {
  json a = json::array();
  for (const physics::Ball& b : t) a.push_back(ballRow(b));
  return a;
}

}  // namespace

json replayJson(const ShotReplay& replay) {
  json out{{"simulated", replay.simulated},
           {"error", replay.error},
           {"duration", replay.simulated ? replay.summary.duration : 0.0},
           {"start", rows(replay.start)},
           {"end", rows(replay.end)},
           {"events", json::array()}};
  Snapshots snap(replay.start);
  for (const physics::Event& e : replay.events) {
    snap.apply(replay.start, e);
    json balls = json::array();
    for (int i = 0; i < snap.count; ++i) balls.push_back(ballRow(snap.at(i, e.time)));
    const bool collision = e.type == physics::EventType::kBallCollision;
    const bool rail = e.type == physics::EventType::kRailCollision;
    const bool pocket = e.type == physics::EventType::kPocketed;
    out["events"].push_back(
        {{"t", e.time},
         {"type", physics::eventTypeName(e.type)},
         {"ball1", e.ball1},
         {"ball2", collision ? json(e.ball2) : json(nullptr)},
         {"rail", rail ? json(physics::railName(e.rail)) : json(nullptr)},
         {"pocket", pocket ? json(physics::pocketName(e.pocket)) : json(nullptr)},
         {"balls", std::move(balls)}});
  }
  return out;
}

}  // namespace ghostball::server::viewer
