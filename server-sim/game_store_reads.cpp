#include "server-sim/game_store_reads.h"

namespace ghostball::server {

namespace {

// Every row of `s`, or its first, read by `row`.
template <class Row>
std::vector<Row> allRows(Stmt& s, Row (*row)(const Stmt&)) {
  std::vector<Row> out;
  while (s.step()) out.push_back(row(s));
  return out;
}
template <class Row>
std::optional<Row> firstRow(Stmt& s, Row (*row)(const Stmt&)) {
  if (!s.step()) return std::nullopt;
  return row(s);
}

std::optional<std::int64_t> optInteger(const Stmt& s, int col) {
  return s.isNull(col) ? std::nullopt : std::optional<std::int64_t>(s.integer(col));
}

// The columns of matchRow, games_done counted beside them.
constexpr const char* kMatchColumns =
    "SELECT m.id, m.tournament_id, m.agent1, m.agent2, a1.name, a2.name, m.games, m.ruleset, "
    "m.noise1, m.noise2, m.clock, m.mode, m.status, m.secret, m.seed_commitment, m.seed_origin, "
    "(SELECT COUNT(*) FROM games g WHERE g.match_id=m.id AND g.status='finished'), m.game_type "
    "FROM matches m LEFT JOIN agents a1 ON a1.id=m.agent1 LEFT JOIN agents a2 ON a2.id=m.agent2 ";

MatchRow matchRow(const Stmt& s) {
  MatchRow m;
  m.id = s.integer(0);
  m.tournament_id = optInteger(s, 1);
  m.agent1 = s.integer(2);
  m.agent2 = s.integer(3);
  m.agent1_name = s.text(4);
  m.agent2_name = s.text(5);
  m.games = s.integer(6);
  m.ruleset = s.text(7);
  m.noise1 = s.text(8);
  m.noise2 = s.text(9);
  m.clock = s.real(10);
  m.mode = s.text(11);
  m.status = s.text(12);
  m.secret = s.text(13);
  m.seed_commitment = s.text(14);
  m.seed_origin = s.text(15);
  m.games_done = s.integer(16);
  m.game_type = s.integer(17);
  return m;
}

constexpr const char* kGameColumns =
    "SELECT g.id, g.match_id, g.game_no, g.player1, g.player2, p1.name, p2.name, g.status, "
    "g.winner, w.name, g.end_reason, g.started_at, g.ended_at, "
    "(SELECT COUNT(*) FROM shots s WHERE s.game_id=g.id) FROM games g "
    "LEFT JOIN agents p1 ON p1.id=g.player1 LEFT JOIN agents p2 ON p2.id=g.player2 "
    "LEFT JOIN agents w ON w.id=g.winner ";

GameRow gameRow(const Stmt& s) {
  GameRow g;
  g.id = s.integer(0);
  g.match_id = s.integer(1);
  g.game_no = s.integer(2);
  g.player1 = s.integer(3);
  g.player2 = s.integer(4);
  g.player1_name = s.text(5);
  g.player2_name = s.text(6);
  g.status = s.text(7);
  g.winner = optInteger(s, 8);
  if (!s.isNull(9)) g.winner_name = s.text(9);
  g.end_reason = optInteger(s, 10);
  g.started_at = s.real(11);
  if (!s.isNull(12)) g.ended_at = s.real(12);
  g.submissions = s.integer(13);
  return g;
}

constexpr const char* kStateColumns =
    "SELECT id, seq, agent_id, state_info, state_json, time_left, time_left_opp, created_at "
    "FROM states ";

StateRow stateRow(const Stmt& s) {
  StateRow r;
  r.id = s.integer(0);
  r.seq = s.integer(1);
  r.to_move = optInteger(s, 2);
  r.state_info = s.text(3);
  r.state_json = s.text(4);
  r.time_left = s.real(5);
  r.time_left_opp = s.real(6);
  r.created_at = s.real(7);
  return r;
}

AgentRow agentRow(const Stmt& s) {
  return {s.integer(0), s.text(1), s.text(2), s.text(3)};
}

}  // namespace

std::vector<MatchRow> readMatches(Db& db, std::optional<std::int64_t> match_id,
                                  std::optional<std::int64_t> tournament_id) {
  auto s = db.prepare(std::string(kMatchColumns) +
                      "WHERE (?1 IS NULL OR m.id=?1) AND (?2 IS NULL OR m.tournament_id=?2) "
                      "ORDER BY m.id");
  s.args(match_id, tournament_id);
  return allRows(s, matchRow);
}

std::optional<MatchRow> readMatch(Db& db, std::int64_t match_id) {
  auto s = db.prepare(std::string(kMatchColumns) + "WHERE m.id=?1");
  s.args(match_id);
  return firstRow(s, matchRow);
}

std::vector<GameRow> readGames(Db& db, std::optional<std::int64_t> match_id) {
  auto s = db.prepare(std::string(kGameColumns) +
                      "WHERE ?1 IS NULL OR g.match_id=?1 ORDER BY g.match_id, g.game_no");
  s.args(match_id);
  return allRows(s, gameRow);
}

std::optional<GameRow> readGame(Db& db, std::int64_t game_id) {
  auto s = db.prepare(std::string(kGameColumns) + "WHERE g.id=?1");
  s.args(game_id);
  return firstRow(s, gameRow);
}

std::vector<StateRow> readStates(Db& db, std::int64_t game_id) {
  auto s = db.prepare(std::string(kStateColumns) + "WHERE game_id=?1 ORDER BY seq");
  s.args(game_id);
  return allRows(s, stateRow);
}

std::optional<StateRow> readState(Db& db, std::int64_t state_id) {
  auto s = db.prepare(std::string(kStateColumns) + "WHERE id=?1");
  s.args(state_id);
  return firstRow(s, stateRow);
}

std::vector<ShotRow> readShots(Db& db, std::int64_t game_id) {
  auto h = db.prepare(
      "SELECT s.id, s.state_id, st.seq, s.agent_id, s.a, s.b, s.theta, s.phi, s.v, s.na, s.nb, "
      "s.ntheta, s.nphi, s.nv, s.cue_x, s.cue_y, s.ball, s.pocket, s.decision, "
      "s.time_spent_client, s.time_spent, s.result, s.foul, s.summary, s.created_at "
      "FROM shots s LEFT JOIN states st ON st.id=s.state_id WHERE s.game_id=?1 ORDER BY s.id");
  h.args(game_id);
  std::vector<ShotRow> out;
  while (h.step()) {
    ShotRow r;
    r.id = h.integer(0);
    r.state_id = h.integer(1);
    r.state_seq = h.integer(2);
    r.agent_id = h.integer(3);
    r.intended.params = {h.real(4), h.real(5), h.real(6), h.real(7), h.real(8)};
    if (!h.isNull(9))
      r.executed = physics::ShotParams{h.real(9), h.real(10), h.real(11), h.real(12), h.real(13)};
    r.intended.cue_x = h.real(14);
    r.intended.cue_y = h.real(15);
    r.intended.ball = static_cast<physics::BallId>(h.integer(16));
    r.intended.pocket = static_cast<physics::Pocket>(h.integer(17));
    r.intended.decision = static_cast<rules::Decision>(h.integer(18));
    r.intended.time_spent = h.real(19);
    r.time_spent = h.real(20);
    r.result = h.text(21);
    r.foul = h.integer(22) != 0;
    if (!h.isNull(23)) r.summary = h.text(23);
    r.created_at = h.real(24);
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<AgentRow> readAgents(Db& db) {
  auto s = db.prepare("SELECT id, name, config, owner FROM agents ORDER BY id");
  return allRows(s, agentRow);
}

std::optional<AgentRow> readAgent(Db& db, std::int64_t agent_id) {
  auto s = db.prepare("SELECT id, name, config, owner FROM agents WHERE id=?1");
  s.args(agent_id);
  return firstRow(s, agentRow);
}

bool agentExists(Db& db, std::int64_t agent_id) {
  return readAgent(db, agent_id).has_value();
}

std::optional<std::int64_t> findAgent(Db& db, const std::string& name, const std::string& config) {
  auto s = db.prepare("SELECT id FROM agents WHERE name=?1 AND config=?2");
  s.args(name, config);
  if (!s.step()) return std::nullopt;
  return s.integer(0);
}

std::vector<FinishedGameRow> finishedGames(Db& db, std::int64_t match_id) {
  auto g = db.prepare(
      "SELECT g.player1, g.player2, g.winner, "
      "(SELECT COUNT(*) FROM shots s WHERE s.game_id=g.id AND s.agent_id=g.player2 "
      " AND s.result IN ('ok','ok_lost_turn')) "
      "FROM games g WHERE g.match_id=?1 AND g.status='finished'");
  g.args(match_id);
  std::vector<FinishedGameRow> out;
  while (g.step()) out.push_back({g.integer(0), g.integer(1), optInteger(g, 2), g.integer(3)});
  return out;
}

std::vector<AgentShotTotals> shotTotals(Db& db, std::int64_t match_id) {
  auto s = db.prepare(
      "SELECT s.agent_id, COUNT(*), SUM(s.foul), SUM(s.time_spent) FROM shots s "
      "JOIN games g ON g.id=s.game_id WHERE g.match_id=?1 AND s.result IN ('ok','ok_lost_turn') "
      "GROUP BY s.agent_id");
  s.args(match_id);
  std::vector<AgentShotTotals> out;
  while (s.step()) out.push_back({s.integer(0), s.integer(1), s.integer(2), s.real(3)});
  return out;
}

}  // namespace ghostball::server
