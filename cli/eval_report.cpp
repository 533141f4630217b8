// Formatting shared by the eval commands.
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
          {"opponent", o.opponent}, {"ruleset", o.ruleset},    {"clock_s", o.clock},
          {"game", o.game}};
}

}  // namespace ghostball::cli::report
