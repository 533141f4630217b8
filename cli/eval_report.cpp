// Formatting shared by the eval commands.
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <numeric>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/eval.h"
#include "cli/eval_report.h"

namespace ghostball::cli::report {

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
  s << "game " << o.game << ", noise x" << o.noise << (o.noise > 0 ? "" : " (none)") << ", seed "
    << o.seed << ", ruleset " << o.ruleset << ", clock " << o.clock << " s, " << jobs_used
    << " jobs";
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
  os << indent
     << "lost turns by cause (the decided shot replayed without noise, then 100 times with it):\n";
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
          {"opponent", o.opponent}, {"ruleset", o.ruleset},    {"clock_s", o.clock},
          {"game", o.game}};
}

EvalOptions optionsFromJson(const json& j) {
  EvalOptions o;
  o.games = j.value("games", o.games);
  o.noise = j.value("noise", o.noise);
  o.seed = j.value("seed", o.seed);
  o.player = j.value("player", o.player);
  o.params_file = j.value("params", o.params_file);
  o.threads = j.value("threads", o.threads);
  o.opponent = j.value("opponent", o.opponent);
  o.ruleset = j.value("ruleset", o.ruleset);
  o.clock = j.value("clock_s", o.clock);
  o.game = j.value("game", o.game);
  o.params_b_file = j.value("params_b", o.params_b_file);
  o.paired = j.value("paired", o.paired);
  return o;
}

namespace {

// GameEnd's names in the JSON, in the enum's order.
constexpr const char* kGameEndNames[] = {"won",         "conceded",  "draw",
                                         "rules error", "time loss", "stopped"};

template <std::size_t N>
int nameIndex(const char* const (&names)[N], const std::string& name, const char* what) {
  for (std::size_t k = 0; k < N; ++k) {
    if (name == names[k]) return static_cast<int>(k);
  }
  throw std::invalid_argument(std::string("per_game: unknown ") + what + " '" + name + "'");
}

}  // namespace

json tallyJson(const GameTally& g) {
  json sides = json::array();
  for (const SideTally& s : g.side) {
    json lost = json::array();
    for (const LostPosition& p : s.lost_positions) lost.push_back({p.comment, p.state});
    sides.push_back({{"shots", s.shots},
                     {"kept", s.kept},
                     {"break_shots", s.break_shots},
                     {"break_kept", s.break_kept},
                     {"breaks_pocketing", s.breaks_pocketing},
                     {"visits", s.visits},
                     {"decisions", s.decisions},
                     {"fouls", s.fouls},
                     {"balls_pocketed", s.balls_pocketed},
                     {"safeties", s.safeties},
                     {"safeties_opponent_missed", s.safeties_opponent_missed},
                     {"safeties_opponent_potted", s.safeties_opponent_potted},
                     {"loss_causes", s.loss_causes},
                     {"first_loss", turnLossName(s.first_loss)},
                     {"ran_out", s.ran_out},
                     {"think_s", s.think_s},
                     {"lost_positions", lost}});
  }
  return {{"game", g.index},
          {"winner", g.result.winner},
          {"end", kGameEndNames[static_cast<int>(g.result.end)]},
          {"off_break_win", g.result.off_break_win},
          {"bad_params", g.result.bad_params},
          {"sides", sides}};
}

GameTally tallyFromJson(const json& j) {
  GameTally g;
  g.index = j.at("game").get<int>();
  g.result.winner = j.at("winner").get<int>();
  g.result.end = static_cast<agent::GameEnd>(
      nameIndex(kGameEndNames, j.at("end").get<std::string>(), "game end"));
  g.result.off_break_win = j.at("off_break_win").get<bool>();
  for (int k = 0; k < 2; ++k) g.result.bad_params[k] = j.at("bad_params").at(k).get<int>();
  const char* loss_names[kTurnLossKinds];
  for (int k = 0; k < kTurnLossKinds; ++k) loss_names[k] = turnLossName(TurnLoss(k));
  for (int k = 0; k < 2; ++k) {
    const json& js = j.at("sides").at(k);
    SideTally& s = g.side[k];
    s.shots = js.at("shots").get<int>();
    s.kept = js.at("kept").get<int>();
    s.break_shots = js.at("break_shots").get<int>();
    s.break_kept = js.at("break_kept").get<int>();
    s.breaks_pocketing = js.at("breaks_pocketing").get<int>();
    s.visits = js.at("visits").get<int>();
    s.decisions = js.at("decisions").get<int>();
    s.fouls = js.at("fouls").get<int>();
    s.balls_pocketed = js.at("balls_pocketed").get<int>();
    s.safeties = js.at("safeties").get<int>();
    s.safeties_opponent_missed = js.at("safeties_opponent_missed").get<int>();
    s.safeties_opponent_potted = js.at("safeties_opponent_potted").get<int>();
    for (int c = 0; c < kLossCauses; ++c) s.loss_causes[c] = js.at("loss_causes").at(c).get<int>();
    s.first_loss =
        TurnLoss(nameIndex(loss_names, js.at("first_loss").get<std::string>(), "turn loss"));
    s.ran_out = js.at("ran_out").get<bool>();
    s.think_s = js.at("think_s").get<std::vector<double>>();
    for (const json& p : js.at("lost_positions")) {
      s.lost_positions.push_back({p.at(0).get<std::string>(), p.at(1).get<std::string>()});
    }
  }
  return g;
}

void addShardJson(json& j, const EvalOptions& o, const std::vector<GameTally>& games) {
  j["shard"] = std::to_string(o.shard.index) + "/" + std::to_string(o.shard.count);
  json per_game = json::array();
  for (const GameTally& g : games) per_game.push_back(tallyJson(g));
  j["per_game"] = std::move(per_game);
}

}  // namespace ghostball::cli::report
