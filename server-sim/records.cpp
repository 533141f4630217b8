#include "server-sim/records.h"

#include <chrono>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "protocol/display_text.h"
#include "server-sim/game_store.h"
#include "server-sim/game_store_reads.h"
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
  const auto agent = readAgent(db, id);
  return agent ? agent->name : std::string();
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

void putGameMatchFields(json& out, const MatchRow& m) {
  out["game"] = gameColumnName(m.game_type);
  out["ruleset"] = m.ruleset;
  out["clock"] = m.clock;
  out["mode"] = m.mode;
  out["match_status"] = m.status;
  putSeedFields(out, m.status, m.secret, m.seed_commitment, m.seed_origin);
}

json shotParamsJson(const physics::ShotParams& p) {
  return {{"a", p.a}, {"b", p.b}, {"theta", p.theta}, {"phi", p.phi}, {"v", p.v}};
}

namespace {

std::int64_t insertMatch(Db& db, const MatchSpec& spec, AgentProvisioning& provisioning) {
  const auto a1 = resolveAgent(db, spec.agent1, provisioning);
  const auto a2 = resolveAgent(db, spec.agent2, provisioning);
  if (a1 == a2) throw std::invalid_argument("an agent cannot play itself");
  const MatchSecret secret = spec.seed ? pinnedSecret(*spec.seed) : randomSecret();
  return insertMatchRow(db, spec, a1, a2, secret);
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
  const std::int64_t tid = insertTournamentRow(db, name, spec.games);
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
  json out{{"agents", json::array()}, {"matches", json::array()}};
  struct Row {
    std::int64_t games = 0, wins = 0, off_break = 0, shots = 0, fouls = 0;
    double think = 0.0;
  };
  std::map<std::int64_t, Row> rows;
  for (const MatchRow& m : readMatches(db, match_id, tournament_id)) {
    json match{{"match_id", m.id},
               {"status", m.status},
               {"games", m.games},
               {"games_done", m.games_done},
               {"game", gameColumnName(m.game_type)},
               {"mode", m.mode},
               {"agent1", m.agent1_name},
               {"agent2", m.agent2_name}};
    putSeedFields(match, m.status, m.secret, m.seed_commitment, m.seed_origin);
    out["matches"].push_back(std::move(match));
    rows[m.agent1];
    rows[m.agent2];
    for (const FinishedGameRow& g : finishedGames(db, m.id)) {
      rows[g.player1].games++;
      rows[g.player2].games++;
      if (g.winner) {
        rows[*g.winner].wins++;
        if (*g.winner == g.player1 && g.player2_shots == 0) rows[*g.winner].off_break++;
      }
    }
    for (const AgentShotTotals& t : shotTotals(db, m.id)) {
      auto& r = rows[t.agent_id];
      r.shots += t.shots;
      r.fouls += t.fouls;
      r.think += t.think_s;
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
  const auto g = readGame(db, game_id);
  if (!g) return std::nullopt;
  const auto m = readMatch(db, g->match_id);
  if (!m) return std::nullopt;  // cannot happen: a game's match is a foreign key
  const bool p1_is_agent1 = g->player1 == m->agent1;
  const auto orNull = [](const auto& v) { return v ? json(*v) : json(nullptr); };
  json out{{"game_id", game_id},
           {"match_id", g->match_id},
           {"game_no", g->game_no},
           {"player1", {{"agent_id", g->player1}, {"name", g->player1_name}}},
           {"player2", {{"agent_id", g->player2}, {"name", g->player2_name}}},
           {"status", g->status},
           {"winner", orNull(g->winner)},
           {"end_reason", orNull(g->end_reason)},
           {"started_at", g->started_at},
           {"ended_at", orNull(g->ended_at)},
           {"noise_player1", p1_is_agent1 ? m->noise1 : m->noise2},
           {"noise_player2", p1_is_agent1 ? m->noise2 : m->noise1},
           {"states", json::array()},
           {"shots", json::array()}};
  putGameMatchFields(out, *m);
  for (const StateRow& s : readStates(db, game_id)) {
    out["states"].push_back({{"state_id", s.id},
                             {"seq", s.seq},
                             {"to_move", orNull(s.to_move)},
                             {"state_info", s.state_info},
                             {"state", json::parse(s.state_json)},
                             {"created_at", s.created_at}});
  }
  for (const ShotRow& h : readShots(db, game_id)) {
    out["shots"].push_back({{"shot_id", h.id},
                            {"state_id", h.state_id},
                            {"agent_id", h.agent_id},
                            {"intended", shotParamsJson(h.intended.params)},
                            {"executed", h.executed ? shotParamsJson(*h.executed) : json(nullptr)},
                            {"cue_x", h.intended.cue_x},
                            {"cue_y", h.intended.cue_y},
                            {"ball", h.intended.ball},
                            {"pocket", static_cast<int>(h.intended.pocket)},
                            {"decision", static_cast<int>(h.intended.decision)},
                            {"time_spent_client", h.intended.time_spent},
                            {"time_spent", h.time_spent},
                            {"result", h.result},
                            {"foul", h.foul},
                            {"summary", h.summary ? json::parse(*h.summary) : json(nullptr)},
                            {"created_at", h.created_at}});
  }
  return out;
}

}  // namespace ghostball::server
