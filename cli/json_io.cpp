#include "cli/json_io.h"

#include <cmath>

namespace ghostball::cli {
namespace {

using nlohmann::json;
using physics::Ball;
using physics::BallState;

double number(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) {
    throw JsonError(std::string("missing or non-numeric field '") + key + "'");
  }
  const double v = it->get<double>();
  if (!std::isfinite(v)) throw JsonError(std::string("field '") + key + "' is not finite");
  return v;
}

double optionalNumber(const json& j, const char* key) {
  return j.contains(key) ? number(j, key) : 0.0;
}

BallState stateOf(const json& b) {
  if (b.contains("state_int")) {
    const int s = b.at("state_int").get<int>();
    if (s < 0 || s > static_cast<int>(BallState::kUnknown)) {
      throw JsonError("ball state_int out of range: " + std::to_string(s));
    }
    return static_cast<BallState>(s);
  }
  if (b.contains("state") && b.at("state").is_string()) {
    BallState s;
    if (!physics::ballStateFromName(b.at("state").get<std::string>(), s)) {
      throw JsonError("unknown ball state '" + b.at("state").get<std::string>() + "'");
    }
    return s;
  }
  throw JsonError("ball without state");
}

}  // namespace

physics::TableState tableStateFromJson(const json& j) {
  const json& balls = j.is_array() ? j : j.at("balls");
  if (!balls.is_array()) throw JsonError("'balls' must be an array");
  if (balls.size() > physics::kMaxBalls) {
    throw JsonError("too many balls: " + std::to_string(balls.size()) + " (at most " +
                    std::to_string(physics::kMaxBalls) + ")");
  }
  physics::TableState s;
  for (const json& b : balls) {
    if (!b.is_object()) throw JsonError("each ball must be an object");
    Ball ball;
    if (!b.contains("id") || !b.at("id").is_number_integer()) throw JsonError("ball without id");
    ball.id = b.at("id").get<int>();
    if (ball.id < 0 || ball.id > physics::kUnknownBall) {
      throw JsonError("ball id out of range: " + std::to_string(ball.id));
    }
    ball.state = stateOf(b);
    ball.pos = {number(b, "x"), number(b, "y")};
    ball.vel = {optionalNumber(b, "vx"), optionalNumber(b, "vy")};
    ball.spin = {optionalNumber(b, "wx"), optionalNumber(b, "wy"), optionalNumber(b, "wz")};
    s.balls[s.count++] = ball;
  }
  return s;
}

json tableStateToJson(const physics::TableState& s) {
  json balls = json::array();
  for (const Ball& b : s) {
    balls.push_back({{"id", b.id},
                     {"state", physics::ballStateName(b.state)},
                     {"state_int", static_cast<int>(b.state)},
                     {"x", b.pos.x},
                     {"y", b.pos.y}});
  }
  return {{"balls", balls}};
}

physics::ShotParams shotFromJson(const json& j) {
  return {number(j, "a"), number(j, "b"), number(j, "theta"), number(j, "phi"), number(j, "v")};
}

json shotToJson(const physics::ShotParams& s) {
  return {{"a", s.a}, {"b", s.b}, {"theta", s.theta}, {"phi", s.phi}, {"v", s.v}};
}

json ballDataToJson(const Ball& b) {
  return json::array({static_cast<int>(b.state), b.pos.x, b.pos.y, b.vel.x, b.vel.y, b.spin.x,
                      b.spin.y, b.spin.z});
}

json eventToJson(const physics::Event& e) {
  json j = {{"t", e.time},
            {"type", physics::eventTypeName(e.type)},
            {"b1", e.ball1},
            {"b2", nullptr},
            {"d1", ballDataToJson(e.ball1_after)}};
  if (e.type == physics::EventType::kBallCollision) {
    j["b2"] = e.ball2;
    j["d2"] = ballDataToJson(e.ball2_after);
  }
  if (e.type == physics::EventType::kRailCollision) j["rail"] = physics::railName(e.rail);
  if (e.type == physics::EventType::kPocketed) j["pocket"] = physics::pocketName(e.pocket);
  return j;
}

json summaryToJson(const physics::ShotSummary& s) {
  json pocketed = json::array();
  for (int k = 0; k < s.num_pocketed; ++k) {
    pocketed.push_back(
        {{"ball", s.pocketed[k].ball}, {"pocket", physics::pocketName(s.pocketed[k].pocket)}});
  }
  json first = s.firstBallHit() == physics::kUnknownBall ? json(nullptr) : json(s.firstBallHit());
  return {{"pocketed", pocketed},
          {"first_ball_hit", first},
          {"rail_contacts", s.rail_contacts},
          {"rail_contacts_after_first_contact", s.rail_contacts_after_first_contact},
          {"scratch", s.scratch},
          {"num_events", s.num_events},
          {"duration", s.duration}};
}

}  // namespace ghostball::cli
