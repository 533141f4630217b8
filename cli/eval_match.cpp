// eval match: head-to-head, breaks alternating.
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <numeric>
#include <ostream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/eval.h"
#include "cli/eval_report.h"

namespace ghostball::cli {

using nlohmann::json;
using namespace report;

MatchResult evalMatch(const EvalOptions& o, const std::string& a, const std::string& b) {
  const auto t0 = std::chrono::steady_clock::now();
  const agent::LocalGameOptions lo = localOptions(o);
  buildPlayer(a, 1, o, 0);
  buildPlayer(b, 1, o, 1);
  MatchResult r = summarizeMatch(
      a, b, runGames(o.games, o, "eval match", [&](int i) {
        // Paired: both games of a pair on the pair's seed, so each player breaks the same rack.
        const std::uint64_t gs = evalGameSeed(o.seed, o.paired ? i / 2 : i);
        // Breaks alternate: A breaks the even games. Player seeds follow the player, not the side.
        auto pa = buildPlayer(a, evalPlayerSeed(gs, 0), o, 0);
        auto pb = buildPlayer(b, evalPlayerSeed(gs, 1), o, 1);
        return matchABreaks(i) ? playTallied(*pa, *pb, gs, lo) : playTallied(*pb, *pa, gs, lo);
      }));
  r.seconds = secondsSince(t0);
  return r;
}

MatchResult summarizeMatch(const std::string& a, const std::string& b,
                           std::vector<GameTally> games) {
  MatchResult r;
  r.side[0].name = a;
  r.side[1].name = b;
  std::vector<double> think[2];
  for (const GameTally& g : games) {
    const bool a_breaks = matchABreaks(g.index);
    const auto who = [&](int side) { return a_breaks ? side : 1 - side; };  // side -> player
    ++r.games;
    ++r.side[who(0)].breaks;
    for (int s = 0; s < 2; ++s) {
      MatchSide& m = r.side[who(s)];
      ++m.wins.trials;
      m.shots += g.side[s].shots;
      m.kept += g.side[s].kept;
      m.fouls += g.side[s].fouls;
      m.safeties += g.side[s].safeties;
      m.safeties_opponent_missed += g.side[s].safeties_opponent_missed;
      m.safeties_opponent_potted += g.side[s].safeties_opponent_potted;
      if (g.result.winner == s) m.safeties_in_won_games += g.side[s].safeties;
      m.bad_params += g.result.bad_params[s];
      addCauses(m.loss_causes, g.side[s].loss_causes);
      think[who(s)].insert(think[who(s)].end(), g.side[s].think_s.begin(), g.side[s].think_s.end());
    }
    if (g.result.winner < 0) {
      ++r.draws;
      continue;
    }
    ++r.side[who(g.result.winner)].wins.hits;
    if (g.result.off_break_win) ++r.side[who(0)].off_break_wins;
    if (g.result.end == agent::GameEnd::kTimeLoss) ++r.side[who(1 - g.result.winner)].time_losses;
  }
  for (int k = 0; k < 2; ++k) r.side[k].think = timeStats(std::move(think[k]));
  r.tallies = std::move(games);
  return r;
}

void printMatch(std::ostream& os, const EvalOptions& o, const MatchResult& r) {
  os << "eval match: " << r.side[0].name << " vs " << r.side[1].name << ", breaks alternating ("
     << r.side[0].name << " breaks game 1)\n"
     << r.games << " games; " << setting(o, jobsUsed(o, r.games)) << "; " << std::fixed
     << std::setprecision(1) << r.seconds << " s\n\n";
  for (const MatchSide& m : r.side) {
    os << m.name << "\n";
    os << "  " << std::left << std::setw(22) << "wins" << withCi(m.wins) << "\n";
    os << "  " << std::left << std::setw(22) << "off-break wins" << m.off_break_wins << " of "
       << m.breaks << " breaks\n";
    os << "  " << std::left << std::setw(22) << "shot success"
       << withCi(agent::Proportion{m.kept, m.shots}) << "\n";
    os << "  " << std::left << std::setw(22) << "fouls" << m.fouls << "\n";
    if (o.game == "eight") {
      os << "  " << std::left << std::setw(22) << "safeties" << m.safeties
         << "; the opponent then missed "
         << withCi(agent::Proportion{m.safeties_opponent_missed,
                                     m.safeties_opponent_missed + m.safeties_opponent_potted})
         << ", potted " << m.safeties_opponent_potted << "; in games won "
         << withCi(agent::Proportion{m.safeties_in_won_games, m.safeties}) << "\n";
    }
    os << "  " << std::left << std::setw(22) << "games lost on time" << m.time_losses << "\n";
    os << "  " << std::left << std::setw(22) << "bad params" << m.bad_params << "\n";
    os << "  " << std::left << std::setw(22) << "decision time" << timeLine(m.think) << "\n";
    printCauses(os, "  ", m.loss_causes);
  }
  os << "draws " << r.draws << "\n";
}

std::string matchJson(const EvalOptions& o, const MatchResult& r) {
  json j;
  j["command"] = "match";
  j["options"] = optionsJson(o);
  j["options"].erase("player");  // match names its players below
  j["options"].erase("opponent");
  j["options"]["params_b"] = o.params_b_file;
  j["options"]["paired"] = o.paired;
  j["games"] = r.games;
  j["draws"] = r.draws;
  for (const MatchSide& m : r.side) {
    j["players"].push_back({{"name", m.name},
                            {"wins", proportionJson(m.wins)},
                            {"off_break_wins", m.off_break_wins},
                            {"breaks", m.breaks},
                            {"shots", m.shots},
                            {"kept", m.kept},
                            {"fouls", m.fouls},
                            {"safeties",
                             {{"played", m.safeties},
                              {"opponent_missed", m.safeties_opponent_missed},
                              {"opponent_potted", m.safeties_opponent_potted},
                              {"in_games_won", m.safeties_in_won_games}}},
                            {"time_losses", m.time_losses},
                            {"bad_params", m.bad_params},
                            {"decision_time", timeJson(m.think)},
                            {"lost_turn_causes", causesJson(m.loss_causes)}});
  }
  j["seconds"] = r.seconds;
  addShardJson(j, o, r.tallies);
  return j.dump(2);
}

}  // namespace ghostball::cli
