#include "server-sim/verify_match.h"

#include <bit>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "physics/simulator.h"
#include "protocol/state_json.h"
#include "server-sim/match_secret.h"

namespace ghostball::server {

using nlohmann::json;

namespace {

struct Mismatch {
  std::string what;
};

struct RecordedState {
  std::int64_t id = 0;
  int seq = 0;
  json state;
};

struct RecordedShot {
  std::int64_t id = 0;
  std::int64_t state_id = 0;
  std::int64_t agent_id = 0;
  rules::GameShot shot;  // as submitted, with the client's time_spent
  std::optional<physics::ShotParams> executed;
  double time_spent = 0.0;  // the server's, charged
  std::string result;
  bool foul = false;
  std::optional<json> summary;
};

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

void compareExecuted(const std::optional<physics::ShotParams>& recorded,
                     const std::optional<physics::ShotParams>& derived, const std::string& where) {
  if (recorded.has_value() != derived.has_value())
    throw Mismatch{where + ": executed parameters " +
                   (recorded ? "recorded, none re-derived" : "re-derived, none recorded")};
  if (!recorded) return;
  const std::pair<const char*, double physics::ShotParams::*> fields[] = {
      {"a", &physics::ShotParams::a},
      {"b", &physics::ShotParams::b},
      {"theta", &physics::ShotParams::theta},
      {"phi", &physics::ShotParams::phi},
      {"v", &physics::ShotParams::v}};
  for (const auto& [name, f] : fields)
    if (!sameBits((*recorded).*f, (*derived).*f))
      throw Mismatch{where + ": executed " + name + " recorded " + num((*recorded).*f) +
                     ", re-derived " + num((*derived).*f)};
}

std::vector<RecordedState> loadStates(Db& db, std::int64_t game_id) {
  std::vector<RecordedState> out;
  auto s = db.prepare("SELECT id, seq, state_json FROM states WHERE game_id=?1 ORDER BY seq");
  s.args(game_id);
  while (s.step())
    out.push_back({s.integer(0), static_cast<int>(s.integer(1)), json::parse(s.text(2))});
  return out;
}

std::vector<RecordedShot> loadShots(Db& db, std::int64_t game_id) {
  std::vector<RecordedShot> out;
  auto h = db.prepare(
      "SELECT id, state_id, agent_id, a, b, theta, phi, v, na, nb, ntheta, nphi, nv, cue_x, "
      "cue_y, ball, pocket, decision, time_spent_client, time_spent, result, foul, summary "
      "FROM shots WHERE game_id=?1 ORDER BY id");
  h.args(game_id);
  while (h.step()) {
    RecordedShot r;
    r.id = h.integer(0);
    r.state_id = h.integer(1);
    r.agent_id = h.integer(2);
    r.shot.params = {h.real(3), h.real(4), h.real(5), h.real(6), h.real(7)};
    if (!h.isNull(8))
      r.executed = physics::ShotParams{h.real(8), h.real(9), h.real(10), h.real(11), h.real(12)};
    r.shot.cue_x = h.real(13);
    r.shot.cue_y = h.real(14);
    r.shot.ball = static_cast<physics::BallId>(h.integer(15));
    r.shot.pocket = static_cast<physics::Pocket>(h.integer(16));
    r.shot.decision = static_cast<rules::Decision>(h.integer(17));
    r.shot.time_spent = h.real(18);
    r.time_spent = h.real(19);
    r.result = h.text(20);
    r.foul = h.integer(21) != 0;
    if (!h.isNull(22)) r.summary = json::parse(h.text(22));
    out.push_back(std::move(r));
  }
  return out;
}

rules::GameState parseState(const json& j, const std::string& where) {
  auto st = protocol::gameStateFromJson(j);
  if (!st) throw Mismatch{where + ": the recorded state does not decode"};
  return st.value();
}

// One game: its rack, then every submission from the recorded state it was made on.
void verifyGame(Db& db, const MatchSetup& match, std::int64_t game_id, int game_no,
                VerifyReport& report) {
  const std::string game_where =
      "game " + std::to_string(game_no) + " (id " + std::to_string(game_id) + ")";
  auto g = db.prepare("SELECT player1, player2, status, winner, end_reason FROM games WHERE id=?1");
  g.args(game_id);
  if (!g.step()) throw Mismatch{game_where + ": missing"};
  GameInPlay play;
  play.id = game_id;
  play.match_id = match.id;
  play.game_no = game_no;
  play.player[0] = g.integer(0);
  play.player[1] = g.integer(1);
  if (g.text(2) != "finished") throw Mismatch{game_where + ": not finished"};
  // Agent ids are positive: 0 stands for "no winner" (a plain optional upsets GCC 12's
  // maybe-uninitialized analysis here).
  const std::int64_t winner = g.isNull(3) ? 0 : g.integer(3);
  const std::int64_t end_reason = g.isNull(4) ? -1 : g.integer(4);
  g.run();

  const NewGame fresh = newGame(match, game_no);
  if (fresh.player[0] != play.player[0] || fresh.player[1] != play.player[1])
    throw Mismatch{game_where + ": recorded players are not who breaks by the match's rules"};
  const std::vector<RecordedState> states = loadStates(db, game_id);
  if (states.empty()) throw Mismatch{game_where + ": no recorded state"};
  for (std::size_t k = 0; k < states.size(); ++k)
    if (states[k].seq != static_cast<int>(k))
      throw Mismatch{game_where + ": state seq " + std::to_string(states[k].seq) + " where " +
                     std::to_string(k) + " was expected"};
  if (states[0].state != protocol::gameStateToJson(fresh.state))
    throw Mismatch{game_where + ": the recorded rack is not the one the secret gives"};
  ++report.states;

  physics::Simulator sim;
  std::size_t k = 0;
  play.state = parseState(states[0].state, game_where);
  play.state_id = states[0].id;
  std::optional<GameOver> over;
  for (const RecordedShot& r : loadShots(db, game_id)) {
    const std::string where = game_where + ", shot id " + std::to_string(r.id) + " on state " +
                              std::to_string(r.state_id);
    if (over) throw Mismatch{where + ": recorded after the game's end"};
    if (r.state_id != play.state_id)
      throw Mismatch{where + ": made on state " + std::to_string(r.state_id) +
                     ", but the pending state was " + std::to_string(play.state_id)};
    if (r.agent_id != play.toMove())
      throw Mismatch{where + ": by agent " + std::to_string(r.agent_id) + ", not the mover"};
    const SubmitStep step = submit(match, play, r.shot, r.time_spent, sim);
    ++report.shots;
    if (step.record.executed) ++report.draws;
    compareExecuted(r.executed, step.record.executed, where);
    if (r.result != step.record.result)
      throw Mismatch{where + ": result recorded '" + r.result + "', re-simulated '" +
                     std::string(step.record.result) + "'"};
    if (r.foul != step.record.foul) throw Mismatch{where + ": foul differs"};
    const std::optional<json> summary =
        step.record.summary ? std::optional<json>(shotSummaryJson(*step.record.summary))
                            : std::nullopt;
    if (r.summary != summary) throw Mismatch{where + ": the physics summary differs"};
    if (step.next_state) {
      if (++k >= states.size())
        throw Mismatch{where + ": the shot gives a next state that was not recorded"};
      if (states[k].state != protocol::gameStateToJson(*step.next_state))
        throw Mismatch{where + ": the recorded next state (seq " + std::to_string(k) +
                       ") differs from the re-simulated one"};
      ++report.states;
      play.state = *step.next_state;
      play.state_id = states[k].id;
      play.seq = static_cast<int>(k);
      play.attempts = 0;
    } else {
      ++play.attempts;  // the same state stays pending; the next attempt draws afresh
    }
    over = step.over;
  }
  if (k + 1 != states.size())
    throw Mismatch{game_where + ": recorded states after seq " + std::to_string(k) +
                   " that no shot produced"};
  if (!over) {
    // No shot ended the game: a deadline did. Only the mover of the last state can lose so.
    const auto reason = rules::endReasonFromInt(end_reason);
    if (reason != rules::EndReason::kTime && reason != rules::EndReason::kCrashed)
      throw Mismatch{game_where + ": ended (reason " + std::to_string(end_reason) +
                     ") though no shot ended it"};
    over = GameOver{play.opponentOf(play.toMove()), *reason};
  }
  const std::int64_t derived_winner = over->winner.value_or(0);
  if (derived_winner != winner || static_cast<std::int64_t>(over->reason) != end_reason)
    throw Mismatch{game_where + ": recorded end (winner " + std::to_string(winner) + ", reason " +
                   std::to_string(end_reason) + ") differs from the re-simulated one (winner " +
                   std::to_string(derived_winner) + ", reason " +
                   std::to_string(static_cast<int>(over->reason)) + ")"};
  ++report.games;
}

}  // namespace

VerifyReport verifyMatch(GameStore& store, std::int64_t match_id) {
  VerifyReport report;
  Db& db = store.db();
  auto m = db.prepare(
      "SELECT status, secret, seed_commitment, seed_origin, games FROM matches WHERE id=?1");
  m.args(match_id);
  const std::string name = "match " + std::to_string(match_id);
  if (!m.step()) {
    report.message = "no " + name;
    return report;
  }
  const std::string status = m.text(0), secret_hex = m.text(1), commitment = m.text(2),
                    origin = m.text(3);
  const int games = static_cast<int>(m.integer(4));
  m.run();
  if (status != "finished") {
    report.message = name + " is " + status +
                     ": its secret is revealed only when it has finished, so it cannot be "
                     "verified yet";
    return report;
  }
  if (origin == "legacy") {
    report.message = name + " was played before matches had secrets (schema version 1); its " +
                     "noise was drawn from its old integer seed and cannot be re-derived";
    return report;
  }
  report.outcome = VerifyReport::Outcome::kMismatch;
  try {
    const auto secret = secretFromHex(secret_hex);
    if (!secret) throw Mismatch{name + ": the revealed secret is not 64 hex digits"};
    if (commitmentHex(*secret) != commitment)
      throw Mismatch{name + ": the revealed secret does not hash to the published commitment " +
                     commitment};
    const auto stored = store.loadMatch(match_id);
    if (!stored) throw Mismatch{"no " + name};
    std::vector<std::int64_t> game_ids;
    auto g = db.prepare("SELECT id, game_no FROM games WHERE match_id=?1 ORDER BY game_no");
    g.args(match_id);
    while (g.step()) {
      if (g.integer(1) != static_cast<std::int64_t>(game_ids.size()))
        throw Mismatch{name + ": game numbers are not 0, 1, 2, ..."};
      game_ids.push_back(g.integer(0));
    }
    if (static_cast<int>(game_ids.size()) != games)
      throw Mismatch{name + ": " + std::to_string(game_ids.size()) + " games recorded of " +
                     std::to_string(games)};
    for (std::size_t i = 0; i < game_ids.size(); ++i)
      verifyGame(db, stored->setup, game_ids[i], static_cast<int>(i), report);
  } catch (const Mismatch& e) {
    report.message = e.what;
    return report;
  } catch (const std::exception& e) {
    report.message = name + ": the records could not be read: " + e.what();
    return report;
  }
  report.outcome = VerifyReport::Outcome::kAgree;
  report.message = name + ": the secret matches its commitment; " + std::to_string(report.games) +
                   " games, " + std::to_string(report.shots) + " shots (" +
                   std::to_string(report.draws) + " noise draws) and " +
                   std::to_string(report.states) + " states agree with the records";
  return report;
}

}  // namespace ghostball::server
