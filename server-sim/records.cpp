#include "server-sim/records.h"

#include <chrono>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "protocol/display_text.h"
#include "server-sim/match_secret.h"

namespace ghostball::server {

using nlohmann::json;

double nowEpoch() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

namespace {

physics::Noise noiseFromJson(const json& j, const char* field) {
  if (j.is_number()) {
    const double f = j.get<double>();
    if (!(f >= 0.0 && f <= 1000.0))
      throw std::invalid_argument(std::string(field) + ": factor must be in 0..1000");
    return f == 0.0 ? physics::Noise::none() : physics::Noise::fastfiz(f);
  }
  if (j.is_string()) {
    auto n = physics::parseNoise(j.get<std::string>());
    if (!n) throw std::invalid_argument(std::string(field) + ": not a FastFiz noise string");
    return n.value();
  }
  throw std::invalid_argument(std::string(field) + ": a noise string or a factor");
}

std::string agentName(Db& db, std::int64_t id) {
  auto s = db.prepare("SELECT name FROM agents WHERE id=?1");
  s.args(id);
  return s.step() ? s.text(0) : std::string();
}

}  // namespace

MatchSpec matchSpecFromJson(const json& a) {
  if (!a.is_object()) throw std::invalid_argument("arguments must be an object");
  MatchSpec m;
  for (auto it = a.begin(); it != a.end(); ++it) {
    const std::string& k = it.key();
    const json& v = it.value();
    if (k == "agents") {
      if (!v.is_array() || v.size() != 2)
        throw std::invalid_argument("agents: two agents (ids or \"name[:config]\")");
      m.agent1 = agentRefFromJson(v[0]);
      m.agent2 = agentRefFromJson(v[1]);
    } else if (k == "agent1") {
      m.agent1 = agentRefFromJson(v);
    } else if (k == "agent2") {
      m.agent2 = agentRefFromJson(v);
    } else if (k == "games") {
      if (!v.is_number_integer() || v.get<std::int64_t>() < 1 || v.get<std::int64_t>() > 100000)
        throw std::invalid_argument("games: an integer 1..100000");
      m.games = v.get<int>();
    } else if (k == "game") {
      auto g = v.is_string() ? rules::gameTypeFromName(v.get<std::string>()) : std::nullopt;
      if (!g) throw std::invalid_argument("game: eight or nine");
      m.game = *g;
    } else if (k == "ruleset") {
      auto r = v.is_string() ? rules::rulesetFromName(v.get<std::string>()) : std::nullopt;
      if (!r) throw std::invalid_argument("ruleset: fastfiz or bca");
      m.ruleset = *r;
    } else if (k == "noise") {
      m.noise1 = m.noise2 = noiseFromJson(v, "noise");
    } else if (k == "noise2") {
      m.noise2 = noiseFromJson(v, "noise2");
    } else if (k == "clock") {
      if (!v.is_number() || !(v.get<double>() >= 0.0 && v.get<double>() <= 1e6))
        throw std::invalid_argument("clock: seconds 0..1e6 (0: no limit)");
      m.clock = v.get<double>();
    } else if (k == "mode") {
      auto md = v.is_string() ? matchModeFromName(v.get<std::string>()) : std::nullopt;
      if (!md) throw std::invalid_argument("mode: normal or win_off_break");
      m.mode = *md;
    } else if (k == "seed") {
      if (!v.is_number_integer() || v.get<std::int64_t>() < 0)
        throw std::invalid_argument("seed: a non-negative integer");
      m.seed = v.get<std::uint64_t>();
    } else {
      throw std::invalid_argument("unknown argument '" + k + "'");
    }
  }
  if ((!m.agent1.id && m.agent1.name.empty()) || (!m.agent2.id && m.agent2.name.empty()))
    throw std::invalid_argument("two agents are required (agents: [a, b])");
  if (m.agent1 == m.agent2) throw std::invalid_argument("an agent cannot play itself");
  if (m.game == rules::GameType::kNineBall && m.ruleset != rules::Ruleset::kFastFiz)
    throw std::invalid_argument("ruleset: 9-ball has only the fastfiz ruleset");
  return m;
}

std::string_view gameColumnName(std::int64_t game_type) {
  return game_type == static_cast<int>(rules::GameType::kNineBall)
             ? rules::gameTypeName(rules::GameType::kNineBall)
             : rules::gameTypeName(rules::GameType::kEightBall);
}

void putSeedFields(json& out, std::string_view status, const std::string& secret_hex,
                   const std::string& commitment, const std::string& origin) {
  out["seed_commitment"] = commitment;
  out["seed_origin"] = origin;
  out["seed_pinned"] = origin != "secret";
  if (status == "finished") out["seed"] = secret_hex;
}

namespace {

std::int64_t insertMatch(Db& db, const MatchSpec& spec, AgentProvisioning& provisioning) {
  const auto a1 = resolveAgent(db, spec.agent1, provisioning);
  const auto a2 = resolveAgent(db, spec.agent2, provisioning);
  if (a1 == a2) throw std::invalid_argument("an agent cannot play itself");
  const MatchSecret secret = spec.seed ? pinnedSecret(*spec.seed) : randomSecret();
  db.prepare(
        "INSERT INTO matches(tournament_id, agent1, agent2, games, ruleset, noise1, noise2, "
        "clock, mode, status, created_at, secret, seed_commitment, seed_origin, game_type) "
        "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, 'scheduled', ?10, ?11, ?12, ?13, ?14)")
      .args(spec.tournament_id, a1, a2, spec.games, rules::rulesetName(spec.ruleset),
            physics::formatNoise(spec.noise1), physics::formatNoise(spec.noise2), spec.clock,
            matchModeName(spec.mode), nowEpoch(), secretHex(secret), commitmentHex(secret),
            spec.seed ? "pinned" : "secret", static_cast<int>(spec.game))
      .run();
  return db.lastInsertId();
}

}  // namespace

std::int64_t createMatch(Db& db, const MatchSpec& spec, AgentProvisioning& provisioning) {
  Db::Tx tx(db);
  const auto id = insertMatch(db, spec, provisioning);
  tx.commit();
  return id;
}

std::int64_t createTournament(Db& db, const std::string& name, const std::vector<AgentRef>& agents,
                              MatchSpec spec, AgentProvisioning& provisioning) {
  if (auto problem = protocol::displayTextProblem(name, "tournament name"))
    throw std::invalid_argument(*problem);
  if (agents.size() < 2) throw std::invalid_argument("a tournament needs two agents or more");
  for (std::size_t i = 0; i < agents.size(); ++i)
    for (std::size_t j = i + 1; j < agents.size(); ++j)
      if (agents[i] == agents[j])
        throw std::invalid_argument("duplicate agent " +
                                    protocol::escapeForDisplay(agents[i].text()));
  // One transaction: a tournament is scheduled whole or not at all.
  Db::Tx tx(db);
  db.prepare("INSERT INTO tournaments(name, games_per_match, created_at) VALUES(?1, ?2, ?3)")
      .args(name, spec.games, nowEpoch())
      .run();
  const std::int64_t tid = db.lastInsertId();
  std::uint64_t k = 0;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (std::size_t j = i + 1; j < agents.size(); ++j) {
      MatchSpec m = spec;
      m.agent1 = agents[i];
      m.agent2 = agents[j];
      m.tournament_id = tid;
      ++k;
      if (spec.seed) m.seed = *spec.seed + 7919 * k;
      insertMatch(db, m, provisioning);
    }
  }
  tx.commit();
  return tid;
}

json results(Db& db, std::optional<std::int64_t> match_id,
             std::optional<std::int64_t> tournament_id) {
  // The match filter, applied through a temporary list of match ids.
  std::vector<std::int64_t> ids;
  {
    auto s = db.prepare(
        "SELECT id FROM matches WHERE (?1 IS NULL OR id=?1) AND (?2 IS NULL OR tournament_id=?2) "
        "ORDER BY id");
    s.args(match_id, tournament_id);
    while (s.step()) ids.push_back(s.integer(0));
  }
  json out{{"agents", json::array()}, {"matches", json::array()}};
  struct Row {
    std::int64_t games = 0, wins = 0, off_break = 0, shots = 0, fouls = 0;
    double think = 0.0;
  };
  std::map<std::int64_t, Row> rows;
  for (auto mid : ids) {
    auto m = db.prepare(
        "SELECT status, games, agent1, agent2, mode, "
        "(SELECT COUNT(*) FROM games g WHERE g.match_id=m.id AND g.status='finished'), "
        "secret, seed_commitment, seed_origin, game_type FROM matches m WHERE id=?1");
    m.args(mid);
    if (!m.step()) continue;
    const auto a1 = m.integer(2), a2 = m.integer(3);
    json match{{"match_id", mid},
               {"status", m.text(0)},
               {"games", m.integer(1)},
               {"games_done", m.integer(5)},
               {"game", gameColumnName(m.integer(9))},
               {"mode", m.text(4)},
               {"agent1", agentName(db, a1)},
               {"agent2", agentName(db, a2)}};
    putSeedFields(match, m.text(0), m.text(6), m.text(7), m.text(8));
    out["matches"].push_back(std::move(match));
    rows[a1];
    rows[a2];
    auto g = db.prepare(
        "SELECT g.id, g.player1, g.player2, g.winner, "
        "(SELECT COUNT(*) FROM shots s WHERE s.game_id=g.id AND s.agent_id=g.player2 "
        " AND s.result IN ('ok','ok_lost_turn')) "
        "FROM games g WHERE g.match_id=?1 AND g.status='finished'");
    g.args(mid);
    while (g.step()) {
      const auto p1 = g.integer(1), p2 = g.integer(2);
      rows[p1].games++;
      rows[p2].games++;
      if (!g.isNull(3)) {
        const auto w = g.integer(3);
        rows[w].wins++;
        if (w == p1 && g.integer(4) == 0) rows[w].off_break++;
      }
    }
    auto s = db.prepare(
        "SELECT s.agent_id, COUNT(*), SUM(s.foul), SUM(s.time_spent) FROM shots s "
        "JOIN games g ON g.id=s.game_id WHERE g.match_id=?1 AND s.result IN ('ok','ok_lost_turn') "
        "GROUP BY s.agent_id");
    s.args(mid);
    while (s.step()) {
      auto& r = rows[s.integer(0)];
      r.shots += s.integer(1);
      r.fouls += s.integer(2);
      r.think += s.real(3);
    }
  }
  for (auto& [aid, r] : rows) {
    out["agents"].push_back({{"agent_id", aid},
                             {"name", agentName(db, aid)},
                             {"games", r.games},
                             {"wins", r.wins},
                             {"off_break_wins", r.off_break},
                             {"shots", r.shots},
                             {"fouls", r.fouls},
                             {"mean_think_s", r.shots > 0 ? r.think / double(r.shots) : 0.0}});
  }
  return out;
}

std::string formatResultsTable(const json& res) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-24s %6s %6s %9s %7s %6s %10s\n", "agent", "games", "wins",
                "off-break", "shots", "fouls", "think/shot");
  out += line;
  for (const auto& a : res.at("agents")) {
    std::snprintf(line, sizeof line, "%-24s %6lld %6lld %9lld %7lld %6lld %9.3fs\n",
                  protocol::escapeForDisplay(a.at("name").get<std::string>()).c_str(),
                  static_cast<long long>(a.at("games").get<std::int64_t>()),
                  static_cast<long long>(a.at("wins").get<std::int64_t>()),
                  static_cast<long long>(a.at("off_break_wins").get<std::int64_t>()),
                  static_cast<long long>(a.at("shots").get<std::int64_t>()),
                  static_cast<long long>(a.at("fouls").get<std::int64_t>()),
                  a.at("mean_think_s").get<double>());
    out += line;
  }
  return out;
}

std::optional<json> exportGame(Db& db, std::int64_t game_id) {
  auto g = db.prepare(
      "SELECT g.match_id, g.game_no, g.player1, g.player2, g.status, g.winner, g.end_reason, "
      "g.started_at, g.ended_at, m.ruleset, m.noise1, m.noise2, m.clock, m.mode, m.status, "
      "m.agent1, m.secret, m.seed_commitment, m.seed_origin, m.game_type "
      "FROM games g JOIN matches m ON m.id=g.match_id WHERE g.id=?1");
  g.args(game_id);
  if (!g.step()) return std::nullopt;
  const auto p1 = g.integer(2), p2 = g.integer(3);
  const bool p1_is_agent1 = p1 == g.integer(15);
  json out{{"game_id", game_id},
           {"match_id", g.integer(0)},
           {"game_no", g.integer(1)},
           {"player1", {{"agent_id", p1}, {"name", agentName(db, p1)}}},
           {"player2", {{"agent_id", p2}, {"name", agentName(db, p2)}}},
           {"status", g.text(4)},
           {"winner", g.isNull(5) ? json(nullptr) : json(g.integer(5))},
           {"end_reason", g.isNull(6) ? json(nullptr) : json(g.integer(6))},
           {"started_at", g.real(7)},
           {"ended_at", g.isNull(8) ? json(nullptr) : json(g.real(8))},
           {"game", gameColumnName(g.integer(19))},
           {"ruleset", g.text(9)},
           {"noise_player1", p1_is_agent1 ? g.text(10) : g.text(11)},
           {"noise_player2", p1_is_agent1 ? g.text(11) : g.text(10)},
           {"clock", g.real(12)},
           {"mode", g.text(13)},
           {"match_status", g.text(14)},
           {"states", json::array()},
           {"shots", json::array()}};
  putSeedFields(out, g.text(14), g.text(16), g.text(17), g.text(18));
  auto s = db.prepare(
      "SELECT id, seq, agent_id, state_info, state_json, created_at FROM states "
      "WHERE game_id=?1 ORDER BY seq");
  s.args(game_id);
  while (s.step()) {
    out["states"].push_back({{"state_id", s.integer(0)},
                             {"seq", s.integer(1)},
                             {"to_move", s.isNull(2) ? json(nullptr) : json(s.integer(2))},
                             {"state_info", s.text(3)},
                             {"state", json::parse(s.text(4))},
                             {"created_at", s.real(5)}});
  }
  auto h = db.prepare(
      "SELECT id, state_id, agent_id, a, b, theta, phi, v, na, nb, ntheta, nphi, nv, cue_x, "
      "cue_y, ball, pocket, decision, time_spent_client, time_spent, result, foul, summary, "
      "created_at FROM shots WHERE game_id=?1 ORDER BY id");
  h.args(game_id);
  while (h.step()) {
    json shot{{"shot_id", h.integer(0)},
              {"state_id", h.integer(1)},
              {"agent_id", h.integer(2)},
              {"intended",
               {{"a", h.real(3)},
                {"b", h.real(4)},
                {"theta", h.real(5)},
                {"phi", h.real(6)},
                {"v", h.real(7)}}},
              {"executed", h.isNull(8) ? json(nullptr)
                                       : json{{"a", h.real(8)},
                                              {"b", h.real(9)},
                                              {"theta", h.real(10)},
                                              {"phi", h.real(11)},
                                              {"v", h.real(12)}}},
              {"cue_x", h.real(13)},
              {"cue_y", h.real(14)},
              {"ball", h.integer(15)},
              {"pocket", h.integer(16)},
              {"decision", h.integer(17)},
              {"time_spent_client", h.real(18)},
              {"time_spent", h.real(19)},
              {"result", h.text(20)},
              {"foul", h.integer(21) != 0},
              {"summary", h.isNull(22) ? json(nullptr) : json::parse(h.text(22))},
              {"created_at", h.real(23)}};
    out["shots"].push_back(std::move(shot));
  }
  return out;
}

}  // namespace ghostball::server
