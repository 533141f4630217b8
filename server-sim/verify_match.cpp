#include "server-sim/verify_match.h"

#include <bit>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "physics/simulator.h"
#include "protocol/state_json.h"
#include "server-sim/game_store_reads.h"
#include "server-sim/match_secret.h"

namespace ghostball::server {

using nlohmann::json;

namespace {

struct Mismatch {
  std::string what;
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
  const auto g = readGame(db, game_id);
  if (!g) throw Mismatch{game_where + ": missing"};
  GameInPlay play;
  play.id = game_id;
  play.match_id = match.id;
  play.game_no = game_no;
  play.player[0] = g->player1;
  play.player[1] = g->player2;
  if (g->status != "finished") throw Mismatch{game_where + ": not finished"};
  // Agent ids are positive: 0 stands for "no winner" (a plain optional upsets GCC 12's
  // maybe-uninitialized analysis here).
  const std::int64_t winner = g->winner.value_or(0);
  const std::int64_t end_reason = g->end_reason.value_or(-1);

  const NewGame fresh = newGame(match, game_no);
  if (fresh.player[0] != play.player[0] || fresh.player[1] != play.player[1])
    throw Mismatch{game_where + ": recorded players are not who breaks by the match's rules"};
  const std::vector<StateRow> states = readStates(db, game_id);
  std::vector<json> recorded;  // each state's JSON, compared with the engine's as JSON
  for (const StateRow& row : states) recorded.push_back(json::parse(row.state_json));
  if (states.empty()) throw Mismatch{game_where + ": no recorded state"};
  for (std::size_t k = 0; k < states.size(); ++k)
    if (states[k].seq != static_cast<std::int64_t>(k))
      throw Mismatch{game_where + ": state seq " + std::to_string(states[k].seq) + " where " +
                     std::to_string(k) + " was expected"};
  if (recorded[0] != protocol::gameStateToJson(fresh.state))
    throw Mismatch{game_where + ": the recorded rack is not the one the secret gives"};
  ++report.states;

  physics::Simulator sim;
  std::size_t k = 0;
  play.state = parseState(recorded[0], game_where);
  play.state_id = states[0].id;
  std::optional<GameOver> over;
  const std::vector<ShotRow> shots = readShots(db, game_id);
  std::vector<std::optional<json>> summaries;
  for (const ShotRow& row : shots)
    summaries.push_back(row.summary ? std::optional<json>(json::parse(*row.summary))
                                    : std::nullopt);
  for (std::size_t i = 0; i < shots.size(); ++i) {
    const ShotRow& r = shots[i];
    const std::string where = game_where + ", shot id " + std::to_string(r.id) + " on state " +
                              std::to_string(r.state_id);
    if (over) throw Mismatch{where + ": recorded after the game's end"};
    if (r.state_id != play.state_id)
      throw Mismatch{where + ": made on state " + std::to_string(r.state_id) +
                     ", but the pending state was " + std::to_string(play.state_id)};
    if (r.agent_id != play.toMove())
      throw Mismatch{where + ": by agent " + std::to_string(r.agent_id) + ", not the mover"};
    const SubmitStep step = submit(match, play, r.intended, r.time_spent, sim);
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
    if (summaries[i] != summary) throw Mismatch{where + ": the physics summary differs"};
    if (step.next_state) {
      if (++k >= states.size())
        throw Mismatch{where + ": the shot gives a next state that was not recorded"};
      if (recorded[k] != protocol::gameStateToJson(*step.next_state))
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
  const std::string name = "match " + std::to_string(match_id);
  const auto m = readMatch(db, match_id);
  if (!m) {
    report.message = "no " + name;
    return report;
  }
  const std::string &status = m->status, &secret_hex = m->secret, &commitment = m->seed_commitment,
                    &origin = m->seed_origin;
  const auto games = m->games;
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
    for (const GameRow& g : readGames(db, match_id)) {
      if (g.game_no != static_cast<std::int64_t>(game_ids.size()))
        throw Mismatch{name + ": game numbers are not 0, 1, 2, ..."};
      game_ids.push_back(g.id);
    }
    if (static_cast<std::int64_t>(game_ids.size()) != games)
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
