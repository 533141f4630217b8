// `ghostball conform rules.json`: FastFiz's GameState::executeShot cases, run two ways
// (shared/fixtures/fastfiz/README.md, "Recommended comparison" item 5):
//   (a) rules only: prepareShot, then the pure judgeShot/applyVerdict fed with the fixture's
//       `events` and `physics_table_after` (no physics of ours decides anything, except the
//       two head-string y extremes, which the fixture's compact events do not carry: for a
//       TT_BEHIND_LINE shot they are taken from our own simulation of the same shot);
//   (b) full: executeShot with our physics.
// Both must match result, after.turn_type, cur_player_started, open_table, playing_solids and
// the two clocks exactly, and the table part of state_after per ball (state exact, position
// within max(1e-6 m, 100 × sensitivity), 1e-4 m instead of 1e-6 after a break, and at least
// 1e-5 m where `randomized_after`). rules.json records no sensitivity: for way (b) it is
// measured on our physics as the README defines it (phi ± 1e-12°); way (a) uses the floors.
//
// printReport's columns are the physics ones; for rules they read:
//   cases = both ways matched, outcome = way (a) matched, final = way (b) matched.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli/conform.h"
#include "physics/constants.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "physics/table_codec.h"
#include "rules/game.h"
#include "rules/game_codec.h"

namespace ghostball::cli {
namespace {

using nlohmann::json;
using rules::GameShot;
using rules::GameState;
using rules::RulesError;
using rules::ShotResult;

constexpr std::uint64_t kRngSeed = 1;

std::string fmt(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

GameState parseState(const std::string& text, const char* what) {
  auto parsed = rules::parseGameState(text);
  if (!parsed) {
    throw std::runtime_error(std::string(what) + ": " + physics::describe(parsed.error()));
  }
  return parsed.value();
}

GameShot shotFromCase(const json& s) {
  GameShot shot;
  const json& p = s.at("params");
  shot.params = {p.at("a").get<double>(), p.at("b").get<double>(), p.at("theta").get<double>(),
                 p.at("phi").get<double>(), p.at("v").get<double>()};
  shot.cue_x = s.at("cue_x").get<double>();
  shot.cue_y = s.at("cue_y").get<double>();
  shot.ball = s.at("ball").get<int>();
  // Out-of-range pockets (-1, 7, 12 in the fixtures) stay out of range in the 8-bit enum.
  shot.pocket = static_cast<physics::Pocket>(static_cast<std::uint8_t>(s.at("pocket").get<int>()));
  shot.decision =
      static_cast<rules::Decision>(static_cast<std::uint8_t>(s.at("decision").get<int>()));
  shot.time_spent = s.at("timeSpent").get<double>();
  return shot;
}

// The fixture's compact events [t, type, ball1, ball2 or -1, rail/pocket or -1] as a summary.
physics::ShotSummary summaryFromFixture(const json& events) {
  physics::ShotSummary sum;
  for (const json& e : events) {
    physics::Event ev;
    ev.time = e.at(0).get<double>();
    ev.type = static_cast<physics::EventType>(e.at(1).get<int>());
    ev.ball1 = e.at(2).get<int>();
    const int b2 = e.at(3).get<int>();
    ev.ball2 = b2 < 0 ? physics::kUnknownBall : b2;
    const int where = e.at(4).get<int>();
    if (ev.type == physics::EventType::kRailCollision) ev.rail = static_cast<physics::Rail>(where);
    if (ev.type == physics::EventType::kPocketed) ev.pocket = static_cast<physics::Pocket>(where);
    sum.add(ev);
  }
  // No positions in the compact form: the head-string extremes are filled in by the caller.
  sum.max_ball1_y_to_first_contact = -1.0;
  sum.min_ball1_y_to_first_contact = std::numeric_limits<double>::infinity();
  return sum;
}

const char* errorMessage(RulesError e) {
  switch (e) {
    case RulesError::kNone: return "";
    case RulesError::kNoCase: return "No case in preProcess of EightBallState";
    case RulesError::kSpotOutOfBounds: return "Could not spot ball, ball out of bounds";
    case RulesError::kCouldNotSpot: return "Could not spot ball";
  }
  return "";
}

struct Got {
  ShotResult result = ShotResult::kOk;
  RulesError error = RulesError::kNone;
  GameState state;
};

// The README's physics sensitivity, which rules.json does not record: the largest final position
// change of a ball in play in both runs when phi is moved by ±1e-12°, measured on our physics.
double sensitivity(physics::Simulator& sim, const physics::TableState& placed,
                   const physics::ShotParams& params) {
  physics::TableState base = placed;
  if (!sim.simulate(base, params).ok()) return 0.0;
  double worst = 0.0;
  for (double eps : {1e-12, -1e-12}) {
    physics::TableState t = placed;
    physics::ShotParams p = params;
    p.phi += eps;
    if (!sim.simulate(t, p).ok()) continue;
    for (int k = 0; k < t.count && k < base.count; ++k) {
      if (!physics::isInPlay(t.balls[k].state) || !physics::isInPlay(base.balls[k].state)) continue;
      worst = std::max(worst, std::hypot(t.balls[k].pos.x - base.balls[k].pos.x,
                                         t.balls[k].pos.y - base.balls[k].pos.y));
    }
  }
  return worst;
}

// Empty when `got` matches the case, else the first difference. `sens` is the sensitivity of
// the shot (0 for the rules-only way, whose table is the fixture's own).
std::string compare(const json& c, const Got& got, double sens) {
  const json& exc = c.at("exception");
  if (!exc.is_null()) {
    const std::string want = exc.at("message").get<std::string>();
    if (want != errorMessage(got.error)) {
      return "exception '" + std::string(errorMessage(got.error)) + "', want '" + want + "'";
    }
    return "";
  }
  if (got.error != RulesError::kNone) {
    return std::string("threw '") + errorMessage(got.error) + "', want a result";
  }
  const int want_result = c.at("result").at("int").get<int>();
  if (static_cast<int>(got.result) != want_result) {
    return "result " + std::to_string(static_cast<int>(got.result)) + ", want " +
           c.at("result").at("name").get<std::string>();
  }
  const json& after = c.at("after");
  const GameState& s = got.state;
  if (static_cast<int>(s.turn_type) != after.at("turn_type_int").get<int>()) {
    return "turn type " + std::to_string(static_cast<int>(s.turn_type)) + ", want " +
           after.at("turn_type").get<std::string>();
  }
  if (s.cur_player_started != after.at("cur_player_started").get<bool>()) {
    return "cur_player_started differs";
  }
  if (s.open_table != after.at("open_table").get<bool>()) return "open_table differs";
  if (s.solids != after.at("playing_solids").get<bool>()) return "playing_solids differs";
  if (s.time_left != after.at("time_left").get<double>()) {
    return "time_left " + fmt(s.time_left) + ", want " + fmt(after.at("time_left").get<double>());
  }
  if (s.time_left_opp != after.at("time_left_opp").get<double>()) {
    return "time_left_opp " + fmt(s.time_left_opp) + ", want " +
           fmt(after.at("time_left_opp").get<double>());
  }
  const GameState want = parseState(c.at("state_after").get<std::string>(), "state_after");
  const bool was_break = c.at("before").at("turn_type").get<std::string>() == "TT_BREAK";
  double tol = std::max(was_break ? 1e-4 : 1e-6, 100.0 * sens);
  if (c.at("randomized_after").get<bool>()) tol = std::max(tol, 1e-5);
  if (want.table.count != s.table.count) return "ball count differs";
  for (int k = 0; k < want.table.count; ++k) {
    const physics::Ball& w = want.table.balls[k];
    const physics::Ball& g = s.table.balls[k];
    if (w.id != g.id) return "ball order differs at index " + std::to_string(k);
    if (w.state != g.state) {
      return "ball " + std::to_string(w.id) + " is " + std::string(physics::ballStateName(g.state)) +
             ", want " + std::string(physics::ballStateName(w.state));
    }
    const double d = std::hypot(w.pos.x - g.pos.x, w.pos.y - g.pos.y);
    if (!(d <= tol)) {
      return "ball " + std::to_string(w.id) + " off by " + fmt(d) + " m (tol " + fmt(tol) + ")";
    }
  }
  return "";
}

}  // namespace

ConformReport conformRules(const json& fixture) {
  ConformReport report;
  report.kind = "rules";
  physics::Simulator sim;
  physics::Rng rng(kRngSeed);
  for (const json& c : fixture.at("cases")) {
    const std::string id = c.at("id");
    const std::string category = c.at("category");
    CategoryReport& cat = report.categories[category];
    ++cat.cases;
    ++report.total;

    const GameState before = parseState(c.at("state_before").get<std::string>(), id.c_str());
    const GameShot shot = shotFromCase(c.at("shot"));

    // The placed pre-shot table, for the sensitivity of the shot.
    double sens = 0.0;
    {
      GameState placed = before;
      physics::Rng scratch_rng(kRngSeed);
      if (rules::prepareShot(placed, shot, rules::Ruleset::kFastFiz, scratch_rng).needs_physics) {
        sens = sensitivity(sim, placed.table, shot.params);
      }
    }

    // (b) full.
    Got full;
    full.state = before;
    rules::ExecuteOptions options;
    options.on_impossible = rules::FailureState::kFastFiz;  // the fixtures record FastFiz's object
    const rules::ShotReport fr = rules::executeShot(full.state, shot, sim, rng, options);
    full.result = fr.result;
    full.error = fr.error;

    // (a) rules only.
    Got only;
    only.state = before;
    const rules::ShotReport pr = rules::prepareShot(only.state, shot, rules::Ruleset::kFastFiz, rng);
    only.result = pr.result;
    only.error = pr.error;
    if (pr.needs_physics) {
      const json& table_after = c.at("physics_table_after");
      if (table_after.is_null()) {
        // The fixture's physics did not produce a table: the shot was impossible. FastFiz leaves
        // the placed cue (and any partial motion, which the compact fixture does not record).
        only.result = ShotResult::kShotImpossible;
      } else {
        auto table = physics::parseTableState(table_after.get<std::string>());
        if (!table) throw std::runtime_error(id + ": physics_table_after: " +
                                             physics::describe(table.error()));
        physics::ShotSummary sum = summaryFromFixture(c.at("events"));
        if (only.state.turn_type == rules::TurnType::kBehindLine) {
          physics::TableState copy = only.state.table;
          const physics::ShotOutcome own = sim.simulate(copy, shot.params);
          sum.max_ball1_y_to_first_contact = own.summary.max_ball1_y_to_first_contact;
          sum.min_ball1_y_to_first_contact = own.summary.min_ball1_y_to_first_contact;
        }
        const rules::Verdict v = rules::judgeShot(only.state, shot, sum, table.value());
        only.error = rules::applyVerdict(only.state, v, table.value(), &rng);
        only.result = v.result;
      }
    }

    const std::string why_only = compare(c, only, 0.0);
    const std::string why_full = compare(c, full, sens);
    cat.outcome.add(why_only.empty());
    cat.final_state.add(why_full.empty());
    const bool ok = why_only.empty() && why_full.empty();
    cat.full.add(ok);
    report.matched += ok ? 1 : 0;
    if (!why_only.empty()) report.mismatches.push_back(id + " [" + category + "] rules-only: " + why_only);
    if (!why_full.empty()) report.mismatches.push_back(id + " [" + category + "] full: " + why_full);
  }
  return report;
}

}  // namespace ghostball::cli
