// eval offbreak and eval success: the player breaks every game (thesis 5.1, 5.2).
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

namespace {

OffBreakResult breakerGames(const EvalOptions& o, const std::string& opponent,
                            const std::string& label) {
  const auto t0 = std::chrono::steady_clock::now();
  const agent::LocalGameOptions lo = localOptions(o);
  buildPlayer(o.player, 1, o);  // fail before the pool starts on an unknown name or bad file
  buildPlayer(opponent, 1, o);
  OffBreakResult r = summarizeOffBreak(runGames(o.games, o, label, [&](int i) {
    const std::uint64_t gs = evalGameSeed(o.seed, i);
    auto p = buildPlayer(o.player, evalPlayerSeed(gs, 0), o);
    auto q = buildPlayer(opponent, evalPlayerSeed(gs, 1), o);
    return playTallied(*p, *q, gs, lo);
  }));
  r.seconds = secondsSince(t0);
  return r;
}

}  // namespace

OffBreakResult summarizeOffBreak(std::vector<GameTally> games) {
  OffBreakResult r;
  r.games = static_cast<int>(games.size());
  std::vector<double> think;
  for (const GameTally& g : games) {
    const SideTally& s = g.side[0];
    ++r.wins.trials;
    if (g.result.off_break_win) {
      ++r.wins.hits;
    } else {
      ++r.losses[static_cast<int>(s.first_loss == TurnLoss::kNone ? TurnLoss::kOther
                                                                  : s.first_loss)];
    }
    if (g.result.end == agent::GameEnd::kTimeLoss && g.result.winner == 1) ++r.games_lost_on_time;
    r.shots += s.shots;
    r.kept += s.kept;
    r.visits += s.visits;
    r.decisions += s.decisions;
    r.break_shots += s.break_shots;
    r.break_kept += s.break_kept;
    r.breaks_pocketing += s.breaks_pocketing;
    addCauses(r.loss_causes, s.loss_causes);
    think.insert(think.end(), s.think_s.begin(), s.think_s.end());
  }
  r.think = timeStats(std::move(think));
  r.lost_positions = lostPositionsText(games, 0);
  r.tallies = std::move(games);
  return r;
}

OffBreakResult evalOffBreak(const EvalOptions& o) {
  return breakerGames(o, "conceder", "eval offbreak");
}

OffBreakResult evalSuccess(const EvalOptions& o) {
  return breakerGames(o, o.opponent, "eval success");
}

void printOffBreak(std::ostream& os, const EvalOptions& o, const OffBreakResult& r) {
  os << "eval offbreak: " << o.player << " breaks every game, the conceder answers (thesis 5.1)\n"
     << r.games << " games; " << setting(o, jobsUsed(o, r.games)) << "; " << std::fixed
     << std::setprecision(1) << r.seconds << " s\n\n";
  os << std::left << std::setw(24) << "off-break wins" << withCi(r.wins) << "\n";
  for (int k = 1; k < kTurnLossKinds; ++k) {
    os << std::left << std::setw(24)
       << (std::string("lost: ") + turnLossName(TurnLoss(k), evalGameType(o))) << r.losses[k]
       << "\n";
  }
  os << std::left << std::setw(24) << "games lost on time" << r.games_lost_on_time << "\n";
  os << std::left << std::setw(24) << "breaks keeping the turn" << r.break_kept << " / "
     << r.break_shots << " (" << r.breaks_pocketing << " with an object ball down)\n";
  os << std::left << std::setw(24) << "shots per game" << std::setprecision(2)
     << (r.games ? double(r.shots) / r.games : 0.0) << " (" << r.shots << " shots, " << r.decisions
     << " decisions)\n";
  os << std::left << std::setw(24) << "shot success" << withCi(agent::Proportion{r.kept, r.shots})
     << "\n";
  os << std::left << std::setw(24) << "decision time" << timeLine(r.think) << "\n";
  printCauses(os, "", r.loss_causes);
}

void printSuccess(std::ostream& os, const EvalOptions& o, const OffBreakResult& r) {
  os << "eval success: " << o.player << " breaks every game against " << o.opponent
     << " (thesis 5.2)\n"
     << r.games << " games; " << setting(o, jobsUsed(o, r.games)) << "; " << std::fixed
     << std::setprecision(1) << r.seconds << " s\n"
     << "a shot succeeds when the shooter keeps the turn or wins; success rate = 1 - lost-turn "
        "shots / shots,\nstreak = shots / visits (a visit: consecutive shot turns)\n\n";
  const agent::Proportion all{r.kept, r.shots};
  const agent::Proportion later{r.kept - r.break_kept, r.shots - r.break_shots};
  os << std::left << std::setw(26) << "shots executed" << r.shots << " (" << r.break_shots
     << " breaks; " << r.decisions << " decision turns not counted)\n";
  os << std::left << std::setw(26) << "lost-turn shots" << r.shots - r.kept << "\n";
  os << std::left << std::setw(26) << "shot success rate" << withCi(all) << "\n";
  os << std::left << std::setw(26) << "  breaks excluded" << withCi(later) << "\n";
  os << std::left << std::setw(26) << "average streak length" << std::setprecision(2)
     << (r.visits ? double(r.shots) / r.visits : 0.0) << " shots (" << r.visits << " visits)\n";
  os << std::left << std::setw(26) << "off-break wins" << withCi(r.wins) << "\n";
  os << std::left << std::setw(26) << "games lost on time" << r.games_lost_on_time << "\n";
  os << std::left << std::setw(26) << "decision time" << timeLine(r.think) << "\n";
  printCauses(os, "", r.loss_causes);
}

std::string offBreakJson(const EvalOptions& o, const OffBreakResult& r, const char* command) {
  json j;
  j["command"] = command;
  j["options"] = optionsJson(o);
  j["games"] = r.games;
  j["off_break_wins"] = proportionJson(r.wins);
  json losses;
  for (int k = 1; k < kTurnLossKinds; ++k)
    losses[turnLossName(TurnLoss(k), evalGameType(o))] = r.losses[k];
  j["losses"] = losses;
  j["games_lost_on_time"] = r.games_lost_on_time;
  j["shots"] = r.shots;
  j["kept"] = r.kept;
  j["visits"] = r.visits;
  j["decisions"] = r.decisions;
  j["break_shots"] = r.break_shots;
  j["break_kept"] = r.break_kept;
  j["breaks_pocketing"] = r.breaks_pocketing;
  j["shot_success"] = proportionJson(agent::Proportion{r.kept, r.shots});
  j["average_streak"] = r.visits ? double(r.shots) / r.visits : 0.0;
  j["decision_time"] = timeJson(r.think);
  j["lost_turn_causes"] = causesJson(r.loss_causes);
  j["seconds"] = r.seconds;
  addShardJson(j, o, r.tallies);
  return j.dump(2);
}

}  // namespace ghostball::cli
