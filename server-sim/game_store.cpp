#include "server-sim/game_store.h"

#include <stdexcept>

#include "physics/noise.h"
#include "protocol/state_json.h"
#include "rules/game_codec.h"
#include "rules/names.h"
#include "server-sim/game_store_reads.h"
#include "server-sim/match_secret.h"
#include "server-sim/records.h"

namespace ghostball::server {

using nlohmann::json;

namespace {

// Version 1: the records as issues 4 to 8 left them. Files written before the schema had a
// version (user_version 0) hold exactly these tables, so their migration only stamps them.
constexpr const char* kSchemaV1 = R"SQL(
CREATE TABLE IF NOT EXISTS agents(
  id INTEGER PRIMARY KEY, name TEXT NOT NULL, config TEXT NOT NULL DEFAULT '',
  owner TEXT NOT NULL DEFAULT '', pwhash TEXT, created_at REAL NOT NULL, UNIQUE(name, config));
CREATE TABLE IF NOT EXISTS tournaments(
  id INTEGER PRIMARY KEY, name TEXT NOT NULL, games_per_match INTEGER NOT NULL,
  created_at REAL NOT NULL);
CREATE TABLE IF NOT EXISTS matches(
  id INTEGER PRIMARY KEY, tournament_id INTEGER REFERENCES tournaments(id),
  agent1 INTEGER NOT NULL REFERENCES agents(id), agent2 INTEGER NOT NULL REFERENCES agents(id),
  games INTEGER NOT NULL, game_type INTEGER NOT NULL DEFAULT 1, ruleset TEXT NOT NULL,
  noise1 TEXT NOT NULL, noise2 TEXT NOT NULL, clock REAL NOT NULL, mode TEXT NOT NULL,
  seed INTEGER NOT NULL, status TEXT NOT NULL, created_at REAL NOT NULL, finished_at REAL);
CREATE TABLE IF NOT EXISTS games(
  id INTEGER PRIMARY KEY, match_id INTEGER NOT NULL REFERENCES matches(id),
  game_no INTEGER NOT NULL, player1 INTEGER NOT NULL, player2 INTEGER NOT NULL,
  status TEXT NOT NULL, winner INTEGER, end_reason INTEGER, started_at REAL NOT NULL,
  ended_at REAL, UNIQUE(match_id, game_no));
CREATE TABLE IF NOT EXISTS states(
  id INTEGER PRIMARY KEY, game_id INTEGER NOT NULL REFERENCES games(id), seq INTEGER NOT NULL,
  agent_id INTEGER, state_info TEXT NOT NULL, state_json TEXT NOT NULL,
  time_left REAL NOT NULL, time_left_opp REAL NOT NULL, created_at REAL NOT NULL,
  UNIQUE(game_id, seq));
CREATE TABLE IF NOT EXISTS shots(
  id INTEGER PRIMARY KEY, game_id INTEGER NOT NULL REFERENCES games(id),
  state_id INTEGER NOT NULL REFERENCES states(id), agent_id INTEGER NOT NULL,
  a REAL, b REAL, theta REAL, phi REAL, v REAL,
  na REAL, nb REAL, ntheta REAL, nphi REAL, nv REAL,
  cue_x REAL, cue_y REAL, ball INTEGER, pocket INTEGER, decision INTEGER,
  time_spent_client REAL, time_spent REAL, result TEXT NOT NULL, foul INTEGER NOT NULL DEFAULT 0,
  summary TEXT, created_at REAL NOT NULL);
CREATE INDEX IF NOT EXISTS shots_game ON shots(game_id);
CREATE INDEX IF NOT EXISTS states_game ON states(game_id);
CREATE INDEX IF NOT EXISTS games_match ON games(match_id);
)SQL";

void createV1(Db& db) {
  db.exec(kSchemaV1);
}

// Version 2 (issue 15): the integer `seed`, shown to everyone and mirrored by an attacker, gives
// way to a 32-byte secret (hex), its published commitment and where the secret came from
// (seed_origin: secret, pinned, or legacy). A match of a version-1 file never had a secret: it
// gets one derived from its old seed as a pinned one would be, marked legacy — visibly not
// secret; its recorded draws came from the old seeding, so verify-match refuses it rather than
// report a mismatch.
void v1ToV2(Db& db) {
  db.exec(
      "ALTER TABLE matches ADD COLUMN secret TEXT;"
      "ALTER TABLE matches ADD COLUMN seed_commitment TEXT;"
      "ALTER TABLE matches ADD COLUMN seed_origin TEXT NOT NULL DEFAULT 'secret';");
  std::vector<std::pair<std::int64_t, std::int64_t>> seeds;
  {
    auto s = db.prepare("SELECT id, seed FROM matches");
    while (s.step()) seeds.emplace_back(s.integer(0), s.integer(1));
  }
  for (const auto& [id, seed] : seeds) {
    const MatchSecret secret = pinnedSecret(static_cast<std::uint64_t>(seed));
    db.prepare("UPDATE matches SET secret=?2, seed_commitment=?3, seed_origin='legacy' WHERE id=?1")
        .args(id, secretHex(secret), commitmentHex(secret))
        .run();
  }
  db.exec("ALTER TABLE matches DROP COLUMN seed");
}

// kMigrations[k] takes a file from version k to version k + 1.
using Migration = void (*)(Db&);
constexpr Migration kMigrations[kSchemaVersion] = {createV1, v1ToV2};

}  // namespace

json shotSummaryJson(const physics::ShotSummary& s) {
  json pocketed = json::array();
  for (int i = 0; i < s.num_pocketed; ++i)
    pocketed.push_back({{"ball", int(s.pocketed[std::size_t(i)].ball)},
                        {"pocket", int(s.pocketed[std::size_t(i)].pocket)}});
  return {{"pocketed", pocketed},
          {"first_ball_hit", int(s.first_collision_ball2)},
          {"rail_contacts", s.rail_contacts},
          {"rail_contacts_after_first_contact", s.rail_contacts_after_first_contact},
          {"scratch", s.scratch},
          {"events", s.num_events},
          {"duration", s.duration}};
}

namespace {

std::optional<double> executedField(const ShotRecord& r, double physics::ShotParams::*field) {
  return r.executed ? std::optional<double>((*r.executed).*field) : std::nullopt;
}

}  // namespace

int schemaVersion(Db& db) {
  auto s = db.prepare("PRAGMA user_version");
  return s.step() ? static_cast<int>(s.integer(0)) : 0;
}

void migrateSchema(Db& db) {
  const int found = schemaVersion(db);
  if (found > kSchemaVersion)
    db.fail("the records file has schema version " + std::to_string(found) +
            "; this build reads up to version " + std::to_string(kSchemaVersion));
  for (int v = found; v < kSchemaVersion; ++v) {
    Db::Tx tx(db);
    kMigrations[v](db);
    db.exec("PRAGMA user_version = " + std::to_string(v + 1));
    tx.commit();
  }
}

GameStore::GameStore(const std::string& path) : db_(std::make_unique<Db>(path)) {
  migrateSchema(*db_);
}

std::vector<std::int64_t> GameStore::matchIds(std::string_view status) {
  auto s = db_->prepare("SELECT id FROM matches WHERE status=?1 ORDER BY id");
  s.args(status);
  std::vector<std::int64_t> ids;
  while (s.step()) ids.push_back(s.integer(0));
  return ids;
}

std::optional<StoredMatch> GameStore::loadMatch(std::int64_t match_id) {
  auto s = db_->prepare(
      "SELECT agent1, agent2, games, ruleset, noise1, noise2, clock, mode, secret, status, "
      "(SELECT COUNT(*) FROM games g WHERE g.match_id=m.id AND g.status='finished'), game_type "
      "FROM matches m WHERE id=?1");
  s.args(match_id);
  if (!s.step()) return std::nullopt;
  StoredMatch out;
  MatchSetup& m = out.setup;
  m.id = match_id;
  m.agent[0] = s.integer(0);
  m.agent[1] = s.integer(1);
  m.games = static_cast<int>(s.integer(2));
  m.ruleset = rules::rulesetFromName(s.text(3)).value_or(rules::Ruleset::kFastFiz);
  auto n1 = physics::parseNoise(s.text(4));
  auto n2 = physics::parseNoise(s.text(5));
  m.noise[0] = n1 ? n1.value() : physics::Noise::none();
  m.noise[1] = n2 ? n2.value() : physics::Noise::none();
  m.clock = s.real(6);
  m.mode = matchModeFromName(s.text(7)).value_or(MatchMode::kNormal);
  const auto secret = s.isNull(8) ? std::nullopt : secretFromHex(s.text(8));
  if (!secret) throw std::runtime_error("match " + std::to_string(match_id) + ": no secret");
  m.secret = *secret;
  out.status = s.text(9);
  out.games_done = static_cast<int>(s.integer(10));
  const auto game = s.integer(11);
  if (game != static_cast<int>(rules::GameType::kEightBall) &&
      game != static_cast<int>(rules::GameType::kNineBall))
    throw std::runtime_error("match " + std::to_string(match_id) + ": unknown game type " +
                             std::to_string(game));
  m.game = static_cast<rules::GameType>(game);
  s.run();
  return out;
}

void GameStore::markMatchRunning(std::int64_t match_id) {
  db_->prepare("UPDATE matches SET status='running' WHERE id=?1").args(match_id).run();
}

void GameStore::markMatchFinished(std::int64_t match_id) {
  db_->prepare("UPDATE matches SET status='finished', finished_at=?2 WHERE id=?1")
      .args(match_id, nowEpoch())
      .run();
}

std::vector<GameInPlay> GameStore::gamesInPlay(std::int64_t match_id) {
  auto g = db_->prepare(
      "SELECT g.id, g.game_no, g.player1, g.player2, st.id, st.seq, st.state_json "
      "FROM games g JOIN states st ON st.game_id=g.id "
      "WHERE g.match_id=?1 AND g.status='playing' "
      "AND st.seq=(SELECT MAX(seq) FROM states WHERE game_id=g.id)");
  g.args(match_id);
  std::vector<GameInPlay> games;
  while (g.step()) {
    GameInPlay rt;
    rt.id = g.integer(0);
    rt.match_id = match_id;
    rt.game_no = static_cast<int>(g.integer(1));
    rt.player[0] = g.integer(2);
    rt.player[1] = g.integer(3);
    rt.state_id = g.integer(4);
    rt.seq = static_cast<int>(g.integer(5));
    auto st = protocol::gameStateFromJson(json::parse(g.text(6)));
    if (!st) throw std::runtime_error("game " + std::to_string(rt.id) + ": bad recorded state");
    rt.state = st.value();
    games.push_back(std::move(rt));
  }
  g.run();
  for (GameInPlay& rt : games) {
    auto count = db_->prepare("SELECT COUNT(*) FROM shots WHERE state_id=?1");
    count.args(rt.state_id);
    if (count.step()) rt.attempts = static_cast<int>(count.integer(0));
    count.run();
  }
  return games;
}

std::int64_t GameStore::insertGame(std::int64_t match_id, const NewGame& game) {
  db_->prepare(
         "INSERT INTO games(match_id, game_no, player1, player2, status, started_at) "
         "VALUES(?1, ?2, ?3, ?4, 'playing', ?5)")
      .args(match_id, game.game_no, game.player[0], game.player[1], nowEpoch())
      .run();
  return db_->lastInsertId();
}

std::int64_t GameStore::insertState(const GameInPlay& g) {
  const bool terminal = rules::isTerminal(g.state);
  db_->prepare(
         "INSERT INTO states(game_id, seq, agent_id, state_info, state_json, time_left, "
         "time_left_opp, created_at) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)")
      .args(g.id, g.seq, terminal ? std::optional<std::int64_t>() : g.toMove(),
            rules::formatGameState(g.state), protocol::gameStateToJson(g.state).dump(),
            g.state.time_left, g.state.time_left_opp, nowEpoch())
      .run();
  return db_->lastInsertId();
}

void GameStore::finishGame(std::int64_t game_id, const GameOver& over) {
  db_->prepare(
         "UPDATE games SET status='finished', winner=?2, end_reason=?3, ended_at=?4 WHERE id=?1")
      .args(game_id, over.winner, static_cast<int>(over.reason), nowEpoch())
      .run();
}

void GameStore::insertShot(const GameInPlay& g, std::int64_t agent_id, const ShotRecord& r) {
  const rules::GameShot& shot = r.intended;
  db_->prepare(
         "INSERT INTO shots(game_id, state_id, agent_id, a, b, theta, phi, v, na, nb, ntheta, "
         "nphi, nv, cue_x, cue_y, ball, pocket, decision, time_spent_client, time_spent, result, "
         "foul, summary, created_at) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, "
         "?13, ?14, ?15, ?16, ?17, ?18, ?19, ?20, ?21, ?22, ?23, ?24)")
      .args(
          g.id, g.state_id, agent_id, shot.params.a, shot.params.b, shot.params.theta,
          shot.params.phi, shot.params.v, executedField(r, &physics::ShotParams::a),
          executedField(r, &physics::ShotParams::b), executedField(r, &physics::ShotParams::theta),
          executedField(r, &physics::ShotParams::phi), executedField(r, &physics::ShotParams::v),
          shot.cue_x, shot.cue_y, int(shot.ball), int(shot.pocket), int(shot.decision),
          r.time_spent_client, r.time_spent, r.result, r.foul ? 1 : 0,
          r.summary ? std::optional<std::string>(shotSummaryJson(*r.summary).dump()) : std::nullopt,
          nowEpoch())
      .run();
}

std::optional<std::pair<std::int64_t, std::int64_t>> GameStore::gamePlayers(std::int64_t game_id) {
  auto s = db_->prepare("SELECT player1, player2 FROM games WHERE id=?1");
  s.args(game_id);
  if (!s.step()) return std::nullopt;
  std::pair<std::int64_t, std::int64_t> players{s.integer(0), s.integer(1)};
  s.run();
  return players;
}

std::optional<AgentLogin> GameStore::agentLogin(const std::string& name,
                                                const std::string& config) {
  auto s = db_->prepare("SELECT id, pwhash FROM agents WHERE name=?1 AND config=?2");
  s.args(name, config);
  if (!s.step()) return std::nullopt;
  AgentLogin login;
  login.id = s.integer(0);
  if (!s.isNull(1)) login.pwhash = s.text(1);
  s.run();
  return login;
}

std::optional<std::pair<std::string, std::string>> GameStore::agentIdentity(std::int64_t agent_id) {
  auto s = db_->prepare("SELECT name, config FROM agents WHERE id=?1");
  s.args(agent_id);
  if (!s.step()) return std::nullopt;
  auto identity = std::make_pair(s.text(0), s.text(1));
  s.run();
  return identity;
}

void GameStore::insertAgentIfNew(const std::string& name, const std::string& config,
                                 const std::string& owner, const std::string& pwhash) {
  db_->prepare(
         "INSERT OR IGNORE INTO agents(name, config, owner, pwhash, created_at) "
         "VALUES(?1, ?2, ?3, ?4, ?5)")
      .args(name, config, owner, pwhash, nowEpoch())
      .run();
}

std::optional<json> GameStore::matchStatus(std::int64_t match_id) {
  const auto m = readMatch(*db_, match_id);
  if (!m) return std::nullopt;
  json out{{"match_id", match_id},
           {"status", m->status},
           {"games", m->games},
           {"game", gameColumnName(m->game_type)}};
  putSeedFields(out, m->status, m->secret, m->seed_commitment, m->seed_origin);
  json games = json::array();
  int done = 0;
  const auto orNull = [](const std::optional<std::int64_t>& v) {
    return v ? json(*v) : json(nullptr);
  };
  for (const GameRow& g : readGames(*db_, match_id)) {
    done += g.status == "finished" ? 1 : 0;
    games.push_back({{"game_id", g.id},
                     {"game_no", g.game_no},
                     {"status", g.status},
                     {"winner", orNull(g.winner)},
                     {"end_reason", orNull(g.end_reason)}});
  }
  out["games_done"] = done;
  out["game_list"] = games;
  return out;
}

json GameStore::listAgents() {
  json out = json::array();
  for (const AgentRow& a : readAgents(*db_))
    out.push_back({{"agent_id", a.id}, {"name", a.name}, {"config", a.config}, {"owner", a.owner}});
  return out;
}

// The administration's writes (records.h, agent_registry.h), into the caller's transaction.

std::int64_t insertMatchRow(Db& db, const MatchSpec& spec, std::int64_t a1, std::int64_t a2,
                            const MatchSecret& secret) {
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

std::int64_t insertTournamentRow(Db& db, const std::string& name, int games_per_match) {
  db.prepare("INSERT INTO tournaments(name, games_per_match, created_at) VALUES(?1, ?2, ?3)")
      .args(name, games_per_match, nowEpoch())
      .run();
  return db.lastInsertId();
}

std::int64_t insertAgent(Db& db, const std::string& name, const std::string& config,
                         const std::string& pwhash) {
  db.prepare("INSERT INTO agents(name, config, pwhash, created_at) VALUES(?1, ?2, ?3, ?4)")
      .args(name, config, pwhash, nowEpoch())
      .run();
  return db.lastInsertId();
}

void setAgentPwhash(Db& db, std::int64_t agent_id, const std::string& pwhash) {
  db.prepare("UPDATE agents SET pwhash=?2 WHERE id=?1").args(agent_id, pwhash).run();
}

}  // namespace ghostball::server
