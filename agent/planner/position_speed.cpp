#include "agent/planner/position_speed.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "agent/position/crossing_zones.h"
#include "agent/position/cue_path.h"

namespace ghostball::agent::planner {
namespace {

using physics::Vec2;

// The V0² iteration stops when the cue ball halts this close to the target along its path (m);
// a crossing zone is several centimetres long, so closer would buy nothing.
constexpr double kArcTolerance = 0.02;
constexpr int kMaxIterations = 6;
constexpr double kMinSpeed = 0.2;  // m/s: slower shots barely reach their object ball

// Arc length (m) along `path` of the point of the polyline nearest to `p`.
double arcOf(std::span<const Vec2> path, Vec2 p) {
  double best = 1e300, best_arc = 0.0, arc = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i], d = path[i + 1] - a;
    const double len2 = dot(d, d);
    const double t = len2 > 0.0 ? std::clamp(dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    const double dist = norm(a + d * t - p);
    const double len = std::sqrt(len2);
    if (dist < best) best = dist, best_arc = arc + t * len;
    arc += len;
  }
  return best_arc;
}

double length(std::span<const Vec2> path) {
  double s = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) s += norm(path[i + 1] - path[i]);
  return s;
}

// The cue ball's path for `params` from `table` into scratch.path; false when the physics
// refuses the shot or the cue ball drops.
bool probe(const physics::TableState& table, const physics::ShotParams& params, Scratch& scratch) {
  physics::TableState post = table;
  scratch.log.clear();
  if (!scratch.sim.simulate(post, params, &scratch.log).ok()) return false;
  position::cuePathFromLog(scratch.log, scratch.path);
  return !scratch.path.pocketed && scratch.path.points.size() >= 2;
}

}  // namespace

PositionVariants positionVariants(const PositionInput& in, const shots::Shot& candidate,
                                  int candidate_index, double a_mm, double b_mm, Scratch& scratch) {
  PositionVariants out;
  const PlannerParams& P = in.aim.evaluator->params();
  const int targets = std::min(P.position_targets, kMaxPositionTargets);
  if (targets <= 0 || in.zones == nullptr || in.zones->zones().empty()) return out;
  const auto strong =
      aimCandidate(in.aim, candidate, candidate_index, a_mm, b_mm, P.position_probe_speed, scratch);
  if (!strong) return out;
  const physics::TableState& table = in.aim.placed->table;
  // The strong shot's path may end in a pocket: the zones it crosses on the way still count.
  {
    physics::TableState post = table;
    scratch.log.clear();
    if (!scratch.sim.simulate(post, strong->shot.params, &scratch.log).ok()) return out;
    position::cuePathFromLog(scratch.log, scratch.path);
  }
  if (scratch.path.first_contact < 0 || scratch.path.points.size() < 2) return out;
  const std::span<const Vec2> whole(scratch.path.points);
  const std::span<const Vec2> tail =
      whole.subspan(static_cast<std::size_t>(scratch.path.first_contact));

  position::CrossingOptions co;
  co.exclude = in.exclude | shots::ballBit(candidate.ball) | shots::ballBit(candidate.first);
  scratch.crossings.compute(tail, in.zones->zones(), co);
  const auto& zones = scratch.crossings.zones();
  out.zones_found = static_cast<int>(zones.size());

  // The best `targets` zones by rating (ties: the larger), without sorting the zones' storage.
  std::array<int, kMaxPositionTargets> chosen{};
  int n = 0;
  for (; n < targets; ++n) {
    int best = -1;
    for (int z = 0; z < static_cast<int>(zones.size()); ++z) {
      if (std::find(chosen.begin(), chosen.begin() + n, z) != chosen.begin() + n) continue;
      const auto& c = zones[static_cast<std::size_t>(z)];
      const auto& b = zones[static_cast<std::size_t>(std::max(best, 0))];
      if (best < 0 || c.rating > b.rating || (c.rating == b.rating && c.area > b.area)) best = z;
    }
    if (best < 0) break;
    chosen[static_cast<std::size_t>(n)] = best;
  }

  // The aim points, copied: the probes below reuse the crossing zones' path storage.
  std::array<Vec2, kMaxPositionTargets> aim_at{};
  for (int k = 0; k < n; ++k) {
    aim_at[static_cast<std::size_t>(k)] =
        zones[static_cast<std::size_t>(chosen[static_cast<std::size_t>(k)])].centre;
  }
  for (int k = 0; k < n; ++k) {
    const Vec2 goal = aim_at[static_cast<std::size_t>(k)];
    physics::ShotParams p = strong->shot.params;
    // The path changes with V0 (the cue ball meets its object ball sliding at one speed and
    // rolling at another), so each step measures on the path of the speed it tried: the arc to
    // the point nearest the goal against the arc to where the ball halted, and scales V0 by
    // the square root of their ratio (the V0² law).
    double best_v = 0.0, best_miss = 1e300;
    for (int it = 0; it < kMaxIterations; ++it) {
      if (!probe(table, p, scratch)) {
        p.v = std::max(kMinSpeed, 0.85 * p.v);  // the cue ball dropped: too strong
        continue;
      }
      const std::span<const Vec2> path(scratch.path.points);
      const double halted = length(path);
      const double wanted = arcOf(path, goal);
      const double miss = norm(path.back() - goal);
      if (miss < best_miss) best_miss = miss, best_v = p.v;
      if (std::abs(halted - wanted) < kArcTolerance || halted < 1e-3) break;
      p.v = std::clamp(p.v * std::sqrt(std::max(wanted, 1e-3) / halted), kMinSpeed,
                       P.position_probe_speed);
    }
    if (best_v <= 0.0) continue;
    auto v = aimCandidate(in.aim, candidate, candidate_index, a_mm, b_mm, best_v, scratch);
    if (!v) continue;
    // Kept when the re-aimed shot's cue ball rests where a shape zone rates it well (the
    // crossing zone was drawn on the strong shot's path, not this one's).
    if (in.zones->ratingAt(v->cue_rest, co.exclude) < co.min_rating) continue;
    v->position = true;
    out.variants[static_cast<std::size_t>(k)] = std::move(v);
  }
  return out;
}

}  // namespace ghostball::agent::planner
