#include "protocol/state_json.h"

#include "protocol/json_reader.h"
#include "protocol/messages.h"
#include "rules/game.h"

namespace ghostball::protocol {

using nlohmann::json;
using rules::GameType;
using rules::TurnType;

json gameStateToJson(const rules::GameState& s) {
  json balls = json::array();
  for (const auto& b : s.table) {
    balls.push_back(
        {{"id", b.id}, {"state", static_cast<int>(b.state)}, {"x", b.pos.x}, {"y", b.pos.y}});
  }
  return {{"game_type", static_cast<int>(s.game_type)},
          {"turn_type", static_cast<int>(s.turn_type)},
          {"time_left", s.time_left},
          {"time_left_opp", s.time_left_opp},
          {"cur_player_started", s.cur_player_started},
          {"open_table", s.open_table},
          {"solids", s.solids},
          {"fouls", s.fouls},
          {"fouls_opp", s.fouls_opp},
          {"balls", std::move(balls)}};
}

Result<rules::GameState> gameStateFromJson(const json& j, const std::string& path) {
  if (!j.is_object()) {
    return Error{ErrorCode::kBadRequest,
                 path + ": expected an object, got " + std::string(detail::jsonTypeName(j))};
  }
  detail::JsonReader r(j, path);
  rules::GameState s;
  const auto gt = r.integer("game_type", 1, 2);
  s.game_type = static_cast<GameType>(gt);
  const auto tt = r.integer("turn_type", 0, 9);
  if (!r.failed() && !rules::isLegalTurnType(s.game_type, static_cast<TurnType>(tt))) {
    r.fail(ErrorCode::kOutOfRange, r.fieldPath("turn_type") + ": turn type " + std::to_string(tt) +
                                       " is not used by game type " + std::to_string(gt));
  }
  s.turn_type = static_cast<TurnType>(tt);
  s.time_left = r.number("time_left", -kMaxSeconds, kMaxSeconds);
  s.time_left_opp = r.number("time_left_opp", -kMaxSeconds, kMaxSeconds);
  s.cur_player_started = r.boolean("cur_player_started");
  s.open_table = r.boolean("open_table");
  s.solids = r.boolean("solids");
  s.fouls = static_cast<int>(r.integer("fouls", 0, 1000));
  s.fouls_opp = static_cast<int>(r.integer("fouls_opp", 0, 1000));
  if (const json* balls = r.array("balls")) {
    if (balls->size() > static_cast<std::size_t>(physics::kMaxBalls)) {
      r.fail(ErrorCode::kOutOfRange, r.fieldPath("balls") + ": " + std::to_string(balls->size()) +
                                         " balls, at most " + std::to_string(physics::kMaxBalls));
    } else {
      std::size_t i = 0;
      for (const auto& bj : *balls) {
        const std::string bpath = r.fieldPath("balls") + "[" + std::to_string(i++) + "]";
        if (!bj.is_object()) {
          r.fail(ErrorCode::kBadRequest,
                 bpath + ": expected an object, got " + std::string(detail::jsonTypeName(bj)));
          break;
        }
        detail::JsonReader br(bj, bpath);
        physics::Ball b;
        b.id = static_cast<physics::BallId>(br.integer("id", 0, 15));
        b.state = static_cast<physics::BallState>(br.integer("state", 0, 13));
        b.pos.x = br.number("x", -kMaxMagnitude, kMaxMagnitude);
        b.pos.y = br.number("y", -kMaxMagnitude, kMaxMagnitude);
        if (const auto& e = br.finish()) {
          r.fail(e->code, e->message);
          break;
        }
        s.table.balls[static_cast<std::size_t>(s.table.count++)] = b;
      }
    }
  }
  if (const auto& e = r.finish()) return *e;
  return s;
}

}  // namespace ghostball::protocol
