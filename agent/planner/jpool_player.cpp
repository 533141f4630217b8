#include "agent/planner/jpool_player.h"

#include <algorithm>
#include <bit>
#include <optional>

#include "agent/break/stored_break.h"
#include "agent/planner/aiming.h"
#include "agent/planner/break_choice.h"
#include "agent/planner/lookahead.h"
#include "agent/planner/placement.h"
#include "agent/planner/position_speed.h"
#include "agent/planner/safety.h"
#include "agent/planner/selection.h"
#include "agent/planner/time_budget.h"
#include "agent/shots/step_tree.h"
#include "physics/constants.h"
#include "rules/game.h"

namespace ghostball::agent::planner {
namespace {

using Time = std::chrono::steady_clock::time_point;

double since(Time t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool expired(Time deadline) {
  return std::chrono::steady_clock::now() >= deadline;
}

// The selection's winner and its estimate into `p` (a variant the deadline left unsampled is
// estimated by its noiseless prior).
void takeSelection(Plan& p, const std::vector<Variant>& variants, const Selection& sel) {
  const Variant& best = variants[static_cast<std::size_t>(sel.best)];
  const VariantStats& st = sel.stats[static_cast<std::size_t>(sel.best)];
  p.shot = best.shot;
  p.value = st.samples > 0 ? st.mean : best.prior;
  p.success = st.success;
  p.foul = st.foul;
  p.samples = st.samples;
  p.variants = static_cast<int>(variants.size());
  p.total_samples = sel.total_samples;
  p.deadline_hit = sel.deadline_hit;
  p.rated.clear();
  p.rated.reserve(variants.size());
  for (std::size_t k = 0; k < variants.size(); ++k) {
    const VariantStats& s = sel.stats[k];
    p.rated.push_back({variants[k].shot, variants[k].safety, variants[k].position, s.samples,
                       s.samples > 0 ? s.mean : variants[k].prior, s.success, s.foul});
  }
}

// Where a decision turn leaves the game: `d` applied to a copy of `state`.
std::optional<rules::GameState> afterDecision(const rules::GameState& state, rules::Decision d,
                                              Scratch& scratch) {
  rules::GameState s = state;
  const rules::ShotReport r = rules::executeShot(s, decisionShot(d), scratch.sim, scratch.rng);
  if (r.error != rules::RulesError::kNone || r.result == rules::ShotResult::kBadParams) {
    return std::nullopt;
  }
  return s;
}

// A push-out's worth (9-ball, spec §10.5): after it the opponent chooses who shoots the position
// it leaves, so a rational opponent leaves the pusher the smaller of the shooter's chance p and
// 1 − p. p is the rating's position term A (the easiest direct shot on the lowest ball from the
// cue ball's rest, as a chance under φ noise). A scratch is a foul: ball in hand for the opponent,
// worth 0. The push is sampled under the game's noise like any shot.
struct PushOut {
  rules::GameShot shot;
  double value = -1.0;  // mean of min(p, 1 − p) over the samples; −1: none found
  int samples = 0;
};

constexpr double kPushStepDeg = 10.0;               // φ all round
constexpr double kPushSpeeds[] = {0.8, 1.6};        // m/s: a roll to a new spot, softly or further
constexpr int kPushSamples = 6;                     // noise draws per push
constexpr std::uint64_t kPushSalt = 0x50555348ull;  // "PUSH"

PushOut searchPushOut(const rules::GameState& state, const physics::Noise& noise,
                      const Evaluator& evaluator, WorkerPool& pool, std::vector<Scratch>& scratch,
                      std::uint64_t seed, Time deadline) {
  const physics::Ball* cue = state.table.find(physics::kCueBall);
  PushOut best;
  if (cue == nullptr || !physics::isInPlay(cue->state)) return best;
  const PlannerParams& P = evaluator.params();
  std::vector<rules::GameShot> pushes;
  for (double phi = 0.0; phi < 360.0; phi += kPushStepDeg) {
    for (const double v : kPushSpeeds) {
      const auto legal = legalParams(state.table, {0.0, 0.0, 0.0, phi, v}, P.theta_deg);
      if (!legal) continue;
      rules::GameShot s;
      s.params = *legal;
      s.ball = physics::kUnknownBall;
      s.pocket = physics::Pocket::kUnknown;
      s.decision = rules::Decision::kNineBallPushOut;
      pushes.push_back(s);
    }
  }
  std::vector<double> worth(pushes.size() * kPushSamples, -1.0);
  pool.run(static_cast<int>(worth.size()), [&](int t, int worker) {
    if (expired(deadline)) return;
    const std::size_t i = static_cast<std::size_t>(t) / kPushSamples;
    const int k = t % kPushSamples;
    Scratch& sc = scratch[static_cast<std::size_t>(worker)];
    sc.rng.seed(taskSeed(seed, kPushSalt + i, static_cast<std::uint64_t>(k)));
    const physics::ShotParams noisy = noise.applied(pushes[i].params, sc.rng);
    physics::TableState post = state.table;
    const physics::ShotOutcome out = sc.sim.simulate(post, noisy);
    if (!out.ok()) return;  // refused: the server asks again; not a push worth choosing
    const rules::Verdict v = rules::judgeShot(state, pushes[i], out.summary, post);
    double value = 0.0;
    if (!v.foul && !v.game_over) {
      rules::GameState after = state;
      if (rules::applyVerdict(after, v, post, nullptr) == rules::RulesError::kNone) {
        const physics::Ball* c = after.table.find(physics::kCueBall);
        if (c != nullptr && physics::isInPlay(c->state)) {
          const double chance = evaluator.position(after.table, c->pos, targetMask(after), sc);
          value = std::min(chance, 1.0 - chance);
        }
      }
    }
    worth[static_cast<std::size_t>(t)] = value;
  });
  for (std::size_t i = 0; i < pushes.size(); ++i) {
    double sum = 0.0;
    int n = 0;
    for (int k = 0; k < kPushSamples; ++k) {
      const double w = worth[i * kPushSamples + static_cast<std::size_t>(k)];
      if (w < 0.0) continue;
      sum += w;
      ++n;
    }
    if (n == 0) continue;
    if (sum / n > best.value) {
      best.value = sum / n;
      best.shot = pushes[i];
      best.samples = n;
    }
  }
  return best;
}

}  // namespace

JPoolPlanner::JPoolPlanner(PlannerParams params, int threads, std::uint64_t seed)
    : params_(std::move(params)),
      nine_params_(nineBallParams(params_)),
      wide_params_(wideParams(params_)),
      second_params_(secondLevelParams(params_)),
      nine_second_params_(secondLevelParams(nine_params_)),
      seed_(seed),
      pool_(threads),
      scratch_(static_cast<std::size_t>(pool_.size())) {}

Plan JPoolPlanner::plan(const rules::GameState& state, const physics::Noise& noise,
                        const Clock& clock, std::uint64_t decision_index) {
  const Time t0 = std::chrono::steady_clock::now();
  const std::uint64_t seed = taskSeed(seed_, decision_index, 0x6a706f6f6cull);  // "jpool"
  active_ = state.game_type == rules::GameType::kNineBall ? &nine_params_ : &params_;
  Plan p;
  if (rules::isTerminal(state)) {
    p.shot = concession();
    p.kind = "concede";
  } else if (rules::isDecisionAllowed(state)) {
    p = planDecision(state, noise, clock, seed);
  } else if (state.turn_type == rules::TurnType::kBreak) {
    p = planBreak(state, noise, shotDeadline(clock, 7, *active_), seed);
  } else if (state.game_type == rules::GameType::kNineBall) {
    // 9-ball: the shooter runs every ball left, not a group.
    const int own = std::popcount(objectBallMask(state.table));
    const Time deadline = shotDeadline(clock, own, *active_);
    p = state.turn_type == rules::TurnType::kNineBallFirstShot
            ? planFirstShot(state, noise, clock, deadline, seed)
            : planShot(state, noise, deadline, seed);
  } else {
    const int own = std::popcount(targetMask(state));
    const Time deadline = shotDeadline(clock, own, *active_);
    p = planShot(state, noise, deadline, seed);
    if (p.samples > 0 && p.success < params_.widen_below && !expired(deadline)) {
      // A hard position: the losses are there, and so is the time to look wider.
      active_ = &wide_params_;
      Plan wide = planShot(state, noise, deadline, taskSeed(seed, 0x77696465ull, 0));  // "wide"
      active_ = &params_;
      if (wide.samples > 0 && wide.value > p.value) p = std::move(wide);
      p.widened = true;
    }
  }
  p.seconds = since(t0);
  return p;
}

Plan JPoolPlanner::planBreak(const rules::GameState& state, const physics::Noise& noise,
                             Time deadline, std::uint64_t seed) {
  std::vector<Variant> variants;
  std::vector<rules::GameState> placed;
  breakVariants(state, variants, placed, scratch_[0], noiseScale(noise), params_);
  Plan p;
  p.kind = "break";
  p.place_cue = true;
  if (variants.empty()) {
    // No spot of a known break is free (a non-standard rack): FastFiz's default break.
    p.shot.params = {0.0, 0.0, 5.0, 270.0, 6.0};
    p.shot.cue_x = 0.5 * physics::kTableWidth;
    p.shot.cue_y = physics::kHeadStringY;
    p.shot.ball = physics::kUnknownBall;
    p.shot.pocket = physics::Pocket::kUnknown;
    physics::TableState t = state.table;
    t.setBall(physics::kCueBall, physics::BallState::kStationary, {p.shot.cue_x, p.shot.cue_y});
    if (auto legal = legalParams(t, p.shot.params, p.shot.params.theta)) p.shot.params = *legal;
    return p;
  }
  const Evaluator evaluator(*active_, state, noise);
  const Selection sel = selectBySuccessiveHalving(variants, placed, evaluator, noise, pool_,
                                                  scratch_, seed, deadline);
  takeSelection(p, variants, sel);
  return p;
}

Plan JPoolPlanner::planDecision(const rules::GameState& state, const physics::Noise& noise,
                                const Clock& clock, std::uint64_t seed) {
  // Play on when the best shot from the position the decision leaves is likely enough to
  // succeed; otherwise the other option (8-ball: re-rack and break ourselves, since our break is
  // the stored one; 9-ball push-out: hand it back).
  rules::Decision other = rules::Decision::kRerack;
  if (state.turn_type == rules::TurnType::kNineBallPushOut) {
    other = rules::Decision::kNineBallPushOut;
  }
  Plan p;
  p.kind = "decision";
  p.shot = decisionShot(other);
  const std::optional<rules::GameState> on =
      afterDecision(state, rules::Decision::kKeepShooting, scratch_[0]);
  if (!on || !rules::isShotRequired(*on)) return p;
  const bool nine = state.game_type == rules::GameType::kNineBall;
  const int own = std::popcount(nine ? objectBallMask(on->table) : targetMask(*on));
  const Plan shot = planShot(*on, noise, shotDeadline(clock, own, *active_), seed);
  p.success = shot.success;
  p.value = shot.value;
  p.samples = shot.samples;
  p.total_samples = shot.total_samples;
  // 9-ball push-out answer: handing it back gives the opponent this very position, so the shot
  // is judged from both sides: play it when it keeps the turn at least as often as it fails.
  const double keep_min = nine ? active_->push_out_keep_min : active_->keep_shooting_min;
  if (shot.kind == "pot" && shot.success >= keep_min) {
    p.shot = decisionShot(rules::Decision::kKeepShooting);
  }
  return p;
}

Plan JPoolPlanner::planFirstShot(const rules::GameState& state, const physics::Noise& noise,
                                 const Clock& clock, Time deadline, std::uint64_t seed) {
  // The first shot after the break may be a push-out (spec §10.5). Play the best shot when it is
  // likely to keep the turn; otherwise push when the position the push leaves is worth more to us
  // than the shot: min(p, 1 − p) (searchPushOut) against the pot's estimated success (a safety
  // counts as none: the push hands over no ball in hand and no free shot on a hook).
  Plan play = planShot(state, noise, deadline, seed);
  const double play_worth = play.kind == "pot" ? play.success : 0.0;
  if (play_worth >= active_->push_out_play_min) return play;
  const int own = std::popcount(objectBallMask(state.table));
  const Evaluator evaluator(*active_, state, noise);
  const PushOut push = searchPushOut(state, noise, evaluator, pool_, scratch_, seed,
                                     shotDeadline(clock, own, *active_));
  if (push.value <= play_worth) return play;
  Plan p;
  p.kind = "push-out";
  p.shot = push.shot;
  p.value = push.value;
  p.samples = push.samples;
  p.candidates = play.candidates;
  p.total_samples = play.total_samples + push.samples;
  return p;
}

Plan JPoolPlanner::fallback(const rules::GameState& state) {
  // No sampled variant (no time, or nothing aims): a full hit on a legal target at a medium
  // speed, calling nothing, from the best placement if one is needed.
  Plan p;
  p.kind = "fallback";
  physics::TableState table = state.table;
  physics::Vec2 cue{0.5 * physics::kTableWidth, physics::kHeadStringY};
  if (rules::isPositionRequired(state)) {
    p.place_cue = true;
    const auto spots = placementSpots(state, targetMask(state), 1, scratch_[0]);
    if (!spots.empty()) cue = spots.front();
    table.setBall(physics::kCueBall, physics::BallState::kStationary, cue);
  } else if (const physics::Ball* c = table.find(physics::kCueBall)) {
    cue = c->pos;
  }
  p.shot.cue_x = cue.x;
  p.shot.cue_y = cue.y;
  p.shot.ball = physics::kUnknownBall;
  p.shot.pocket = physics::Pocket::kUnknown;
  const std::uint32_t targets = targetMask(state);
  for (const physics::Ball& b : table) {
    if (b.id == physics::kCueBall || (targets & shots::ballBit(b.id)) == 0) continue;
    const physics::Vec2 d = b.pos - cue;
    double phi = physics::radiansToDegrees(std::atan2(d.y, d.x));
    if (phi < 0.0) phi += 360.0;
    if (auto legal = legalParams(table, {0.0, 0.0, 0.0, phi, 1.5}, active_->theta_deg)) {
      p.shot.params = *legal;
      return p;
    }
  }
  for (double phi = 0.0; phi < 360.0; phi += 15.0) {
    if (auto legal = legalParams(table, {0.0, 0.0, 0.0, phi, 1.5}, active_->theta_deg)) {
      p.shot.params = *legal;
      return p;
    }
  }
  p.shot.params = {0.0, 0.0, 70.0, 90.0, 1.5};
  return p;
}

Plan JPoolPlanner::planShot(const rules::GameState& state, const physics::Noise& noise,
                            Time deadline, std::uint64_t seed) {
  const PlannerParams& P = *active_;
  const std::uint32_t targets = targetMask(state);
  const bool placing = rules::isPositionRequired(state);
  const bool game_is_eight = state.game_type == rules::GameType::kEightBall;
  // 9-ball (spec §10.5): the lowest ball is struck first, and then any ball may drop (the 9 by a
  // combination, carom or kiss wins). 8-ball: the shooter's legal balls only.
  const shots::ShotOptions so = candidateOptions(P, state);

  // The states to shoot from: the table as it is, or one per ball-in-hand spot.
  std::vector<rules::GameState> placed;
  if (placing) {
    for (const physics::Vec2 spot : placementSpots(state, targets, P.placements, scratch_[0])) {
      rules::GameState s = state;
      rules::GameShot probe;
      probe.cue_x = spot.x;
      probe.cue_y = spot.y;
      probe.params = {0.0, 0.0, 5.0, 0.0, 1.0};
      if (rules::prepareShot(s, probe, rules::Ruleset::kFastFiz, scratch_[0].rng).needs_physics) {
        placed.push_back(s);
      }
    }
  } else {
    placed.push_back(state);
  }
  if (placed.empty()) return fallback(state);
  const Evaluator evaluator(P, state, noise);

  // Candidates per placement (a placement's share shrinks so ball in hand costs about as much
  // as a normal shot).
  struct AimTask {
    int placement;
    int candidate;
    double a_mm, b_mm, v;
  };
  std::vector<std::vector<shots::Shot>> candidates(placed.size());
  std::vector<AimTask> tasks;
  const int per_placement =
      placing ? std::max(2, P.max_candidates / static_cast<int>(placed.size()) + 1)
              : P.max_candidates;
  int total_candidates = 0;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const auto& all = scratch_[0].generator.generate(placed[i].table, so);
    for (const shots::Shot& s : all) {
      if (static_cast<int>(candidates[i].size()) >= per_placement) break;
      candidates[i].push_back(s);
    }
    for (std::size_t c = 0; c < candidates[i].size(); ++c) {
      for (const double a : P.sides) {
        for (const double b : P.spins) {
          for (const double v : P.speeds) {
            tasks.push_back({static_cast<int>(i), static_cast<int>(c),
                             a * physics::kBallRadius * 1000.0, b * physics::kBallRadius * 1000.0,
                             v});
          }
        }
      }
    }
    total_candidates += static_cast<int>(candidates[i].size());
  }
  std::vector<std::optional<Variant>> aimed(tasks.size());
  std::vector<char> naive_failed(tasks.size(), 0);
  pool_.run(static_cast<int>(tasks.size()), [&](int t, int worker) {
    if (expired(deadline)) return;
    const AimTask& task = tasks[static_cast<std::size_t>(t)];
    AimInput in;
    in.placed = &placed[static_cast<std::size_t>(task.placement)];
    in.placement = task.placement;
    in.evaluator = &evaluator;
    in.sigma_phi_deg = noise.sigma.phi;
    const shots::Shot& c = candidates[static_cast<std::size_t>(task.placement)]
                                     [static_cast<std::size_t>(task.candidate)];
    auto v = aimCandidate(in, c, task.candidate, task.a_mm, task.b_mm, task.v,
                          scratch_[static_cast<std::size_t>(worker)]);
    naive_failed[static_cast<std::size_t>(t)] = !v || !v->naive_ok;
    aimed[static_cast<std::size_t>(t)] = std::move(v);
  });

  // Position play (listing 3.1): per candidate and (a, b), V0 that stops the cue ball in the
  // crossing zones of its path, against the shape zones of the balls left for the shooter.
  std::vector<PositionVariants> positioned;
  if (P.position_targets > 0 && !expired(deadline)) {
    const std::uint32_t eight = game_is_eight ? shots::ballBit(physics::kEightBall) : 0u;
    // Shape zones ignore the cue ball, and the placed states differ only in it: one set serves
    // every ball-in-hand spot.
    position::ShapeZones zones;
    position::ShapeZoneOptions zo;
    // 9-ball: position is for the ball after the one pocketed, the next lowest (the zones of the
    // shot's own balls are excluded per candidate below).
    zo.pocketable = game_is_eight ? targets | eight : nextLowestMask(placed.front().table);
    zones.compute(placed.front().table, zo);
    struct PositionTask {
      int placement, candidate;
      double a_mm, b_mm;
    };
    std::vector<PositionTask> ptasks;
    for (std::size_t i = 0; i < placed.size(); ++i) {
      for (std::size_t c = 0; c < candidates[i].size(); ++c) {
        for (const double a : P.sides) {
          for (const double b : P.spins) {
            ptasks.push_back({static_cast<int>(i), static_cast<int>(c),
                              a * physics::kBallRadius * 1000.0,
                              b * physics::kBallRadius * 1000.0});
          }
        }
      }
    }
    positioned.resize(ptasks.size());
    pool_.run(static_cast<int>(ptasks.size()), [&](int t, int worker) {
      if (expired(deadline)) return;
      const PositionTask& task = ptasks[static_cast<std::size_t>(t)];
      const shots::Shot& c = candidates[static_cast<std::size_t>(task.placement)]
                                       [static_cast<std::size_t>(task.candidate)];
      PositionInput in;
      in.aim.placed = &placed[static_cast<std::size_t>(task.placement)];
      in.aim.placement = task.placement;
      in.aim.evaluator = &evaluator;
      in.aim.sigma_phi_deg = noise.sigma.phi;
      in.zones = &zones;
      // The 8's zones count only when the shot pockets the shooter's last group ball.
      const bool last_ball = std::popcount(targets) == 1 && c.ball != physics::kEightBall;
      in.exclude = last_ball ? 0u : eight;
      positioned[static_cast<std::size_t>(t)] = positionVariants(
          in, c, task.candidate, task.a_mm, task.b_mm, scratch_[static_cast<std::size_t>(worker)]);
    });
  }

  Plan p;
  p.place_cue = placing;
  p.candidates = total_candidates;
  std::vector<Variant> variants;
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    if (naive_failed[t]) {
      ++p.naive_failed;
      if (aimed[t]) ++p.repaired;
    }
    if (aimed[t]) variants.push_back(*aimed[t]);
  }
  for (const PositionVariants& pv : positioned) {
    for (const std::optional<Variant>& v : pv.variants) {
      if (!v) continue;
      variants.push_back(*v);
      ++p.position_variants;
    }
  }
  std::stable_sort(variants.begin(), variants.end(),
                   [](const Variant& a, const Variant& b) { return a.prior > b.prior; });
  if (static_cast<int>(variants.size()) > P.max_variants) {
    variants.resize(static_cast<std::size_t>(P.max_variants));
  }
  if (!expired(deadline) && static_cast<int>(variants.size()) < P.sweep_below) {
    AimInput in;
    in.placed = &placed.front();
    in.evaluator = &evaluator;
    in.sigma_phi_deg = noise.sigma.phi;
    for (Variant& v : sweepPots(in, so.pocketable, P.sweep_variants, scratch_[0])) {
      variants.push_back(std::move(v));
    }
  }
  if (!expired(deadline) && P.safety_variants > 0) {
    AimInput in;
    in.placed = &placed.front();
    in.evaluator = &evaluator;
    in.sigma_phi_deg = noise.sigma.phi;
    for (Variant& v : safetyVariants(in, targets, P.safety_variants, scratch_[0])) {
      variants.push_back(std::move(v));
    }
  }
  if (variants.empty()) {
    Plan f = fallback(state);
    f.candidates = p.candidates;
    f.naive_failed = p.naive_failed;
    f.repaired = p.repaired;
    return f;
  }
  Selection sel = selectBySuccessiveHalving(variants, placed, evaluator, noise, pool_, scratch_,
                                            seed, deadline);
  // The planner-level second level: the game's own search, smaller, on each outcome (the
  // normal one even when this is the wide search: a wide search per outcome costs seconds).
  PlanNext plan_next;
  if (P.lookahead_plan_samples > 0) {
    plan_next = [&](const rules::GameState& next, std::uint64_t next_seed) {
      const PlannerParams* saved = active_;
      active_ = game_is_eight ? &second_params_ : &nine_second_params_;
      const Plan q = planShot(next, noise, deadline, next_seed);
      active_ = saved;
      return NextPlan{q.success, q.value};
    };
  }
  const Lookahead deeper = lookAhead(variants, placed, sel, P, noise, pool_, scratch_, seed,
                                     deadline, plan_next ? &plan_next : nullptr);
  if (deeper.best >= 0) sel.best = deeper.best;
  p.lookahead_outcomes = deeper.outcomes;
  const Variant& best = variants[static_cast<std::size_t>(sel.best)];
  takeSelection(p, variants, sel);
  p.kind = best.safety ? "safety" : "pot";
  p.position = best.position;
  return p;
}

rules::GameShot JPoolPlayer::decide(const rules::GameState& state, const physics::Noise& noise,
                                    const Clock& budget) {
  last_ = planner_.plan(state, noise, budget, decisions_++);
  return last_.shot;
}

std::unique_ptr<Player> makeJPoolPlayer(std::uint64_t seed, const PlayerOptions& options) {
  PlannerParams params;
  if (!options.params_text.empty())
    params = paramsFromText(options.params_text,
                            options.params_file.empty() ? "params" : options.params_file);
  else if (!options.params_file.empty())
    params = loadParams(options.params_file);
  return std::make_unique<JPoolPlayer>(std::move(params), std::max(1, options.threads), seed);
}

}  // namespace ghostball::agent::planner
