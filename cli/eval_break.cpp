#include "cli/eval_break.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "rules/names.h"

namespace ghostball::cli {
namespace {

void printRow(const char* name, const rules::GameShot& s, const agent::BreakMeasure& m) {
  std::printf(
      "%-16s %7.3f %7.3f %7.3f %8.3f %6.3f %6.3f %6.3f  %5.1f%% [%5.1f, %5.1f]  %5.1f%%  %5.1f%%"
      "  %5.1f%%  %5.1f%%\n",
      name, s.params.a, s.params.b, s.params.theta, s.params.phi, s.params.v, s.cue_x, s.cue_y,
      100 * m.success.rate(), 100 * m.success.low(), 100 * m.success.high(),
      100 * m.with_shot.rate(), 100 * m.pocketed.rate(), 100 * m.kept.rate(),
      100 * m.open_balls.rate());
}

nlohmann::json toJson(const rules::GameShot& s, const agent::BreakMeasure& m) {
  return {{"a", s.params.a},
          {"b", s.params.b},
          {"theta", s.params.theta},
          {"phi", s.params.phi},
          {"v", s.params.v},
          {"cue_x", s.cue_x},
          {"cue_y", s.cue_y},
          {"successes", m.success.hits},
          {"samples", m.success.trials},
          {"success", m.success.rate()},
          {"ci95", {m.success.low(), m.success.high()}},
          {"with_shot", m.with_shot.rate()},
          {"pocketed", m.pocketed.rate()},
          {"open_balls", m.open_balls.rate()},
          {"kept", m.kept.rate()},
          {"kept_ci95", {m.kept.low(), m.kept.high()}}};
}

}  // namespace

std::string breakSearchCommand(const BreakSearchCliOptions& o) {
  std::ostringstream c;
  c << "ghostball break-search --noise " << o.noise << " --seed " << o.search.seed
    << " --particles " << o.search.particles << " --iterations " << o.search.iterations
    << " --samples " << o.search.samples << " --validation " << o.search.validation;
  if (o.ruleset != "fastfiz") c << " --ruleset " << o.ruleset;
  if (o.game != "eight") c << " --game " << o.game;
  if (o.search.open_weight != 0.0) c << " --open-weight " << o.search.open_weight;
  if (o.search.keep_turn) c << " --keep-turn";
  if (o.search.pocket_weight != 0.0) c << " --pocket-weight " << o.search.pocket_weight;
  return c.str();
}

int runBreakSearch(BreakSearchCliOptions o) {
  o.search.noise = o.noise > 0.0 ? physics::Noise::fastfiz(o.noise) : physics::Noise::none();
  o.search.ruleset = o.ruleset == "bca" ? rules::Ruleset::kBca : rules::Ruleset::kFastFiz;
  const std::optional<rules::GameType> game = rules::gameTypeFromName(o.game);
  if (!game) throw std::invalid_argument("unknown game '" + o.game + "' (known: eight, nine)");
  o.search.game = *game;
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const agent::BreakSearchResult r = agent::searchBreak(o.search, [&](int it, int n, double best) {
    std::fprintf(stderr, "break-search: iteration %d/%d, best objective %.3f, %.0f s\n", it, n,
                 best, elapsed());
  });
  const double secs = elapsed();
  std::printf("break search: %s\n", breakSearchCommand(o).c_str());
  std::printf("%d particles x %d iterations x %d samples; %lld simulations in %.1f s\n",
              o.search.particles, o.search.iterations, o.search.samples, r.simulations, secs);
  std::printf(
      "success on a fresh validation set of %d %s racks x noise draws (noise x%g), 95%% "
      "Wilson CI; 'shot': also a straight-in shot left; 'down': an object ball pocketed; 'kept': "
      "the breaker shoots again, a ball down or not; 'open': balls out of any cluster\n",
      o.search.validation, o.game.c_str(), o.noise);
  std::printf("%-16s %7s %7s %7s %8s %6s %6s %6s  %-21s  %6s  %6s  %6s  %6s\n", "break", "a mm",
              "b mm", "θ °", "φ °", "V m/s", "x m", "y m", "success", "shot", "down", "kept",
              "open");
  printRow("found", r.best, r.validation);
  printRow("fastfiz default", agent::fastFizDefaultBreak(), r.fastfiz_default);
  const std::vector<rules::GameShot> thesis = agent::thesisBreaks();
  for (std::size_t i = 0; i < thesis.size(); ++i) {
    const std::string name = std::string("thesis 4.1 (") + static_cast<char>('a' + i) + ")";
    printRow(name.c_str(), thesis[i], r.thesis[i]);
  }
  if (!o.json.empty()) {
    nlohmann::json j;
    j["command"] = breakSearchCommand(o);
    j["game"] = o.game;
    j["seconds"] = secs;
    j["found"] = toJson(r.best, r.validation);
    j["fastfiz_default"] = toJson(agent::fastFizDefaultBreak(), r.fastfiz_default);
    for (std::size_t i = 0; i < thesis.size(); ++i) {
      j["thesis"].push_back(toJson(thesis[i], r.thesis[i]));
    }
    std::ofstream out(o.json);
    if (!out) throw std::runtime_error("cannot write " + o.json);
    out << j.dump(2) << "\n";
  }
  return 0;
}

}  // namespace ghostball::cli
