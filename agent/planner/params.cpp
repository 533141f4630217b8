#include "agent/planner/params.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace ghostball::agent::planner {
namespace {

// One table of (key, member) for both directions, so a new tunable is added in one place.
template <class F>
void forEachField(PlannerParams& p, F&& f) {
  f("lambda_a", p.lambda_a);
  f("lambda_b", p.lambda_b);
  f("lambda_c", p.lambda_c);
  f("lambda_d", p.lambda_d);
  f("lambda_e", p.lambda_e);
  f("lambda_f", p.lambda_f);
  f("lambda_eight", p.lambda_eight);
  f("lambda_hook", p.lambda_hook);
  f("lambda_hook_two_fouls", p.lambda_hook_two_fouls);
  f("value_keep_turn", p.value_keep_turn);
  f("value_win", p.value_win);
  f("value_loss", p.value_loss);
  f("value_foul", p.value_foul);
  f("value_lost_turn", p.value_lost_turn);
  f("position_sigma_deg", p.position_sigma_deg);
  f("position_sigma_min_scale", p.position_sigma_min_scale);
  f("position_sigma_max_scale", p.position_sigma_max_scale);
  f("position_indirect_below", p.position_indirect_below);
  f("position_indirect_scale", p.position_indirect_scale);
  f("max_candidates", p.max_candidates);
  f("max_object_balls", p.max_object_balls);
  f("allow_rails", p.allow_rails);
  f("min_margin_deg", p.min_margin_deg);
  f("repair_span_deg", p.repair_span_deg);
  f("repair_step_deg", p.repair_step_deg);
  f("speeds", p.speeds);
  f("spins", p.spins);
  f("sides", p.sides);
  f("theta_deg", p.theta_deg);
  f("position_targets", p.position_targets);
  f("position_probe_speed", p.position_probe_speed);
  f("samples_first_round", p.samples_first_round);
  f("samples_total", p.samples_total);
  f("max_variants", p.max_variants);
  f("safety_variants", p.safety_variants);
  f("sweep_below", p.sweep_below);
  f("sweep_variants", p.sweep_variants);
  f("breaks", p.breaks);
  f("runout_break", p.runout_break);
  f("common_noise", p.common_noise);
  f("lookahead_finalists", p.lookahead_finalists);
  f("lookahead_min_noise", p.lookahead_min_noise);
  f("noiseless_finalists", p.noiseless_finalists);
  f("lookahead_outcomes", p.lookahead_outcomes);
  f("lookahead_candidates", p.lookahead_candidates);
  f("lookahead_speeds", p.lookahead_speeds);
  f("lookahead_samples", p.lookahead_samples);
  f("lookahead_max_balls", p.lookahead_max_balls);
  f("lookahead_depth", p.lookahead_depth);
  f("lookahead_plan_samples", p.lookahead_plan_samples);
  f("lookahead_plan_variants", p.lookahead_plan_variants);
  f("lambda_next", p.lambda_next);
  f("lambda_opponent", p.lambda_opponent);
  f("widen_below", p.widen_below);
  f("wide_max_candidates", p.wide_max_candidates);
  f("wide_max_variants", p.wide_max_variants);
  f("wide_sides", p.wide_sides);
  f("wide_spins", p.wide_spins);
  f("wide_speeds", p.wide_speeds);
  f("placements", p.placements);
  f("keep_shooting_min", p.keep_shooting_min);
  f("push_out_play_min", p.push_out_play_min);
  f("push_out_keep_min", p.push_out_keep_min);
  f("nine_max_candidates", p.nine_max_candidates);
  f("nine_max_variants", p.nine_max_variants);
  f("nine_samples_total", p.nine_samples_total);
  f("nine_position_targets", p.nine_position_targets);
  f("nine_lookahead_finalists", p.nine_lookahead_finalists);
  f("nine_speeds", p.nine_speeds);
  f("unlimited_shot_seconds", p.unlimited_shot_seconds);
  f("max_shot_seconds", p.max_shot_seconds);
  f("reserve_seconds", p.reserve_seconds);
  f("shots_per_ball", p.shots_per_ball);
}

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw std::invalid_argument(source + ": " + what);
}

void read(const nlohmann::json& v, double& out, const std::string& where) {
  if (!v.is_number()) fail(where, "expected a number");
  out = v.get<double>();
}
void read(const nlohmann::json& v, int& out, const std::string& where) {
  if (!v.is_number_integer()) fail(where, "expected an integer");
  out = v.get<int>();
}
void read(const nlohmann::json& v, bool& out, const std::string& where) {
  if (!v.is_boolean()) fail(where, "expected true or false");
  out = v.get<bool>();
}
void read(const nlohmann::json& v, std::vector<double>& out, const std::string& where) {
  if (!v.is_array() || v.empty()) fail(where, "expected a non-empty array of numbers");
  out.clear();
  for (const nlohmann::json& x : v) {
    if (!x.is_number()) fail(where, "expected a non-empty array of numbers");
    out.push_back(x.get<double>());
  }
}

void validate(const PlannerParams& p, const std::string& source) {
  const auto need = [&](bool ok, const char* key, const char* rule) {
    if (!ok) fail(source, std::string("key \"") + key + "\": " + rule);
  };
  need(p.max_candidates >= 1, "max_candidates", "must be at least 1");
  need(p.max_object_balls >= 1 && p.max_object_balls <= 3, "max_object_balls", "must be 1..3");
  need(p.repair_step_deg > 0.0, "repair_step_deg", "must be positive");
  need(p.repair_span_deg >= 0.0 && p.repair_span_deg <= 10.0, "repair_span_deg", "must be 0..10");
  need(p.samples_first_round >= 1, "samples_first_round", "must be at least 1");
  need(p.samples_total >= p.samples_first_round, "samples_total",
       "must be at least samples_first_round");
  need(p.max_variants >= 1, "max_variants", "must be at least 1");
  need(p.safety_variants >= 0, "safety_variants", "must not be negative");
  need(p.sweep_below >= 0, "sweep_below", "must not be negative");
  need(p.sweep_variants >= 0, "sweep_variants", "must not be negative");
  need(p.lookahead_finalists >= 0, "lookahead_finalists", "must not be negative");
  need(p.nine_lookahead_finalists >= 0, "nine_lookahead_finalists", "must not be negative");
  need(p.lookahead_min_noise >= 0.0, "lookahead_min_noise", "must not be negative");
  need(p.noiseless_finalists >= 0, "noiseless_finalists", "must not be negative");
  need(p.lookahead_outcomes >= 1, "lookahead_outcomes", "must be at least 1");
  need(p.lookahead_candidates >= 1, "lookahead_candidates", "must be at least 1");
  need(p.lookahead_samples >= 1, "lookahead_samples", "must be at least 1");
  need(p.lookahead_depth >= 1, "lookahead_depth", "must be at least 1");
  need(p.lookahead_plan_samples >= 0, "lookahead_plan_samples", "must not be negative");
  need(p.lookahead_plan_variants >= 1, "lookahead_plan_variants", "must be at least 1");
  need(p.wide_max_candidates >= 1, "wide_max_candidates", "must be at least 1");
  need(p.wide_max_variants >= 1, "wide_max_variants", "must be at least 1");
  need(p.placements >= 1, "placements", "must be at least 1");
  need(p.position_sigma_deg > 0.0, "position_sigma_deg", "must be positive");
  need(p.position_sigma_min_scale > 0.0, "position_sigma_min_scale", "must be positive");
  need(p.position_sigma_max_scale >= p.position_sigma_min_scale, "position_sigma_max_scale",
       "must not be below position_sigma_min_scale");
  need(p.position_indirect_below >= 0.0 && p.position_indirect_below <= 1.0,
       "position_indirect_below", "must be in [0, 1]");
  need(p.position_indirect_scale > 0.0, "position_indirect_scale", "must be positive");
  need(p.unlimited_shot_seconds > 0.0, "unlimited_shot_seconds", "must be positive");
  need(p.max_shot_seconds > 0.0, "max_shot_seconds", "must be positive");
  need(p.reserve_seconds >= 0.0, "reserve_seconds", "must not be negative");
  need(p.shots_per_ball > 0.0, "shots_per_ball", "must be positive");
  need(p.theta_deg >= 0.0 && p.theta_deg < 90.0, "theta_deg", "must be in [0, 90)");
  need(p.position_targets >= 0 && p.position_targets <= kMaxPositionTargets, "position_targets",
       "must be 0..3");
  need(p.position_probe_speed > 0.0 && p.position_probe_speed <= 10.0, "position_probe_speed",
       "must be in (0, 10] m/s");
  for (double v : p.speeds) need(v > 0.0 && v <= 10.0, "speeds", "each in (0, 10] m/s");
  for (double b : p.spins) need(b >= -0.9 && b <= 0.9, "spins", "each in [-0.9, 0.9] radii");
  for (double a : p.sides) need(a >= -0.9 && a <= 0.9, "sides", "each in [-0.9, 0.9] radii");
  need(namesBreaks(p) || p.breaks == std::vector<double>{0.0}, "breaks",
       "7 numbers per break (a, b, theta, phi, v, x, y), or [0] for the stored ones");
}

}  // namespace

PlannerParams nineBallParams(const PlannerParams& p) {
  PlannerParams n = p;
  n.max_candidates = p.nine_max_candidates;
  n.max_variants = p.nine_max_variants;
  n.samples_total = p.nine_samples_total;
  n.position_targets = p.nine_position_targets;
  n.lookahead_finalists = p.nine_lookahead_finalists;
  n.speeds = p.nine_speeds;
  return n;
}

bool namesBreaks(const PlannerParams& p) {
  return !p.breaks.empty() && p.breaks.size() % 7 == 0;
}

PlannerParams wideParams(const PlannerParams& p) {
  PlannerParams w = p;
  w.max_candidates = p.wide_max_candidates;
  w.max_variants = p.wide_max_variants;
  w.sides = p.wide_sides;
  w.spins = p.wide_spins;
  w.speeds = p.wide_speeds;
  return w;
}

PlannerParams secondLevelParams(const PlannerParams& p) {
  PlannerParams s = p;
  s.samples_total = std::max(1, p.lookahead_plan_samples);
  s.samples_first_round = std::min(p.samples_first_round, s.samples_total);
  s.max_variants = p.lookahead_plan_variants;
  s.lookahead_finalists = 0;
  s.noiseless_finalists = 0;
  s.lookahead_plan_samples = 0;
  s.widen_below = 0.0;
  return s;
}

nlohmann::json paramsToJson(const PlannerParams& p) {
  nlohmann::json j = nlohmann::json::object();
  PlannerParams copy = p;
  forEachField(copy, [&](const char* key, const auto& value) { j[key] = value; });
  return j;
}

PlannerParams paramsFromJson(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) fail(source, "expected a JSON object of planner parameters");
  PlannerParams p;
  std::size_t known = 0;
  forEachField(p, [&](const char* key, auto& value) {
    const auto it = j.find(key);
    if (it == j.end()) return;
    ++known;
    read(*it, value, source + ": key \"" + key + "\"");
  });
  if (known != j.size()) {
    PlannerParams probe;
    for (const auto& [key, value] : j.items()) {
      bool found = false;
      forEachField(probe, [&](const char* k, auto&) { found = found || key == k; });
      if (!found) fail(source, "unknown key \"" + key + "\"");
    }
  }
  validate(p, source);
  return p;
}

PlannerParams paramsFromText(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    fail(source, std::string("not valid JSON: ") + e.what());
  }
  return paramsFromJson(j, source);
}

PlannerParams loadParams(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot open the parameter file");
  std::stringstream text;
  text << in.rdbuf();
  return paramsFromText(text.str(), path);
}

}  // namespace ghostball::agent::planner
