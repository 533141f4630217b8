// The `jpool` player (issue 8): JPool's planner (thesis ch. 3–4) on our physics. For a shot
// turn: candidate shots from the step trees (agent/shots), aimed into shot variants
// (aiming.h), plus safeties (safety.h), from the current cue ball or from each ball-in-hand spot
// (placement.h); then Monte-Carlo selection by successive halving (selection.h) within the time
// budget (time_budget.h). The break is the stored one (agent/break); decision turns are chosen by
// comparing the best shot's estimated success with params.keep_shooting_min.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "agent/planner/params.h"
#include "agent/planner/rating.h"
#include "agent/planner/worker_pool.h"
#include "agent/player.h"

namespace ghostball::agent::planner {

// One variant the selection rated: what it would play and the estimate behind it.
struct RatedVariant {
  rules::GameShot shot;
  bool safety = false;
  bool position = false;  // its V0 stops the cue ball in a crossing zone
  int samples = 0;        // 0: the deadline left it unsampled (value is its noiseless prior)
  double value = 0.0;     // mean sample value (rating.h units)
  double success = 0.0;
  double foul = 0.0;
};

// The planner's answer and its own estimate of it.
struct Plan {
  rules::GameShot shot;
  std::string kind;  // "pot", "safety", "push-out", "break", "decision", "fallback", "concede"
  bool place_cue = false;     // cue_x, cue_y are a placement
  double value = 0.0;         // mean sample value (rating.h units)
  double success = 0.0;       // estimated chance the shooter keeps the turn (or wins)
  double foul = 0.0;          // estimated chance of a foul
  int samples = 0;            // samples behind the estimate
  int variants = 0;           // variants that entered the selection
  int candidates = 0;         // step-tree shots aimed
  int naive_failed = 0;       // aimed (candidate, a, b, V0) whose geometric φ did not pot
  int repaired = 0;           // of those, repaired by the φ scan
  int position_variants = 0;  // variants whose V0 stops the cue ball in a crossing zone
  bool position = false;      // the chosen shot is one of them
  long total_samples = 0;
  int lookahead_outcomes = 0;  // outcomes searched at depth 2 (lookahead.h); 0: depth 1 only
  bool widened = false;        // a hard position searched again wider (widen_below)
  bool deadline_hit = false;
  double seconds = 0.0;  // wall time of the decision
  // Every variant of the selection that chose `shot`, in the selection's order (empty for the
  // break, decisions and fallbacks). For tools and the Python API; the choice never reads it.
  std::vector<RatedVariant> rated;
};

class JPoolPlanner {
 public:
  JPoolPlanner(PlannerParams params, int threads, std::uint64_t seed);

  // The answer for a non-terminal `state`. `decision_index` separates the seeds of successive
  // decisions of one player (the player counts them).
  Plan plan(const rules::GameState& state, const physics::Noise& noise, const Clock& clock,
            std::uint64_t decision_index = 0);

  const PlannerParams& params() const { return params_; }

 private:
  Plan planShot(const rules::GameState& state, const physics::Noise& noise,
                std::chrono::steady_clock::time_point deadline, std::uint64_t seed);
  Plan planBreak(const rules::GameState& state, const physics::Noise& noise,
                 std::chrono::steady_clock::time_point deadline, std::uint64_t seed);
  // 9-ball TT_NINEBALL_FIRST_SHOT: the best shot, or a push-out when that rates better.
  Plan planFirstShot(const rules::GameState& state, const physics::Noise& noise, const Clock& clock,
                     std::chrono::steady_clock::time_point deadline, std::uint64_t seed);
  Plan planDecision(const rules::GameState& state, const physics::Noise& noise, const Clock& clock,
                    std::uint64_t seed);
  Plan fallback(const rules::GameState& state);

  PlannerParams params_;
  PlannerParams nine_params_;               // nineBallParams(params_)
  PlannerParams wide_params_;               // wideParams(params_)
  PlannerParams second_params_;             // secondLevelParams(params_): depth 2's planner
  PlannerParams nine_second_params_;        // secondLevelParams(nine_params_)
  const PlannerParams* active_ = &params_;  // of the game being planned (set by plan())
  std::uint64_t seed_;
  WorkerPool pool_;
  std::vector<Scratch> scratch_;  // one per worker
};

class JPoolPlayer final : public Player {
 public:
  JPoolPlayer(PlannerParams params, int threads, std::uint64_t seed)
      : planner_(std::move(params), threads, seed) {}
  std::string_view name() const override { return "jpool"; }
  rules::GameShot decide(const rules::GameState& state, const physics::Noise& noise,
                         const Clock& budget) override;
  const Plan& lastPlan() const { return last_; }

 protected:
  rules::GameShot breakShot(const rules::GameState& s, const physics::Noise& n,
                            const Clock& c) override {
    return decide(s, n, c);
  }
  rules::GameShot shot(const rules::GameState& s, const physics::Noise& n,
                       const Clock& c) override {
    return decide(s, n, c);
  }

 private:
  JPoolPlanner planner_;
  Plan last_;
  std::uint64_t decisions_ = 0;
};

std::unique_ptr<Player> makeJPoolPlayer(std::uint64_t seed, const PlayerOptions& options);

}  // namespace ghostball::agent::planner
