// `ghostball conform codec.json`: FastFiz's string formats and noise (spec §11, §12) against the
// codec fixtures. Every check is exact: canonical strings byte for byte, parsed values with ==,
// error kinds and FastFiz's messages, noise draws bit for bit.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/conform.h"
#include "cli/json_io.h"
#include "physics/noise.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "physics/table_codec.h"
#include "rules/game.h"
#include "rules/game_codec.h"

namespace ghostball::cli {
namespace {

using nlohmann::json;
using physics::CodecError;

// Collects the failed checks of one case.
struct CaseCheck {
  std::string id;
  std::vector<std::string> failures;
  void expect(bool ok, const std::string& what) {
    if (!ok) failures.push_back(what);
  }
};

std::string show(const std::string& s) {
  std::string out;
  for (char c : s.substr(0, 80)) out += c == '\n' ? std::string("\\n") : std::string(1, c);
  return "\"" + out + (s.size() > 80 ? "...\"" : "\"");
}

// The FastFiz error messages the fixtures record, and the error kinds they map to.
CodecError expectedErrorCode(const std::string& kind, const std::string& message) {
  if (message == "Unidentified gameType") return CodecError::kUnknownGameType;
  if (message == "Illegal turn type in input!\n") return CodecError::kIllegalTurnType;
  if (message == "Too many balls on table!\n") return CodecError::kTooManyBalls;
  if (kind == "noise" && message == "Factory returned NULL") return CodecError::kUnknownNoiseType;
  throw std::runtime_error("codec fixture: unknown error message " + show(message));
}

// FastFiz prints its own message for the errors it raises; the harness's "Factory returned
// NULL" stands for Noise::Factory's NULL, which has no message of its own.
bool messageMatches(const std::string& kind, const std::string& expected,
                    const physics::ParseError& e) {
  if (kind == "noise") return true;
  return e.message == expected;
}

void checkError(CaseCheck& cc, const json& c, const physics::ParseError& got, bool parsed_ok) {
  const std::string kind = c.at("kind");
  const std::string expected = c.at("error");
  if (parsed_ok) {
    cc.expect(false, "expected error " + show(expected) + ", parsed fine");
    return;
  }
  const CodecError code = expectedErrorCode(kind, expected);
  cc.expect(got.code == code, "error kind " + std::string(physics::codecErrorName(got.code)) +
                                  ", expected " + std::string(physics::codecErrorName(code)));
  cc.expect(messageMatches(kind, expected, got),
            "error message " + show(got.message) + ", expected " + show(expected));
}

void checkBalls(CaseCheck& cc, const physics::TableState& t, const json& balls,
                const std::string& what) {
  cc.expect(
      t.count == static_cast<int>(balls.size()),
      what + " ball count " + std::to_string(t.count) + " vs " + std::to_string(balls.size()));
  for (int i = 0; i < t.count && i < static_cast<int>(balls.size()); ++i) {
    const json& e = balls[static_cast<std::size_t>(i)];
    const physics::Ball& b = t.balls[static_cast<std::size_t>(i)];
    const bool same = b.id == e.at("id").get<int>() &&
                      static_cast<int>(b.state) == e.at("state_int").get<int>() &&
                      b.pos.x == e.at("x").get<double>() && b.pos.y == e.at("y").get<double>() &&
                      b.vel == physics::Vec2{} && b.spin == physics::Vec3{};
    cc.expect(same, what + " ball[" + std::to_string(i) + "] differs");
  }
}

void checkTableState(CaseCheck& cc, const json& c) {
  const std::string input = c.at("input");
  const auto parsed = physics::parseTableState(input);
  if (!c.at("error").is_null()) {
    checkError(cc, c, parsed.error(), parsed.ok());
    return;
  }
  if (!parsed.ok()) {
    cc.expect(false, "parse failed: " + physics::describe(parsed.error()));
    return;
  }
  const physics::TableState& t = parsed.value();
  const json& p = c.at("parsed");
  cc.expect(t.count == p.at("num_balls").get<int>(), "num_balls");
  checkBalls(cc, t, p.at("balls"), "parsed");
  const std::string canonical = physics::formatTableState(t);
  cc.expect(canonical == c.at("canonical").get<std::string>(),
            "canonical " + show(canonical) + " vs " + show(c.at("canonical")));
  const auto again = physics::parseTableState(canonical);
  const bool fixpoint =
      again.ok() && physics::formatTableState(again.value()) == canonical && again.value() == t;
  cc.expect(fixpoint == c.at("canonical_is_fixpoint").get<bool>(), "canonical_is_fixpoint");
  if (c.value("subcategory", "").find("server") != std::string::npos) {
    // The server's own encoding of the same table, byte for byte.
    cc.expect(physics::formatTableStateServer(t) == input,
              "server encoding " + show(physics::formatTableStateServer(t)));
  }
}

void checkGameState(CaseCheck& cc, const json& c) {
  const std::string input = c.at("input");
  const auto parsed = rules::parseGameState(input);
  if (!c.at("error").is_null()) {
    checkError(cc, c, parsed.error(), parsed.ok());
    return;
  }
  if (!parsed.ok()) {
    cc.expect(false, "parse failed: " + physics::describe(parsed.error()));
    return;
  }
  const rules::GameState& g = parsed.value();
  const json& p = c.at("parsed");
  cc.expect(static_cast<int>(g.game_type) == p.at("game_type_int").get<int>(), "game_type");
  cc.expect(static_cast<int>(g.turn_type) == p.at("turn_type_int").get<int>(), "turn_type");
  cc.expect(g.time_left == p.at("time_left").get<double>(), "time_left");
  cc.expect(g.time_left_opp == p.at("time_left_opp").get<double>(), "time_left_opp");
  cc.expect(g.cur_player_started == p.at("cur_player_started").get<bool>(), "cur_player_started");
  cc.expect(g.open_table == p.at("open_table").get<bool>(), "open_table");
  cc.expect(g.solids == p.at("playing_solids").get<bool>(), "playing_solids");
  cc.expect(g.table.count == p.at("num_balls").get<int>(), "num_balls");
  cc.expect(physics::formatTableState(g.table) == p.at("table_state").get<std::string>(),
            "embedded table string");
  // The library's predicates (spec §10.1) against FastFiz's getters.
  cc.expect(rules::isTerminal(g) == p.at("terminal").get<bool>(), "terminal");
  cc.expect(rules::isPositionRequired(g) == p.at("position_required").get<bool>(),
            "position_required");
  cc.expect(rules::isShotRequired(g) == p.at("shot_required").get<bool>(), "shot_required");
  cc.expect(rules::isDecisionAllowed(g) == p.at("decision_allowed").get<bool>(),
            "decision_allowed");
  const std::string canonical = rules::formatGameState(g);
  cc.expect(canonical == c.at("canonical").get<std::string>(),
            "canonical " + show(canonical) + " vs " + show(c.at("canonical")));
  const auto again = rules::parseGameState(canonical);
  const bool fixpoint = again.ok() && rules::formatGameState(again.value()) == canonical;
  cc.expect(fixpoint == c.at("canonical_is_fixpoint").get<bool>(), "canonical_is_fixpoint");
  if (c.value("subcategory", "").find("server") != std::string::npos) {
    cc.expect(rules::formatGameStateServer(g) == input,
              "server encoding " + show(rules::formatGameStateServer(g)));
  }
}

void checkNoise(CaseCheck& cc, const json& c) {
  const std::string input = c.at("input");
  const auto parsed = physics::parseNoise(input);
  if (!c.at("error").is_null()) {
    checkError(cc, c, parsed.error(), parsed.ok());
    return;
  }
  if (!parsed.ok()) {
    cc.expect(false, "parse failed: " + physics::describe(parsed.error()));
    return;
  }
  const physics::Noise& n = parsed.value();
  const json& p = c.at("parsed");
  cc.expect(static_cast<int>(n.kind) == p.at("noise_type").get<int>(), "noise_type");
  if (p.contains("sigma")) {
    const physics::ShotParams s = shotFromJson(p.at("sigma"));
    cc.expect(n.sigma == physics::NoiseSigmas{s.a, s.b, s.theta, s.phi, s.v}, "sigma");
  }
  const std::string canonical = physics::formatNoise(n);
  cc.expect(canonical == c.at("canonical").get<std::string>(),
            "canonical " + show(canonical) + " vs " + show(c.at("canonical")));
  if (c.value("subcategory", "").find("server") != std::string::npos) {
    cc.expect(physics::formatNoiseServer(n) == input,
              "server encoding " + show(physics::formatNoiseServer(n)));
  }
  if (!c.contains("apply_noise")) return;
  const json& an = c.at("apply_noise");
  const json& rng_spec = c.at("gsl_rng");
  if (rng_spec.at("type") != "mt19937") throw std::runtime_error("codec fixture: rng type");
  const auto seed = rng_spec.at("seed").get<std::uint64_t>();
  const physics::ShotParams base = shotFromJson(an.at("base_shot"));
  physics::Rng rng(seed);
  const json& first = an.at("first_samples_after_seed");
  for (std::size_t k = 0; k < first.size(); ++k) {
    const physics::ShotParams got = n.applied(base, rng);
    cc.expect(got == shotFromJson(first[k]), "noisy shot " + std::to_string(k) + " differs");
  }
  // The statistics of `samples` draws from the same seed: means and standard deviations of the
  // deltas agree to rounding (the same stream), which fixes the order and the units.
  const int samples = an.at("samples").get<int>();
  rng.seed(seed);
  double sum[5] = {}, sum2[5] = {};
  for (int k = 0; k < samples; ++k) {
    const physics::ShotParams got = n.applied(base, rng);
    const double d[5] = {got.a - base.a, got.b - base.b, got.theta - base.theta, got.phi - base.phi,
                         got.v - base.v};
    for (int i = 0; i < 5; ++i) sum[i] += d[i], sum2[i] += d[i] * d[i];
  }
  static constexpr const char* kNames[] = {"a", "b", "theta", "phi", "v"};
  const json& stats = an.at("delta_stats");
  for (int i = 0; i < 5; ++i) {
    const double mean = sum[i] / samples;
    const double var = std::max(0.0, sum2[i] / samples - mean * mean);
    const double std_dev = std::sqrt(var);
    const double want_mean = stats.at(kNames[i]).at("mean").get<double>();
    const double want_std = stats.at(kNames[i]).at("std").get<double>();
    const double scale = std::max(want_std, 1e-300);
    cc.expect(std::abs(mean - want_mean) <= 1e-9 * scale + 1e-15,
              std::string("delta mean ") + kNames[i]);
    cc.expect(std::abs(std_dev - want_std) <= 1e-9 * scale + 1e-15,
              std::string("delta std ") + kNames[i]);
  }
}

void checkGameShotLog(CaseCheck& cc, const json& c) {
  const std::string text = c.at("log_text");
  const auto parsed = rules::parseLog(text);
  if (!parsed.ok()) {
    cc.expect(false, "log parse failed: " + physics::describe(parsed.error()));
    return;
  }
  const auto& entries = parsed.value();
  using Tag = rules::LogEntry::Tag;
  const bool layout = entries.size() == 3 && entries[0].tag == Tag::kGameType &&
                      entries[1].tag == Tag::kState && entries[2].tag == Tag::kShot;
  cc.expect(layout, "expected GTYPE, STATE, SHOT lines");
  if (!layout) return;
  const rules::GameState& state = entries[1].state;
  const rules::LogShot& s = entries[2].shot;
  cc.expect(entries[0].game_type == state.game_type, "GTYPE vs STATE game type");
  // The SHOT line records the shot the fixture lists, field by field.
  const json& shot = c.at("shot");
  cc.expect(s.executed == shotFromJson(shot.at("params")), "executed params");
  cc.expect(s.cue_x == shot.at("cue_x").get<double>(), "cue_x");
  cc.expect(s.cue_y == shot.at("cue_y").get<double>(), "cue_y");
  cc.expect(s.ball == shot.at("ball").get<int>(), "ball");
  cc.expect(static_cast<int>(s.pocket) == shot.at("pocket").get<int>(), "pocket");
  cc.expect(static_cast<int>(s.decision) == shot.at("decision").get<int>(), "decision");
  cc.expect(s.time_spent == shot.at("timeSpent").get<double>(), "timeSpent");
  const bool noisy = c.value("subcategory", "").find("with_noise") != std::string::npos;
  cc.expect(noisy == (s.noise.kind == physics::Noise::Kind::kGaussian), "noise type");
  cc.expect(noisy || s.noiseless == s.executed, "noiseless params of a noiseless shot");
  if (noisy) {
    // The executed parameters are the submitted ones plus draws of that noise.
    const double d[5] = {s.executed.a - s.noiseless.a, s.executed.b - s.noiseless.b,
                         s.executed.theta - s.noiseless.theta, s.executed.phi - s.noiseless.phi,
                         s.executed.v - s.noiseless.v};
    const double sig[5] = {s.noise.sigma.a, s.noise.sigma.b, s.noise.sigma.theta, s.noise.sigma.phi,
                           s.noise.sigma.v};
    bool plausible = true;
    for (int i = 0; i < 5; ++i) plausible = plausible && std::abs(d[i]) <= 6 * sig[i];
    cc.expect(plausible, "noise deltas beyond 6 sigma");
  }
  // Writing the same records reproduces FastFiz's text byte for byte (sticky precision too).
  rules::LogWriter w;
  w.gameType(state.game_type);
  w.state(state);
  w.shot(s);
  cc.expect(w.text() == text, "LogWriter text " + show(w.text()));
  // The logged duration is our physics' duration of the executed shot from the logged state.
  rules::GameState placed = state;
  if (placed.turn_type == rules::TurnType::kBreak ||
      placed.turn_type == rules::TurnType::kBehindLine ||
      placed.turn_type == rules::TurnType::kBallInHand) {
    placed.table.setBall(physics::kCueBall, physics::BallState::kStationary, {s.cue_x, s.cue_y});
  }
  const physics::ShotOutcome out = physics::simulateShot(placed.table, s.executed);
  cc.expect(out.ok(), "the logged shot does not execute");
  // A break is chaotic at the 1e-7..1e-4 m level (fixture README); its last event time too.
  cc.expect(
      std::abs(out.summary.duration - s.duration) <= 1e-6 * std::max(1.0, s.duration),
      "duration " + std::to_string(out.summary.duration) + " vs " + std::to_string(s.duration));
  // submit_shot's XML-RPC arguments: identification, then GameShot's fields in order.
  cc.expect(c.at("xmlrpc_signature").get<std::string>() == rules::kSubmitShotSignature,
            "xmlrpc signature");
  const json& args = c.at("xmlrpc_submit_shot_args");
  const bool args_ok =
      args.size() == 15 && args[4].get<double>() == s.executed.a &&
      args[5].get<double>() == s.executed.b && args[6].get<double>() == s.executed.theta &&
      args[7].get<double>() == s.executed.phi && args[8].get<double>() == s.executed.v &&
      args[9].get<double>() == s.cue_x && args[10].get<double>() == s.cue_y &&
      args[11].get<int>() == s.ball && args[12].get<int>() == static_cast<int>(s.pocket) &&
      args[13].get<int>() == static_cast<int>(s.decision) && args[14].get<double>() == s.time_spent;
  cc.expect(args_ok, "xmlrpc submit_shot argument order");
}

}  // namespace

ConformReport conformCodec(const nlohmann::json& fixture) {
  ConformReport report;
  report.kind = "codec";
  for (const json& c : fixture.at("cases")) {
    CaseCheck cc;
    cc.id = c.at("id").get<std::string>();
    const std::string kind = c.at("kind");
    if (kind == "table_state") {
      checkTableState(cc, c);
    } else if (kind == "game_state") {
      checkGameState(cc, c);
    } else if (kind == "noise") {
      checkNoise(cc, c);
    } else if (kind == "game_shot_log") {
      checkGameShotLog(cc, c);
    } else {
      throw std::runtime_error("codec fixture: unknown kind '" + kind + "'");
    }
    CategoryReport& cat = report.categories[kind];
    ++cat.cases;
    const bool ok = cc.failures.empty();
    cat.full.add(ok);
    // "outcome": parsed vs error as FastFiz did (the first failure names it otherwise).
    const bool outcome_ok =
        std::none_of(cc.failures.begin(), cc.failures.end(), [](const std::string& f) {
          return f.rfind("parse failed", 0) == 0 || f.rfind("expected error", 0) == 0 ||
                 f.rfind("error kind", 0) == 0 || f.rfind("log parse failed", 0) == 0;
        });
    cat.outcome.add(outcome_ok);
    ++report.total;
    report.matched += ok ? 1 : 0;
    for (const std::string& f : cc.failures) report.mismatches.push_back(cc.id + ": " + f);
  }
  return report;
}

}  // namespace ghostball::cli
