// The evaluation commands: which games each plays, what it counts, its table and its JSON.
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <numeric>
#include <ostream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/eval.h"

namespace ghostball::cli {
namespace {

using nlohmann::json;

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string pct(double x) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1) << 100.0 * x << "%";
  return s.str();
}

std::string withCi(const agent::Proportion& p) {
  std::ostringstream s;
  s << p.hits << " / " << p.trials << "  " << pct(p.rate()) << "  [" << pct(p.low()) << ", "
    << pct(p.high()) << "] 95% CI";
  return s.str();
}

std::string timeLine(const TimeStats& t) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << "median " << 1e3 * t.median << " ms, p90 "
    << 1e3 * t.p90 << " ms, max " << 1e3 * t.max << " ms (" << t.count << " decisions)";
  return s.str();
}

std::string setting(const EvalOptions& o, int jobs_used) {
  std::ostringstream s;
  s << "noise x" << o.noise << (o.noise > 0 ? "" : " (none)") << ", seed " << o.seed << ", ruleset "
    << o.ruleset << ", clock " << o.clock << " s, " << jobs_used << " jobs";
  return s.str();
}

int jobsUsed(const EvalOptions& o, int count) {
  const int j = o.jobs > 0 ? o.jobs : static_cast<int>(std::thread::hardware_concurrency());
  return std::clamp(j, 1, std::max(1, count));
}

void addCauses(int (&to)[kLossCauses], const int (&from)[kLossCauses]) {
  for (int k = 0; k < kLossCauses; ++k) to[k] += from[k];
}

void printCauses(std::ostream& os, const std::string& indent, const int (&c)[kLossCauses]) {
  os << indent << "lost turns by cause (the decided shot replayed without noise):\n";
  for (int k = 0; k < kLossCauses; ++k) {
    os << indent << "  " << std::left << std::setw(44) << lossCauseName(LossCause(k)) << c[k]
       << "\n";
  }
}

json causesJson(const int (&c)[kLossCauses]) {
  return {{"execution", c[0]}, {"position", c[1]}, {"selection", c[2]}};
}

json timeJson(const TimeStats& t) {
  return {{"median_s", t.median}, {"p90_s", t.p90}, {"max_s", t.max}, {"decisions", t.count}};
}

json proportionJson(const agent::Proportion& p) {
  return {
      {"hits", p.hits}, {"trials", p.trials}, {"rate", p.rate()}, {"ci95", {p.low(), p.high()}}};
}

json optionsJson(const EvalOptions& o) {
  return {{"games", o.games},       {"noise", o.noise},        {"seed", o.seed},
          {"player", o.player},     {"params", o.params_file}, {"threads", o.threads},
          {"opponent", o.opponent}, {"ruleset", o.ruleset},    {"clock_s", o.clock}};
}

OffBreakResult breakerGames(const EvalOptions& o, const std::string& opponent,
                            const std::string& label) {
  const auto t0 = std::chrono::steady_clock::now();
  const agent::LocalGameOptions lo = localOptions(o);
  buildPlayer(o.player, 1, o);  // fail before the pool starts on an unknown name or bad file
  buildPlayer(opponent, 1, o);
  const std::vector<GameTally> games = runGames(o.games, o, label, [&](int i) {
    const std::uint64_t gs = evalGameSeed(o.seed, i);
    auto p = buildPlayer(o.player, evalPlayerSeed(gs, 0), o);
    auto q = buildPlayer(opponent, evalPlayerSeed(gs, 1), o);
    return playTallied(*p, *q, gs, lo);
  });
  OffBreakResult r;
  r.games = o.games;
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
  r.seconds = secondsSince(t0);
  return r;
}

}  // namespace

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
    os << std::left << std::setw(24) << (std::string("lost: ") + turnLossName(TurnLoss(k)))
       << r.losses[k] << "\n";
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
  for (int k = 1; k < kTurnLossKinds; ++k) losses[turnLossName(TurnLoss(k))] = r.losses[k];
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
  return j.dump(2);
}

MatchResult evalMatch(const EvalOptions& o, const std::string& a, const std::string& b) {
  const auto t0 = std::chrono::steady_clock::now();
  const agent::LocalGameOptions lo = localOptions(o);
  buildPlayer(a, 1, o);
  buildPlayer(b, 1, o);
  const std::vector<GameTally> games = runGames(o.games, o, "eval match", [&](int i) {
    const std::uint64_t gs = evalGameSeed(o.seed, i);
    // Breaks alternate: A breaks the even games. Player seeds follow the player, not the side.
    auto pa = buildPlayer(a, evalPlayerSeed(gs, 0), o);
    auto pb = buildPlayer(b, evalPlayerSeed(gs, 1), o);
    return i % 2 == 0 ? playTallied(*pa, *pb, gs, lo) : playTallied(*pb, *pa, gs, lo);
  });
  MatchResult r;
  r.side[0].name = a;
  r.side[1].name = b;
  std::vector<double> think[2];
  for (std::size_t i = 0; i < games.size(); ++i) {
    const GameTally& g = games[i];
    const bool a_breaks = i % 2 == 0;
    const auto who = [&](int side) { return a_breaks ? side : 1 - side; };  // side -> player
    ++r.games;
    ++r.side[who(0)].breaks;
    for (int s = 0; s < 2; ++s) {
      MatchSide& m = r.side[who(s)];
      ++m.wins.trials;
      m.shots += g.side[s].shots;
      m.kept += g.side[s].kept;
      m.fouls += g.side[s].fouls;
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
  r.seconds = secondsSince(t0);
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
                            {"time_losses", m.time_losses},
                            {"bad_params", m.bad_params},
                            {"decision_time", timeJson(m.think)},
                            {"lost_turn_causes", causesJson(m.loss_causes)}});
  }
  j["seconds"] = r.seconds;
  return j.dump(2);
}

RunoutResult evalRunout(const EvalOptions& o, const std::vector<rules::GameState>& positions) {
  const auto t0 = std::chrono::steady_clock::now();
  const agent::LocalGameOptions lo = localOptions(o);
  buildPlayer(o.player, 1, o);
  const int n = static_cast<int>(positions.size());
  const std::vector<GameTally> games = runGames(n, o, "eval runout", [&](int i) {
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
  });
  RunoutResult r;
  r.positions = n;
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
  r.seconds = secondsSince(t0);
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
  return j.dump(2);
}

}  // namespace ghostball::cli
