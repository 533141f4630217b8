#include "agent/planner/lookahead.h"

#include <algorithm>
#include <bit>
#include <optional>

#include "rules/game.h"

namespace ghostball::agent::planner {
namespace {

constexpr std::uint64_t kLookaheadSalt = 0x6465707468327ull;  // "depth2"
constexpr int kSampledNextShots = 2;                          // aimed next shots sampled

bool expired(std::chrono::steady_clock::time_point deadline) {
  return std::chrono::steady_clock::now() >= deadline;
}

// The best next shot found from `next`: its sampled chance, and a noisy execution of it that kept
// the turn (to follow the path further).
struct NextShot {
  double chance = 0.0;
  rules::GameShot shot;
  physics::ShotParams kept_params{};
  bool has_kept = false;
};

NextShot bestNextShot(const rules::GameState& next, const PlannerParams& params,
                      const physics::Noise& noise, Scratch& scratch, std::uint64_t seed) {
  NextShot out;
  const std::vector<shots::Shot>& shots =
      scratch.generator.generate(next.table, candidateOptions(params, next));

  const Evaluator inner(params, next, noise);
  AimInput in;
  in.placed = &next;
  in.evaluator = &inner;
  in.sigma_phi_deg = noise.sigma.phi;
  // The widest φ windows are the shots most tolerant of noise: keep the best two aimed.
  Variant best[kSampledNextShots];
  int have = 0;
  const int candidates = std::min<int>(params.lookahead_candidates, static_cast<int>(shots.size()));
  for (int c = 0; c < candidates; ++c) {
    for (const double v : params.lookahead_speeds) {
      const auto aimed =
          aimCandidate(in, shots[static_cast<std::size_t>(c)], c, 0.0, 0.0, v, scratch);
      if (!aimed) continue;
      if (have < kSampledNextShots) {
        best[have++] = *aimed;
      } else if (aimed->window_deg > best[have - 1].window_deg) {
        best[have - 1] = *aimed;  // the narrowest of the kept is replaced
      } else {
        continue;
      }
      for (int k = have - 1; k > 0 && best[k].window_deg > best[k - 1].window_deg; --k) {
        std::swap(best[k], best[k - 1]);
      }
    }
  }
  for (int f = 0; f < have; ++f) {
    int kept = 0;
    physics::ShotParams first_kept{};
    for (int k = 0; k < params.lookahead_samples; ++k) {
      scratch.rng.seed(
          taskSeed(seed, static_cast<std::uint64_t>(f), static_cast<std::uint64_t>(k)));
      const physics::ShotParams noisy = noise.applied(best[f].shot.params, scratch.rng);
      const bool keeps = inner.simulate(next, best[f].shot, noisy, scratch).kept;
      if (keeps && kept == 0) first_kept = noisy;
      kept += keeps;
    }
    const double chance = static_cast<double>(kept) / params.lookahead_samples;
    if (chance > out.chance) {
      out.chance = chance;
      out.shot = best[f].shot;
      out.kept_params = first_kept;
      out.has_kept = kept > 0;
    }
  }
  return out;
}

}  // namespace

double nextShotChance(const rules::GameState& next, const PlannerParams& params,
                      const physics::Noise& noise, Scratch& scratch, std::uint64_t seed) {
  // Along one sampled path: each step's best shot, its chance, then one of its noisy executions
  // that kept the turn; the product is the chance of making every one of them.
  rules::GameState state = next;
  double chance = 1.0;
  for (int step = 0; step < params.lookahead_depth; ++step) {
    if (rules::isTerminal(state)) return chance;  // reached only by a win: nothing left to miss
    if (!rules::isShotRequired(state) || rules::isPositionRequired(state)) return 0.0;
    const std::uint64_t step_seed = taskSeed(seed, 0x73746570ull, static_cast<std::uint64_t>(step));
    const NextShot n = bestNextShot(state, params, noise, scratch, step == 0 ? seed : step_seed);
    chance *= n.chance;
    if (!n.has_kept || step + 1 >= params.lookahead_depth) break;
    rules::GameShot executed = n.shot;
    executed.params = n.kept_params;
    const rules::ShotReport r = rules::executeShot(state, executed, scratch.sim, scratch.rng);
    if (!r.simulated() || r.verdict.switch_sides || r.verdict.foul) break;  // cannot happen: kept
  }
  return chance;
}

PlannerParams noiselessLookahead(const PlannerParams& params) {
  PlannerParams exact = params;
  exact.lookahead_finalists = params.noiseless_finalists;
  exact.lookahead_outcomes = 1;
  exact.lookahead_samples = 1;
  exact.lookahead_max_balls = physics::kMaxBalls;  // cheap without noise: at every ball count
  return exact;
}

Lookahead lookAhead(const std::vector<Variant>& variants,
                    const std::vector<rules::GameState>& placed, const Selection& sel,
                    const PlannerParams& configured, const physics::Noise& noise, WorkerPool& pool,
                    std::vector<Scratch>& scratch, std::uint64_t seed,
                    std::chrono::steady_clock::time_point deadline, const PlanNext* plan_next) {
  Lookahead out;
  const bool exact = noise.isZero() && configured.noiseless_finalists >= 2;
  if (exact) plan_next = nullptr;  // one sample per next shot is already exact
  PlannerParams exact_params;
  if (exact) exact_params = noiselessLookahead(configured);
  const PlannerParams& params = exact ? exact_params : configured;
  if (params.lookahead_finalists < 2 || params.lookahead_outcomes < 1 || sel.best < 0) return out;
  // The form under noise needs noise: a floor of 0 must not turn it on at ×0 when
  // noiseless_finalists is off.
  if (!exact && (noise.isZero() || noiseScale(noise) < params.lookahead_min_noise)) return out;
  const Variant& chosen = variants[static_cast<std::size_t>(sel.best)];
  if (expired(deadline)) return out;
  const rules::GameState& from = placed[static_cast<std::size_t>(chosen.placement)];
  if (std::popcount(targetMask(from)) > params.lookahead_max_balls) return out;

  // The finalists: the variants the halving kept longest (most samples), best mean first.
  std::vector<int> order;
  for (int j = 0; j < static_cast<int>(variants.size()); ++j) {
    if (sel.stats[static_cast<std::size_t>(j)].samples > 0) order.push_back(j);
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const VariantStats& x = sel.stats[static_cast<std::size_t>(a)];
    const VariantStats& y = sel.stats[static_cast<std::size_t>(b)];
    if (x.samples != y.samples) return x.samples > y.samples;
    return x.mean > y.mean;
  });
  if (static_cast<int>(order.size()) > params.lookahead_finalists) {
    order.resize(static_cast<std::size_t>(params.lookahead_finalists));
  }
  if (order.size() < 2) return out;
  int outcomes = params.lookahead_outcomes;
  for (const int j : order) {
    outcomes = std::min(outcomes, sel.stats[static_cast<std::size_t>(j)].samples);
  }

  // Each task replays sample k of finalist f (the selection's own noise draw) and searches the
  // state it leaves, for whoever shoots next; it writes only its own slots, so the result does
  // not depend on the threads.
  const int n = static_cast<int>(order.size()) * outcomes;
  std::vector<double> own(static_cast<std::size_t>(n), 0.0);       // kept: our next chance
  std::vector<double> opponent(static_cast<std::size_t>(n), 0.0);  // passed: theirs
  std::vector<char> done(static_cast<std::size_t>(n), 0);
  // With plan_next, the tasks rate each outcome at depth 1 and leave the states where we shoot
  // again, for the planner to search one after another below.
  const bool expectimax = plan_next != nullptr;
  // Per outcome: its depth-1 rating, then (searched) the planner's value minus it.
  std::vector<double> depth_one(expectimax ? static_cast<std::size_t>(n) : 0, 0.0);
  std::vector<double> correction(depth_one.size(), 0.0);
  std::vector<rules::GameState> to_search(depth_one.size());
  std::vector<char> search(depth_one.size(), 0);
  std::optional<Evaluator> evaluator;
  if (expectimax) evaluator.emplace(params, from, noise);
  pool.run(n, [&](int t, int worker) {
    if (expired(deadline)) return;
    const int j = order[static_cast<std::size_t>(t / outcomes)];
    const int k = t % outcomes;
    const Variant& v = variants[static_cast<std::size_t>(j)];
    Scratch& sc = scratch[static_cast<std::size_t>(worker)];
    sc.rng.seed(sampleSeed(params, seed, j, k));
    const physics::ShotParams noisy = noise.applied(v.shot.params, sc.rng);
    if (expectimax) {
      depth_one[static_cast<std::size_t>(t)] =
          evaluator->simulate(placed[static_cast<std::size_t>(v.placement)], v.shot, noisy, sc)
              .value;
    }
    rules::GameState state = placed[static_cast<std::size_t>(v.placement)];
    physics::TableState post = state.table;
    const physics::ShotOutcome sim = sc.sim.simulate(post, noisy);
    const std::uint64_t next_seed = taskSeed(seed ^ kLookaheadSalt, static_cast<std::uint64_t>(j),
                                             static_cast<std::uint64_t>(k));
    double& mine = own[static_cast<std::size_t>(t)];
    double& theirs = opponent[static_cast<std::size_t>(t)];
    if (!sim.ok()) {
      theirs = 0.0;  // resubmitted with fresh noise by the server: neither side gains
    } else {
      const rules::Verdict verdict = rules::judgeShot(state, v.shot, sim.summary, post);
      if (verdict.game_over) {
        mine = verdict.shooter_wins ? 1.0 : 0.0;
      } else if (verdict.foul) {
        theirs = 1.0;  // ball in hand: the opponent's next shot is as good as made
      } else if (rules::applyVerdict(state, verdict, post, nullptr) == rules::RulesError::kNone) {
        if (expectimax) {
          if (!verdict.switch_sides && rules::isShotRequired(state)) {
            search[static_cast<std::size_t>(t)] = 1;
            to_search[static_cast<std::size_t>(t)] = std::move(state);
          }
        } else {
          const double c = nextShotChance(state, params, noise, sc, next_seed);
          (verdict.switch_sides ? theirs : mine) = c;
        }
      }
    }
    done[static_cast<std::size_t>(t)] = 1;
  });
  if (std::find(done.begin(), done.end(), 0) != done.end()) return out;  // cut short: depth 1
  for (int t = 0; t < static_cast<int>(to_search.size()); ++t) {
    if (search[static_cast<std::size_t>(t)] == 0) continue;
    if (expired(deadline)) return out;
    const int j = order[static_cast<std::size_t>(t / outcomes)];
    const std::uint64_t next_seed = taskSeed(seed ^ kLookaheadSalt, static_cast<std::uint64_t>(j),
                                             static_cast<std::uint64_t>(t % outcomes));
    const NextPlan next = (*plan_next)(to_search[static_cast<std::size_t>(t)], next_seed);
    own[static_cast<std::size_t>(t)] = next.success;
    correction[static_cast<std::size_t>(t)] = next.value - depth_one[static_cast<std::size_t>(t)];
  }
  if (expectimax && expired(deadline)) return out;  // the last search may be cut short

  out.finalists = order;
  out.outcomes = n;
  double best_score = 0.0;
  for (std::size_t f = 0; f < order.size(); ++f) {
    double mine = 0.0, theirs = 0.0, expected = 0.0;
    for (int k = 0; k < outcomes; ++k) {
      const std::size_t t = f * static_cast<std::size_t>(outcomes) + static_cast<std::size_t>(k);
      mine += own[t];
      theirs += opponent[t];
      if (expectimax) expected += correction[t];
    }
    out.chance.push_back(mine / outcomes);
    out.opponent_chance.push_back(theirs / outcomes);
    // The expectimax as a control variate: the depth-1 mean over all the finalist's samples,
    // corrected by how much the planner's next decision is worth more or less than the depth-1
    // rating on the outcomes searched. A mean of the expectimax values alone over a few
    // outcomes would carry the full spread of kept against missed (about ±10 points at 8
    // outcomes), and the finalists would be ranked by it (measured: 466 against 467 of 800 x2
    // games); the difference is 0 on every outcome not searched.
    const double d1 = sel.stats[static_cast<std::size_t>(order[f])].mean;
    const double score = expectimax ? d1 + expected / outcomes
                                    : d1 + params.lambda_next * mine / outcomes -
                                          params.lambda_opponent * theirs / outcomes;
    if (out.best < 0 || score > best_score) {
      out.best = order[f];
      best_score = score;
    }
  }
  return out;
}

}  // namespace ghostball::agent::planner
