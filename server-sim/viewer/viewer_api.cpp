#include "server-sim/viewer/viewer_api.h"

#include <charconv>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "physics/table.h"
#include "rules/names.h"
#include "server-sim/db.h"
#include "server-sim/records.h"
#include "server-sim/viewer/assets.h"
#include "server-sim/viewer/recorded_shot.h"
#include "server-sim/viewer/shot_replay.h"

namespace ghostball::server::viewer {

using http::Request;
using http::Response;
using nlohmann::json;
using rules::positionsAt;
using rules::replayShot;
using rules::ShotReplay;

namespace {

// Names and texts in the records came from clients; a byte that is not UTF-8 is shown as U+FFFD
// rather than failing the whole answer.
std::string dumpJson(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

// A recorded end reason in words (an integer FastFiz never writes reads as "ended").
std::string endReasonText(std::int64_t recorded) {
  return std::string(
      rules::endReasonName(rules::endReasonFromInt(recorded).value_or(rules::EndReason::kNone)));
}

// A positive decimal id that fits an int64, or nullopt (the API answers 400).
std::optional<std::int64_t> parseId(std::string_view s) {
  if (s.empty() || s.size() > 18) return std::nullopt;
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v <= 0) return std::nullopt;
  return v;
}

class Api {
 public:
  explicit Api(std::string path) : path_(std::move(path)) {}

  Response matches() {
    std::lock_guard lock(mu_);
    Db& db = open();
    json out{{"matches", json::array()}};
    auto m = db.prepare(
        "SELECT m.id, a1.name, a2.name, m.games, m.status, m.ruleset, m.clock, m.noise1, "
        "m.noise2, m.tournament_id, m.secret, m.seed_commitment, m.seed_origin, m.game_type "
        "FROM matches m JOIN agents a1 ON a1.id=m.agent1 "
        "JOIN agents a2 ON a2.id=m.agent2 ORDER BY m.id");
    while (m.step()) {
      json match{{"match_id", m.integer(0)},
                 {"agent1", m.text(1)},
                 {"agent2", m.text(2)},
                 {"games", m.integer(3)},
                 {"status", m.text(4)},
                 {"game", gameColumnName(m.integer(13))},
                 {"ruleset", m.text(5)},
                 {"clock", m.real(6)},
                 {"noise1", m.text(7)},
                 {"noise2", m.text(8)},
                 {"tournament_id", m.isNull(9) ? json(nullptr) : json(m.integer(9))},
                 {"game_list", json::array()}};
      putSeedFields(match, m.text(4), m.text(10), m.text(11), m.text(12));
      out["matches"].push_back(std::move(match));
    }
    auto g = db.prepare(
        "SELECT g.id, g.match_id, g.game_no, g.status, w.name, g.end_reason, "
        "(SELECT COUNT(*) FROM shots s WHERE s.game_id=g.id) FROM games g "
        "LEFT JOIN agents w ON w.id=g.winner ORDER BY g.match_id, g.game_no");
    std::size_t at = 0;
    while (g.step()) {
      const std::int64_t match_id = g.integer(1);
      while (at < out["matches"].size() && out["matches"][at]["match_id"] != match_id) ++at;
      if (at == out["matches"].size()) break;  // cannot happen: games follow their matches
      out["matches"][at]["game_list"].push_back(
          {{"game_id", g.integer(0)},
           {"game_no", g.integer(2)},
           {"status", g.text(3)},
           {"winner", g.isNull(4) ? json(nullptr) : json(g.text(4))},
           {"end_reason", g.isNull(5) ? json(nullptr) : json(endReasonText(g.integer(5)))},
           {"submissions", g.integer(6)}});
    }
    return Response::json(dumpJson(out));
  }

  Response game(std::int64_t id) {
    std::lock_guard lock(mu_);
    Db& db = open();
    auto g = db.prepare(
        "SELECT g.match_id, g.game_no, g.status, g.winner, g.end_reason, g.player1, g.player2, "
        "p1.name, p2.name, m.ruleset, m.clock, m.mode, m.agent1, m.noise1, m.noise2, m.status, "
        "m.secret, m.seed_commitment, m.seed_origin, m.game_type "
        "FROM games g JOIN matches m ON m.id=g.match_id JOIN agents p1 ON p1.id=g.player1 "
        "JOIN agents p2 ON p2.id=g.player2 WHERE g.id=?1");
    g.args(id);
    if (!g.step()) return Response::jsonError(404, "no game " + std::to_string(id));
    const bool p1_is_agent1 = g.integer(5) == g.integer(12);
    json out{{"game_id", id},
             {"match_id", g.integer(0)},
             {"game_no", g.integer(1)},
             {"status", g.text(2)},
             {"winner", g.isNull(3) ? json(nullptr) : json(g.integer(3))},
             {"end_reason", g.isNull(4) ? json(nullptr) : json(endReasonText(g.integer(4)))},
             {"players", json::array({{{"agent_id", g.integer(5)},
                                       {"name", g.text(7)},
                                       {"noise", p1_is_agent1 ? g.text(13) : g.text(14)}},
                                      {{"agent_id", g.integer(6)},
                                       {"name", g.text(8)},
                                       {"noise", p1_is_agent1 ? g.text(14) : g.text(13)}}})},
             {"game", gameColumnName(g.integer(19))},
             {"ruleset", g.text(9)},
             {"clock", g.real(10)},
             {"mode", g.text(11)},
             {"match_status", g.text(15)},
             {"states", json::array()},
             {"shots", json::array()}};
    putSeedFields(out, g.text(15), g.text(16), g.text(17), g.text(18));
    auto s = db.prepare(
        "SELECT id, seq, agent_id, state_json, time_left, time_left_opp, created_at FROM states "
        "WHERE game_id=?1 ORDER BY seq");
    s.args(id);
    while (s.step()) {
      json state = json::parse(s.text(3));
      json balls = json::array();
      for (const json& b : state["balls"]) balls.push_back({b["id"], b["state"], b["x"], b["y"]});
      out["states"].push_back({{"state_id", s.integer(0)},
                               {"seq", s.integer(1)},
                               {"to_move", s.isNull(2) ? json(nullptr) : json(s.integer(2))},
                               {"time_left", s.real(4)},
                               {"time_left_opp", s.real(5)},
                               {"turn_type", state["turn_type"]},
                               {"cur_player_started", state["cur_player_started"]},
                               {"open_table", state["open_table"]},
                               {"solids", state["solids"]},
                               {"fouls", state["fouls"]},
                               {"fouls_opp", state["fouls_opp"]},
                               {"balls", std::move(balls)},
                               {"created_at", s.real(6)}});
    }
    auto h = db.prepare(
        "SELECT s.id, s.state_id, s.agent_id, s.a, s.b, s.theta, s.phi, s.v, s.na, s.nb, "
        "s.ntheta, s.nphi, s.nv, s.cue_x, s.cue_y, s.ball, s.pocket, s.decision, s.time_spent, "
        "s.result, s.foul, s.summary, st.seq FROM shots s JOIN states st ON st.id=s.state_id "
        "WHERE s.game_id=?1 ORDER BY s.id");
    h.args(id);
    int k = 0;
    while (h.step()) {
      const auto params = [&h](int col) {
        return json{{"a", h.real(col)},
                    {"b", h.real(col + 1)},
                    {"theta", h.real(col + 2)},
                    {"phi", h.real(col + 3)},
                    {"v", h.real(col + 4)}};
      };
      const auto pocket = static_cast<physics::Pocket>(h.integer(16));
      out["shots"].push_back({{"k", ++k},
                              {"shot_id", h.integer(0)},
                              {"state_id", h.integer(1)},
                              {"seq", h.integer(22)},
                              {"agent_id", h.integer(2)},
                              {"intended", params(3)},
                              {"executed", h.isNull(8) ? json(nullptr) : params(8)},
                              {"cue_x", h.real(13)},
                              {"cue_y", h.real(14)},
                              {"ball", h.integer(15)},
                              {"pocket", std::string(physics::pocketName(pocket))},
                              {"decision", h.integer(17)},
                              {"time_spent", h.real(18)},
                              {"result", h.text(19)},
                              {"foul", h.integer(20) != 0},
                              {"summary", h.isNull(21) ? json(nullptr) : json::parse(h.text(21))}});
    }
    return Response::json(dumpJson(out));
  }

  // Shot k of game id simulated again, or an error response.
  std::variant<ShotReplay, Response> replay(std::int64_t id, std::int64_t k) {
    std::variant<RecordedShot, RecordError> rec;
    {
      std::lock_guard lock(mu_);
      rec = loadRecordedShot(open(), id, k);
    }
    if (const auto* e = std::get_if<RecordError>(&rec)) {
      return Response::jsonError(e->status, e->message);
    }
    const RecordedShot& shot = std::get<RecordedShot>(rec);
    if (!shot.ran) {
      ShotReplay r;
      r.start = shot.before.table;
      r.end = shot.before.table;
      r.error = "the submission ran no physics";
      return r;
    }
    return replayShot(shot.before, shot.executed, shot.ruleset);
  }

 private:
  Db& open() {
    if (!db_) db_ = std::make_unique<Db>(path_);
    return *db_;
  }

  std::string path_;
  std::mutex mu_;
  std::unique_ptr<Db> db_;
};

Response asset(std::string_view name) {
  const Asset* a = findAsset(name);
  if (a == nullptr) return Response::jsonError(404, "no asset " + std::string(name));
  Response r;
  r.content_type = std::string(a->content_type);
  r.body = std::string(a->bytes);
  r.headers.emplace_back("Cache-Control", "no-cache");
  return r;
}

bool isRead(const Request& r) {
  return r.method == "GET" || r.method == "HEAD";
}

// Splits "/api/games/12/shots/3/events" after the prefix into its segments.
std::vector<std::string_view> segments(std::string_view path) {
  std::vector<std::string_view> out;
  while (!path.empty()) {
    const std::size_t slash = path.find('/');
    out.push_back(path.substr(0, slash));
    if (slash == std::string_view::npos) break;
    path.remove_prefix(slash + 1);
  }
  return out;
}

Response gamesRoute(Api& api, const Request& req) {
  if (!isRead(req)) return Response::jsonError(405, "only GET");
  const auto seg =
      segments(std::string_view(req.path).substr(std::string_view("/api/games/").size()));
  if (seg.empty()) return Response::jsonError(404, "no such resource: " + req.path);
  const auto id = parseId(seg[0]);
  if (!id) return Response::jsonError(400, "bad game id '" + std::string(seg[0]) + "'");
  if (seg.size() == 1) return api.game(*id);
  if (seg.size() != 4 || seg[1] != "shots" || (seg[3] != "events" && seg[3] != "positions"))
    return Response::jsonError(404, "no such resource: " + req.path);
  const auto k = parseId(seg[2]);
  if (!k) return Response::jsonError(400, "bad shot number '" + std::string(seg[2]) + "'");
  auto r = api.replay(*id, *k);
  if (auto* err = std::get_if<Response>(&r)) return std::move(*err);
  const ShotReplay& replay = std::get<ShotReplay>(r);
  if (seg[3] == "events") return Response::json(dumpJson(replayJson(replay)));
  const auto t_text = req.queryParam("t");
  double t_s = 0.0;
  if (!t_text) return Response::jsonError(400, "positions needs ?t=seconds");
  const auto [end, ec] = std::from_chars(t_text->data(), t_text->data() + t_text->size(), t_s);
  if (ec != std::errc() || end != t_text->data() + t_text->size() || !std::isfinite(t_s))
    return Response::jsonError(400, "bad time '" + *t_text + "'");
  json balls = json::array();
  for (const physics::Ball& b : positionsAt(replay, t_s)) balls.push_back(ballRow(b));
  return Response::json(dumpJson(json{{"t", t_s}, {"balls", std::move(balls)}}));
}

}  // namespace

void mountViewer(http::HttpServer& web, const std::string& db_path) {
  auto api = std::make_shared<Api>(db_path);
  web.route("/", [](const Request& r) {
    return isRead(r) ? asset("index.html") : Response::jsonError(405, "only GET");
  });
  for (const char* name : {"viewer.js", "motion.js", "table_canvas.js", "panel.js", "style.css"}) {
    web.route(std::string("/") + name, [name](const Request& r) {
      return isRead(r) ? asset(name) : Response::jsonError(405, "only GET");
    });
  }
  web.route("/api/matches", [api](const Request& r) {
    return isRead(r) ? api->matches() : Response::jsonError(405, "only GET");
  });
  web.routePrefix("/api/games/", [api](const Request& r) { return gamesRoute(*api, r); });
}

}  // namespace ghostball::server::viewer
