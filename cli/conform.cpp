#include "cli/conform.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "cli/json_io.h"
#include "cli/oracle.h"
#include "physics/simulator.h"
#include "physics/table_codec.h"

namespace ghostball::cli {
namespace {

using nlohmann::json;
using physics::EventType;

constexpr double kTimeTolerance = 1e-9;          // s
constexpr double kEventDataRelTolerance = 1e-6;  // relative, on 12-digit rounded data
constexpr double kEventDataAbsFloor = 1e-9;

std::string fmt(double v) {
  std::ostringstream o;
  o << std::setprecision(3) << v;
  return o.str();
}

physics::ShotError expectedError(const json& c) {
  if (c.at("outcome") == "ok") return physics::ShotError::kNone;
  const json& e = c.at("exception");
  if (e.at("kind") == "BadShotException") {
    const std::string type = e.at("type");
    if (type == "INVALID_CUE_PARAMS") return physics::ShotError::kInvalidCueParams;
    if (type == "POOLFIZ_ERROR") return physics::ShotError::kPoolfizError;
    throw std::runtime_error("unexpected BadShotException type " + type);
  }
  return physics::ShotError::kZeroVector;  // the only C-string exception of the physics
}

std::string where(const json& e) {
  if (e.contains("rail") && !e["rail"].is_null()) return e["rail"].get<std::string>();
  if (e.contains("pocket") && !e["pocket"].is_null()) return e["pocket"].get<std::string>();
  return "";
}

int ballOrMinus(const json& v) {
  return v.is_null() ? -1 : v.get<int>();
}

// Identity of an event without its data: "BALL_COLLISION 0-1", "RAIL_COLLISION 3 S_RAIL".
std::string label(const json& e) {
  std::string s = e.at("type").get<std::string>() + " " + std::to_string(e.at("b1").get<int>());
  if (!e.at("b2").is_null()) s += "-" + std::to_string(e.at("b2").get<int>());
  const std::string w = where(e);
  if (!w.empty()) s += " " + w;
  return s;
}

bool sameData(const json& a, const json& b, std::string& why, const char* name) {
  if (a.size() != b.size()) {
    why = std::string(name) + " length differs";
    return false;
  }
  if (a[0].get<int>() != b[0].get<int>()) {
    why = std::string(name) + " state " + std::to_string(a[0].get<int>()) + " vs " +
          std::to_string(b[0].get<int>());
    return false;
  }
  // "Within 1e-6 relative" is read per vector (position, velocity, spin): a component that is
  // the small remainder of a cancellation (wx = 1e-3 on a ball spinning at 50 rad/s) carries
  // the vector's absolute rounding, not its own relative one.
  static constexpr const char* kVectors[] = {"r", "v", "w"};
  for (std::size_t vec = 0; vec < 3; ++vec) {
    const std::size_t k = 1 + 2 * vec;
    const std::size_t dims = vec == 2 ? 3 : 2;
    if (k + dims > a.size()) break;
    double diff2 = 0, norm_a2 = 0, norm_b2 = 0;
    for (std::size_t c = 0; c < dims; ++c) {
      const double x = a[k + c].get<double>(), y = b[k + c].get<double>();
      diff2 += (x - y) * (x - y);
      norm_a2 += x * x;
      norm_b2 += y * y;
    }
    const double scale = std::sqrt(std::max(norm_a2, norm_b2));
    if (std::sqrt(diff2) > kEventDataRelTolerance * scale + kEventDataAbsFloor) {
      why = std::string(name) + "." + kVectors[vec] + " differs by " + fmt(std::sqrt(diff2)) +
            " (norm " + fmt(scale) + ")";
      return false;
    }
  }
  return true;
}

bool sameEvent(const json& got, const json& want, std::string& why) {
  if (label(got) != label(want)) {
    why = "got " + label(got) + ", want " + label(want);
    return false;
  }
  const double dt = std::fabs(got.at("t").get<double>() - want.at("t").get<double>());
  if (dt > kTimeTolerance) {
    why = label(want) + " time differs by " + fmt(dt) + " s";
    return false;
  }
  if (!sameData(got.at("d1"), want.at("d1"), why, "d1")) return false;
  if (want.contains("d2") && !want["d2"].is_null() &&
      !sameData(got.at("d2"), want.at("d2"), why, "d2")) {
    return false;
  }
  return true;
}

bool sameEventSequence(const json& got, const json& want, std::string& why) {
  const std::size_t n = std::min(got.size(), want.size());
  for (std::size_t k = 0; k < n; ++k) {
    if (!sameEvent(got[k], want[k], why)) {
      why = "event " + std::to_string(k) + ": " + why;
      return false;
    }
  }
  if (got.size() != want.size()) {
    why = std::to_string(got.size()) + " events, want " + std::to_string(want.size());
    return false;
  }
  return true;
}

// The README's fallback where the event order is chaotic: the multiset of POCKETED events and
// the first event of each ball (its type, partner, rail or pocket).
bool sameLooseEvents(const json& got, const json& want, std::string& why) {
  auto pocketed = [](const json& evs) {
    std::vector<std::string> out;
    for (const json& e : evs) {
      if (e.at("type") == "POCKETED") out.push_back(label(e));
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  if (pocketed(got) != pocketed(want)) {
    why = "pocketed balls differ";
    return false;
  }
  auto firsts = [](const json& evs) {
    std::map<int, std::string> out;
    for (const json& e : evs) {
      for (int b : {ballOrMinus(e.at("b1")), ballOrMinus(e.at("b2"))}) {
        if (b >= 0 && !out.count(b)) out[b] = label(e);
      }
    }
    return out;
  };
  const auto fg = firsts(got);
  const auto fw = firsts(want);
  for (const auto& [ball, lab] : fw) {
    const auto it = fg.find(ball);
    if (it == fg.end() || it->second != lab) {
      why = "first event of ball " + std::to_string(ball) + ": got " +
            (it == fg.end() ? std::string("none") : it->second) + ", want " + lab;
      return false;
    }
  }
  if (fg.size() != fw.size()) {
    why = "a ball has events only in one run";
    return false;
  }
  return true;
}

const json* firstCollision(const json& events) {
  for (const json& e : events) {
    if (e.at("type") == "BALL_COLLISION") return &e;
  }
  return nullptr;
}

}  // namespace

ConformReport conformPhysics(const json& fixture) {
  ConformReport report;
  report.kind = "physics";
  physics::Simulator sim;
  physics::EventLog log;
  for (const json& c : fixture.at("cases")) {
    const std::string id = c.at("id");
    const std::string category = c.at("category");
    CategoryReport& cat = report.categories[category];
    ++cat.cases;
    ++report.total;
    const std::string tag = id + " [" + category + "/" + c.value("subcategory", "") + "] ";
    auto fail = [&](const std::string& what, const std::string& why) {
      report.mismatches.push_back(tag + what + ": " + why);
    };

    physics::TableState state = tableStateFromJson(c.at("input"));
    const physics::ShotParams shot = shotFromJson(c.at("shot"));
    log.clear();
    const physics::ShotOutcome out = sim.simulate(state, shot, &log);

    const std::uint32_t want_bits = c.at("precondition").at("bits").get<std::uint32_t>();
    const physics::ShotError want_error = expectedError(c);
    const bool outcome_ok = out.precondition_bits == want_bits && out.error == want_error;
    cat.outcome.add(outcome_ok);
    bool all_ok = outcome_ok;
    if (!outcome_ok) {
      fail("outcome", "bits " + std::to_string(out.precondition_bits) + " vs " +
                          std::to_string(want_bits) + ", " +
                          std::string(physics::shotErrorName(out.error)) + " vs " +
                          std::string(physics::shotErrorName(want_error)));
    }
    if (!outcome_ok || want_error != physics::ShotError::kNone) {
      cat.full.add(all_ok);
      report.matched += all_ok ? 1 : 0;
      continue;
    }

    // FastFiz's output string is exact: its doubles are FastFiz's final positions.
    const auto want_final =
        physics::parseTableState(c.at("output").at("table_state").get<std::string>());
    if (!want_final) throw std::runtime_error(id + ": output.table_state does not parse");
    const bool identical = bitIdentical(state, want_final.value());
    report.bit_identical.add(identical);
    if (!identical) fail("bit-identical", "final table differs from FastFiz's in some bit");

    json got_events = json::array();
    for (const physics::Event& e : log) got_events.push_back(eventToJson(e));
    const json& want_events = c.at("events");
    std::string why;

    if (c.at("sensitive").get<bool>()) {
      bool ok = !got_events.empty() && !want_events.empty() &&
                sameData(got_events[0].at("d1"), want_events[0].at("d1"), why, "cue strike d1");
      if (ok) {
        const json* g = firstCollision(got_events);
        const json* w = firstCollision(want_events);
        if ((g == nullptr) != (w == nullptr)) {
          ok = false;
          why = "first collision present in only one run";
        } else if (g && (label(*g) != label(*w) ||
                         std::fabs(g->at("t").get<double>() - w->at("t").get<double>()) >
                             kTimeTolerance)) {
          ok = false;
          why = "first collision got " + label(*g) + ", want " + label(*w);
        }
      }
      cat.sensitive.add(ok);
      if (!ok) fail("sensitive", why);
      all_ok = all_ok && ok;
    } else {
      const json& sens = c.at("sensitivity").at("1e-12");
      const double floor = category == "break" ? 1e-4 : 1e-6;
      const double tol = std::max(floor, 100.0 * sens.at("max_disp").get<double>());
      const json& want_balls = c.at("output").at("balls");
      bool final_ok = static_cast<int>(want_balls.size()) == state.count;
      if (!final_ok) why = "ball count differs";
      for (int k = 0; final_ok && k < state.count; ++k) {
        const json& w = want_balls[k];
        const physics::Ball& g = state.balls[k];
        if (g.id != w.at("id").get<int>() || static_cast<int>(g.state) != w.at("state_int")) {
          final_ok = false;
          why = "ball " + std::to_string(w.at("id").get<int>()) + " ends " +
                std::string(physics::ballStateName(g.state)) + ", want " +
                w.at("state").get<std::string>();
          break;
        }
        const double dist =
            std::hypot(g.pos.x - w.at("x").get<double>(), g.pos.y - w.at("y").get<double>());
        if (dist > tol) {
          final_ok = false;
          why = "ball " + std::to_string(g.id) + " position off by " + fmt(dist) + " m (tol " +
                fmt(tol) + ")";
        }
      }
      cat.final_state.add(final_ok);
      if (!final_ok) fail("final", why);
      all_ok = all_ok && final_ok;

      if (!sens.at("events_differ").get<bool>()) {
        const bool ok = sameEventSequence(got_events, want_events, why);
        cat.events.add(ok);
        if (!ok) fail("events", why);
        all_ok = all_ok && ok;
      } else {
        const bool ok = sameLooseEvents(got_events, want_events, why);
        cat.events_loose.add(ok);
        if (!ok) fail("events_loose", why);
        all_ok = all_ok && ok;
      }
    }
    // Beyond the README's comparison: being bit-exact, the whole event log matches strictly
    // even where FastFiz's own order is chaotic (sensitive and events_differ cases).
    const bool strict_ok = sameEventSequence(got_events, want_events, why);
    report.events_strict_all.add(strict_ok);
    if (!strict_ok) fail("events_strict_all", why);
    all_ok = all_ok && strict_ok;
    cat.full.add(all_ok);
    report.matched += all_ok ? 1 : 0;
  }
  return report;
}

ConformReport conformFile(const std::string& path) {
  if (path.ends_with(".txt.gz") || path.ends_with(".txt")) {
    return conformOracle(readOracleFile(path));
  }
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  json fixture;
  try {
    fixture = json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  const std::string format = fixture.value("format", "");
  if (format.rfind("fastfiz-physics-fixtures/", 0) == 0) return conformPhysics(fixture);
  if (format.rfind("fastfiz-rules-fixtures/", 0) == 0) return conformRules(fixture);
  if (format.rfind("fastfiz-codec-fixtures/", 0) == 0) return conformCodec(fixture);
  throw std::runtime_error(path + ": unknown fixture format '" + format + "'");
}

void printReport(std::ostream& os, const ConformReport& r, int max_mismatches) {
  auto cell = [](const CheckCount& c) {
    return c.checked == 0 ? std::string("-")
                          : std::to_string(c.matched) + "/" + std::to_string(c.checked);
  };
  os << std::left << std::setw(14) << "category" << std::setw(13) << "cases" << std::setw(13)
     << "outcome" << std::setw(13) << "final" << std::setw(13) << "events" << std::setw(13)
     << "events_loose" << std::setw(11) << "sensitive"
     << "\n";
  for (const auto& [name, c] : r.categories) {
    os << std::setw(14) << name << std::setw(13) << cell(c.full) << std::setw(13) << cell(c.outcome)
       << std::setw(13) << cell(c.final_state) << std::setw(13) << cell(c.events) << std::setw(13)
       << cell(c.events_loose) << std::setw(11) << cell(c.sensitive) << "\n";
  }
  const int shown = std::min<int>(max_mismatches, static_cast<int>(r.mismatches.size()));
  if (shown > 0) os << "first " << shown << " of " << r.mismatches.size() << " mismatches:\n";
  for (int k = 0; k < shown; ++k) os << "  " << r.mismatches[k] << "\n";
  if (r.events_strict_all.checked > 0) {
    os << "conform: " << r.kind << " events_strict_all=" << r.events_strict_all.matched << " of "
       << r.events_strict_all.checked << "\n";
  }
  if (r.bit_identical.checked > 0) {
    os << "conform: " << r.kind << " bit_identical=" << r.bit_identical.matched << " of "
       << r.bit_identical.checked << "\n";
  }
  os << "conform: " << r.kind << " matched=" << r.matched << " total=" << r.total << "\n";
}

}  // namespace ghostball::cli
