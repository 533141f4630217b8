// eval runout: from each position of a file until the turn is lost.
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

RunoutResult evalRunout(const EvalOptions& o, const std::vector<rules::GameState>& positions) {
  const auto t0 = std::chrono::steady_clock::now();
  const agent::LocalGameOptions lo = localOptions(o);
  buildPlayer(o.player, 1, o);
  const int n = static_cast<int>(positions.size());
  RunoutResult r = summarizeRunout(runGames(n, o, "eval runout", [&](int i) {
    const std::uint64_t gs = evalGameSeed(o.seed, i);
    rules::GameState start = positions[static_cast<std::size_t>(i)];
    if (o.clock > 0.0) start.time_left = start.time_left_opp = o.clock;
    // The player takes the side to move; the conceder the other (it never gets to shoot: the
    // game stops at the player's first lost turn).
    const int side = start.cur_player_started ? 0 : 1;
    auto p = buildPlayer(o.player, evalPlayerSeed(gs, 0), o);
    auto c = buildPlayer("conceder", evalPlayerSeed(gs, 1), o);
    GameTally t =
        side == 0 ? playTallied(*p, *c, gs, lo, &start, 0) : playTallied(*c, *p, gs, lo, &start, 1);
    if (side == 1) std::swap(t.side[0], t.side[1]);  // side[0]: the player
    return t;
  }));
  r.seconds = secondsSince(t0);
  return r;
}

RunoutResult summarizeRunout(std::vector<GameTally> games) {
  RunoutResult r;
  r.positions = static_cast<int>(games.size());
  std::vector<double> think;
  for (const GameTally& g : games) {
    const SideTally& s = g.side[0];
    ++r.runouts.trials;
    if (s.ran_out) ++r.runouts.hits;
    r.ran_out.push_back(s.ran_out);
    r.balls.push_back(s.balls_pocketed);
    r.shots += s.shots;
    r.kept += s.kept;
    if (s.first_loss == TurnLoss::kTime) ++r.time_losses;
    addCauses(r.loss_causes, s.loss_causes);
    think.insert(think.end(), s.think_s.begin(), s.think_s.end());
  }
  r.think = timeStats(std::move(think));
  r.lost_positions = lostPositionsText(games, 0);
  r.tallies = std::move(games);
  return r;
}

void printRunout(std::ostream& os, const EvalOptions& o, const RunoutResult& r) {
  os << "eval runout: " << o.player << " plays each position until the turn is lost\n"
     << r.positions << " positions; " << setting(o, jobsUsed(o, r.positions)) << "; " << std::fixed
     << std::setprecision(1) << r.seconds << " s\n\n";
  const int balls = std::accumulate(r.balls.begin(), r.balls.end(), 0);
  os << std::left << std::setw(26) << "run-outs (won the game)" << withCi(r.runouts) << "\n";
  os << std::left << std::setw(26) << "balls pocketed/position" << std::setprecision(2)
     << (r.positions ? double(balls) / r.positions : 0.0) << " (" << balls << " in all)\n";
  int hist[9] = {};
  for (int b : r.balls) ++hist[std::clamp(b, 0, 8)];
  os << std::left << std::setw(26) << "positions by balls";
  for (int k = 0; k <= 8; ++k) os << k << (k == 8 ? "+" : "") << ":" << hist[k] << " ";
  os << "\n";
  os << std::left << std::setw(26) << "shot success" << withCi(agent::Proportion{r.kept, r.shots})
     << "\n";
  os << std::left << std::setw(26) << "lost on time" << r.time_losses << "\n";
  os << std::left << std::setw(26) << "decision time" << timeLine(r.think) << "\n";
  printCauses(os, "", r.loss_causes);
}

std::string runoutJson(const EvalOptions& o, const RunoutResult& r) {
  json j;
  j["command"] = "runout";
  j["options"] = optionsJson(o);
  j["positions"] = r.positions;
  j["runouts"] = proportionJson(r.runouts);
  j["balls_pocketed"] = r.balls;
  j["ran_out"] = r.ran_out;
  j["shots"] = r.shots;
  j["kept"] = r.kept;
  j["time_losses"] = r.time_losses;
  j["decision_time"] = timeJson(r.think);
  j["lost_turn_causes"] = causesJson(r.loss_causes);
  j["seconds"] = r.seconds;
  addShardJson(j, o, r.tallies);
  return j.dump(2);
}

}  // namespace ghostball::cli
