#include "server-sim/viewer/shot_replay.h"

#include "physics/replay.h"
#include "physics/table.h"

namespace ghostball::server::viewer {

using nlohmann::json;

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

json replayJson(const rules::ShotReplay& replay) {
  json out{{"simulated", replay.simulated},
           {"error", replay.error},
           {"duration", replay.simulated ? replay.summary.duration : 0.0},
           {"start", rows(replay.start)},
           {"end", rows(replay.end)},
           {"events", json::array()}};
  physics::BallTimeline snap(replay.start);
  for (const physics::Event& e : replay.events) {
    snap.apply(replay.start, e);
    json balls = json::array();
    for (int i = 0; i < snap.count(); ++i) balls.push_back(ballRow(snap.at(i, e.time)));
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
