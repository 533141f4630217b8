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
#include "server-sim/game_store_reads.h"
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

template <class T>
json orNull(const std::optional<T>& v) {
  return v ? json(*v) : json(nullptr);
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
    for (const MatchRow& m : readMatches(db)) {
      json match{{"match_id", m.id},
                 {"agent1", m.agent1_name},
                 {"agent2", m.agent2_name},
                 {"games", m.games},
                 {"status", m.status},
                 {"game", gameColumnName(m.game_type)},
                 {"ruleset", m.ruleset},
                 {"clock", m.clock},
                 {"noise1", m.noise1},
                 {"noise2", m.noise2},
                 {"tournament_id", orNull(m.tournament_id)},
                 {"game_list", json::array()}};
      putSeedFields(match, m.status, m.secret, m.seed_commitment, m.seed_origin);
      out["matches"].push_back(std::move(match));
    }
    std::size_t at = 0;
    for (const GameRow& g : readGames(db)) {
      while (at < out["matches"].size() && out["matches"][at]["match_id"] != g.match_id) ++at;
      if (at == out["matches"].size()) break;  // cannot happen: games follow their matches
      out["matches"][at]["game_list"].push_back(
          {{"game_id", g.id},
           {"game_no", g.game_no},
           {"status", g.status},
           {"winner", orNull(g.winner_name)},
           {"end_reason", g.end_reason ? json(endReasonText(*g.end_reason)) : json(nullptr)},
           {"submissions", g.submissions}});
    }
    return Response::json(dumpJson(out));
  }

  Response game(std::int64_t id) {
    std::lock_guard lock(mu_);
    Db& db = open();
    const auto g = readGame(db, id);
    const auto m = g ? readMatch(db, g->match_id) : std::nullopt;
    if (!m) return Response::jsonError(404, "no game " + std::to_string(id));
    const bool p1_is_agent1 = g->player1 == m->agent1;
    json out{{"game_id", id},
             {"match_id", g->match_id},
             {"game_no", g->game_no},
             {"status", g->status},
             {"winner", orNull(g->winner)},
             {"end_reason", g->end_reason ? json(endReasonText(*g->end_reason)) : json(nullptr)},
             {"players", json::array({{{"agent_id", g->player1},
                                       {"name", g->player1_name},
                                       {"noise", p1_is_agent1 ? m->noise1 : m->noise2}},
                                      {{"agent_id", g->player2},
                                       {"name", g->player2_name},
                                       {"noise", p1_is_agent1 ? m->noise2 : m->noise1}}})},
             {"states", json::array()},
             {"shots", json::array()}};
    putGameMatchFields(out, *m);
    for (const StateRow& s : readStates(db, id)) {
      json state = json::parse(s.state_json);
      json balls = json::array();
      for (const json& b : state["balls"]) balls.push_back({b["id"], b["state"], b["x"], b["y"]});
      out["states"].push_back({{"state_id", s.id},
                               {"seq", s.seq},
                               {"to_move", orNull(s.to_move)},
                               {"time_left", s.time_left},
                               {"time_left_opp", s.time_left_opp},
                               {"turn_type", state["turn_type"]},
                               {"cur_player_started", state["cur_player_started"]},
                               {"open_table", state["open_table"]},
                               {"solids", state["solids"]},
                               {"fouls", state["fouls"]},
                               {"fouls_opp", state["fouls_opp"]},
                               {"fouls", state["fouls"]},
                               {"fouls_opp", state["fouls_opp"]},
                               {"balls", std::move(balls)},
                               {"created_at", s.created_at}});
    }
    int k = 0;
    for (const ShotRow& h : readShots(db, id)) {
      out["shots"].push_back(
          {{"k", ++k},
           {"shot_id", h.id},
           {"state_id", h.state_id},
           {"seq", h.state_seq},
           {"agent_id", h.agent_id},
           {"intended", shotParamsJson(h.intended.params)},
           {"executed", h.executed ? shotParamsJson(*h.executed) : json(nullptr)},
           {"cue_x", h.intended.cue_x},
           {"cue_y", h.intended.cue_y},
           {"ball", h.intended.ball},
           {"pocket", std::string(physics::pocketName(h.intended.pocket))},
           {"decision", static_cast<int>(h.intended.decision)},
           {"time_spent", h.time_spent},
           {"result", h.result},
           {"foul", h.foul},
           {"summary", h.summary ? json::parse(*h.summary) : json(nullptr)}});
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
