#include "agent/break/break_search.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "agent/players.h"
#include "physics/constants.h"
#include "physics/rng.h"
#include "physics/seed_mix.h"
#include "rules/game.h"

namespace ghostball::agent {
namespace {

constexpr int kDims = 7;  // a, b, θ, φ, V0, x, y
using Point = std::array<double, kDims>;

// The search box. a, b: the tip stays well inside the ball (R = 28.575 mm; table 4.1 uses
// |a| ≤ 9, b ≤ 16 mm). θ: up to 45° (table 4.1 ≤ 39.5°). V0 up to the physics' cap of 10 m/s.
// The cue ball goes behind the head string (y ≥ 1.677 m, spec §10.2), inside the cushions.
constexpr double R = physics::kBallRadius;
constexpr Point kLow = {-12.0, -20.0, 0.5, 0.0, 1.5, R + 1e-3, physics::kHeadStringY + 1e-3};
constexpr Point kHigh = {12.0,
                         20.0,
                         45.0,
                         360.0,
                         physics::kMaxCueSpeed,
                         physics::kTableWidth - R - 1e-3,
                         physics::kTableLength - R - 1e-3};
constexpr int kPhi = 3;

// Clerc's constriction coefficients (inertia 0.7298, c1 = c2 = 1.49618), the usual PSO defaults.
constexpr double kInertia = 0.7298;
constexpr double kCognitive = 1.49618;
constexpr double kSocial = 1.49618;
constexpr double kMaxVelocityFraction = 0.2;  // of the box's width per iteration

// The objective weighs a following straight-in shot at a quarter of the break itself: the
// thesis rated the break by its success and the resulting table (§4.4.1).
constexpr double kShotWeight = 0.25;
// 9-ball: one ball is on after the break and the run stands or falls with the shot on it (eval
// offbreak --game nine at x1: 29 of the 171 runs after a kept break ended on the first shot), so
// the shot left weighs as much as the break itself.
constexpr double kNineBallShotWeight = 1.0;
// Centres closer than this: a cluster (BreakMeasure::open_balls, BreakSearchOptions::open_weight).
constexpr double kClusterDistance = 4.0 * physics::kBallRadius;

constexpr std::uint64_t kSelectionSalt = 0x53454C45ull;   // "SELE"
constexpr std::uint64_t kValidationSalt = 0x56414C49ull;  // "VALI"

rules::GameShot toShot(const Point& p) {
  return breakShot(p[0], p[1], p[2], p[3], p[4], p[5], p[6]);
}

double objective(const BreakMeasure& m, const BreakSearchOptions& o) {
  const double shot_weight =
      o.game == rules::GameType::kNineBall ? kNineBallShotWeight : kShotWeight;
  const bool keep = o.keep_turn && o.game == rules::GameType::kEightBall;
  const double base = keep ? m.kept.rate() : m.success.rate();
  double score = base + shot_weight * m.with_shot.rate();
  if (o.open_weight != 0.0) score += o.open_weight * base * m.open_balls.rate();
  if (keep) score += o.pocket_weight * m.success.rate();
  return score;
}

struct Particle {
  Point x{}, v{}, best{};
  double best_score = -1.0;
};

}  // namespace

std::uint64_t breakSampleSeed(std::uint64_t set_seed, int k) {
  return physics::splitmix64(physics::splitmix64(set_seed) + static_cast<std::uint64_t>(k));
}

rules::GameShot breakShot(double a, double b, double theta, double phi, double v, double x,
                          double y) {
  rules::GameShot s;
  s.params = physics::ShotParams{a, b, theta, phi, v};
  s.cue_x = x;
  s.cue_y = y;
  return s;
}

rules::GameShot fastFizDefaultBreak() {
  return breakShot(0.0, 0.0, 5.0, 270.0, 6.0, 0.5 * physics::kTableWidth, physics::kHeadStringY);
}

std::vector<rules::GameShot> thesisBreaks() {
  // Table 4.1 of the thesis, rows (a) to (e).
  return {breakShot(2.122, 4.795, 21.027, 307.421, 4.354, 0.756, 1.808),
          breakShot(-0.054, 15.789, 32.569, 119.248, 4.317, 0.742, 1.877),
          breakShot(0.083, 16.018, 39.481, 136.646, 4.469, 0.671, 1.905),
          breakShot(8.974, 12.460, 31.537, 210.755, 3.799, 0.215, 1.914),
          breakShot(6.169, 3.472, 7.216, 237.691, 4.017, 0.294, 1.731)};
}

BreakMeasure measureBreak(const rules::GameShot& shot, const physics::Noise& noise,
                          std::uint64_t set_seed, int samples, physics::Simulator& sim,
                          rules::Ruleset ruleset, rules::GameType game, bool keep_turn) {
  BreakMeasure m;
  keep_turn = keep_turn && game == rules::GameType::kEightBall;
  rules::ExecuteOptions eo;
  eo.ruleset = ruleset;
  for (int k = 0; k < samples; ++k) {
    const std::uint64_t s = breakSampleSeed(set_seed, k);
    physics::Rng rng(s);
    physics::Rng noise_rng(physics::splitmix64(s));
    rules::GameState state = rules::rackedState(game, rng);
    rules::GameShot executed = shot;
    noise.apply(executed.params, noise_rng);
    const rules::ShotReport r = rules::executeShot(state, executed, sim, rng, eo);
    ++m.success.trials;
    ++m.kept.trials;
    ++m.with_shot.trials;
    ++m.pocketed.trials;
    if (r.simulated()) {
      for (int i = 0; i < r.summary.num_pocketed; ++i) {
        if (r.summary.pocketed[static_cast<std::size_t>(i)].ball != physics::kCueBall) {
          ++m.pocketed.hits;
          break;
        }
      }
    }
    if (r.error != rules::RulesError::kNone || r.result != rules::ShotResult::kOk) continue;
    if (!r.physics_executed || r.verdict.foul) continue;
    if (game == rules::GameType::kNineBall) {
      if (!r.verdict.legal_pocket) continue;
      if (r.verdict.game_over) {  // the 9 on the break: the breaker has won
        if (r.verdict.shooter_wins) ++m.success.hits, ++m.kept.hits, ++m.with_shot.hits;
        continue;
      }
      if (state.turn_type != rules::TurnType::kNineBallFirstShot || !state.cur_player_started) {
        continue;
      }
      ++m.kept.hits;
    } else {
      if (state.turn_type != rules::TurnType::kNormal || !state.cur_player_started) continue;
      ++m.kept.hits;
      if (!r.verdict.legal_pocket && !keep_turn) continue;
    }
    if (r.verdict.legal_pocket) ++m.success.hits;
    for (const physics::Ball& b : state.table) {
      if (b.id == physics::kCueBall || !physics::isInPlay(b.state)) continue;
      bool alone = true;
      for (const physics::Ball& o : state.table) {
        if (o.id == b.id || o.id == physics::kCueBall || !physics::isInPlay(o.state)) continue;
        alone = alone && norm(o.pos - b.pos) >= kClusterDistance;
      }
      ++m.open_balls.trials;
      if (alone) ++m.open_balls.hits;
    }
    const physics::Ball* cue = state.table.find(physics::kCueBall);
    if (cue != nullptr && !ghostShots(state.table, cue->pos, legalTargets(state)).empty()) {
      ++m.with_shot.hits;
    }
  }
  return m;
}

BreakSearchResult searchBreak(const BreakSearchOptions& o, const BreakProgress& progress) {
  BreakSearchResult res;
  physics::Simulator sim;
  physics::Rng rng(physics::splitmix64(o.seed ^ 0x50534F00ull));  // "PSO": the swarm's own draws
  const auto score = [&](const Point& p) {
    res.simulations += o.samples;
    return objective(
        measureBreak(toShot(p), o.noise, o.seed, o.samples, sim, o.ruleset, o.game, o.keep_turn),
        o);
  };
  const int n = std::max(2, o.particles);
  std::vector<Particle> swarm(static_cast<std::size_t>(n));
  // Two particles start on the known breaks (FastFiz's default and table 4.1 (a)) so the swarm
  // can only improve on them; the rest uniformly in the box.
  const rules::GameShot known[2] = {fastFizDefaultBreak(), thesisBreaks()[0]};
  for (int i = 0; i < n; ++i) {
    Particle& p = swarm[static_cast<std::size_t>(i)];
    for (int d = 0; d < kDims; ++d) {
      const double w = kHigh[d] - kLow[d];
      p.x[d] = kLow[d] + rng.uniform() * w;
      p.v[d] = (rng.uniform() - 0.5) * w * kMaxVelocityFraction;
    }
    if (i < 2) {
      const rules::GameShot& k = known[i];
      p.x = {k.params.a, k.params.b, k.params.theta, k.params.phi, k.params.v, k.cue_x, k.cue_y};
    }
  }
  Point global{};
  double global_score = -1.0;
  for (Particle& p : swarm) {
    p.best = p.x;
    p.best_score = score(p.x);
    if (p.best_score > global_score) global_score = p.best_score, global = p.x;
  }
  for (int it = 1; it <= o.iterations; ++it) {
    for (Particle& p : swarm) {
      for (int d = 0; d < kDims; ++d) {
        const double w = kHigh[d] - kLow[d];
        double to_best = p.best[d] - p.x[d];
        double to_global = global[d] - p.x[d];
        if (d == kPhi) {  // φ wraps: move along the shorter arc
          to_best = std::remainder(to_best, 360.0);
          to_global = std::remainder(to_global, 360.0);
        }
        p.v[d] = kInertia * p.v[d] + kCognitive * rng.uniform() * to_best +
                 kSocial * rng.uniform() * to_global;
        p.v[d] = std::clamp(p.v[d], -kMaxVelocityFraction * w, kMaxVelocityFraction * w);
        p.x[d] += p.v[d];
        if (d == kPhi) {
          p.x[d] = std::fmod(p.x[d] + 360.0, 360.0);
        } else if (p.x[d] < kLow[d] || p.x[d] > kHigh[d]) {
          p.x[d] = std::clamp(p.x[d], kLow[d], kHigh[d]);
          p.v[d] = 0.0;  // absorbing walls
        }
      }
      const double s = score(p.x);
      if (s > p.best_score) p.best_score = s, p.best = p.x;
      if (s > global_score) global_score = s, global = p.x;
    }
    if (progress) progress(it, o.iterations, global_score);
  }
  // The training set is small and every particle was scored on it, so its maximum is biased
  // upwards: the best few personal bests are re-measured on a fresh selection set, and the
  // winner is reported on a third, fresh validation set.
  std::sort(swarm.begin(), swarm.end(),
            [](const Particle& a, const Particle& b) { return a.best_score > b.best_score; });
  double best_selection = -1.0;
  const int finalists = std::clamp(o.finalists, 1, n);
  for (int i = 0; i < finalists; ++i) {
    const Particle& p = swarm[static_cast<std::size_t>(i)];
    const BreakMeasure m = measureBreak(toShot(p.best), o.noise, o.seed ^ kSelectionSalt,
                                        o.selection, sim, o.ruleset, o.game, o.keep_turn);
    res.simulations += o.selection;
    if (objective(m, o) > best_selection) {
      best_selection = objective(m, o);
      res.best = toShot(p.best);
      res.training_score = p.best_score;
    }
  }
  const std::uint64_t vseed = o.seed ^ kValidationSalt;
  res.validation =
      measureBreak(res.best, o.noise, vseed, o.validation, sim, o.ruleset, o.game, o.keep_turn);
  res.fastfiz_default = measureBreak(fastFizDefaultBreak(), o.noise, vseed, o.validation, sim,
                                     o.ruleset, o.game, o.keep_turn);
  for (const rules::GameShot& t : thesisBreaks()) {
    res.thesis.push_back(
        measureBreak(t, o.noise, vseed, o.validation, sim, o.ruleset, o.game, o.keep_turn));
  }
  res.simulations += static_cast<long long>(o.validation) * 7;
  return res;
}

}  // namespace ghostball::agent
