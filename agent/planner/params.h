// Every tunable of the jpool planner in one struct (issue 8 items 3–5), loadable from a JSON file
// so play styles can be compared without rebuilding: `--params FILE` holds any subset of the
// keys below (the names of the fields); keys left out keep their defaults, unknown keys are an
// error so a typo cannot silently change nothing.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace ghostball::agent::planner {

// The most position variants per aimed (candidate, a, b) (position_speed.h).
inline constexpr int kMaxPositionTargets = 3;

struct PlannerParams {
  // --- Rating (thesis §4.3, eq. 4.2–4.3): the weights of the six terms A–F. ---
  double lambda_a = 16.0;  // A: the shooter's position (easiest next direct shot), in [0, 1]
  double lambda_b = 2.0;   // B: the opponent's position, inverted, in [0, 1]
  double lambda_c = 4.0;   // C: sum of the pocketed balls' difficulty
  double lambda_d = 4.0;   // D: the shooter's balls' average difficulty, inverted
  double lambda_e = 2.0;   // E: the opponent's balls' average difficulty
  double lambda_f = 3.0;   // F: difficulty removed from the moved (not pocketed) balls
  // G (ours, 8-ball): the 8's openness, 1 − its difficulty, when the shooter keeps the turn. The
  // 8 is every run-out's last ball; a depth-1 rating that ignores it pots the group and is left
  // with the 8 buried in the break's cluster (all 16 no-noise off-break losses of c6c3b1a).
  double lambda_eight = 15.0;
  // H (ours, 9-ball): when the turn passes, the opponent left with no direct path to any part of
  // the lowest ball (a hook: it must kick or foul, spec §10.5); the second weight when the
  // opponent is on two consecutive fouls, where a foul loses it the game.
  double lambda_hook = 4.0;
  double lambda_hook_two_fouls = 12.0;
  // What a sample's outcome is worth before the terms (ours: the thesis rates a failing sample
  // 0; these put a turn kept well above a turn lost, and a foul below it).
  double value_keep_turn = 30.0;
  double value_win = 100.0;
  double value_loss = -100.0;
  double value_foul = -6.0;
  double value_lost_turn = 0.0;
  // A = erf(m / (√2·σ)) for the next direct shot's margin m: the chance that an aiming error of
  // deviation σ (degrees) stays inside the margin, a stand-in for the next shot's success.
  // σ is position_sigma_deg at E_FastFiz ×1 and follows the game's noise K (noiseScale): σ =
  // position_sigma_deg · clamp(K, position_sigma_min_scale, position_sigma_max_scale), so at ×2
  // a narrow next shot is worth what it is there; without noise, the ×1 σ (1 and 1: the fixed σ
  // of before).
  double position_sigma_deg = 0.3;
  double position_sigma_min_scale = 0.5;
  double position_sigma_max_scale = 4.0;
  // Where the next direct shot rates A below `position_indirect_below`, A is also rated on the
  // step tree's other shots from the cue ball's rest (banks, kicks, combinations: their cue
  // margin × `position_indirect_scale`, the larger A kept). A last ball or an 8 without a direct
  // shot from anywhere the cue ball can go rates A = 0 on every leave, so without this the
  // choice between leaves with a 90 % bank and leaves with nothing is blind. 0: off.
  double position_indirect_below = 0.0;
  double position_indirect_scale = 1.0;

  // --- Aiming (§3.3) ---
  int max_candidates = 10;       // step-tree shots taken (easiest first)
  int max_object_balls = 2;      // 1: only direct shots of one object ball; 2: combinations
  bool allow_rails = true;       // banks and kicks
  double min_margin_deg = 0.05;  // step-tree shots below this are not aimed
  double repair_span_deg = 1.2;  // φ scanned each side of the naive aim to find the window
  double repair_step_deg = 0.1;  // the scan's step
  std::vector<double> speeds{1.2, 1.8, 2.6, 3.6};  // m/s, V0 variations (inverse-physics hook)
  std::vector<double> spins{-0.5, 0.0, 0.5};       // b in ball radii (draw < 0 < follow)
  std::vector<double> sides{0.0};                  // a in ball radii
  double theta_deg = 5.0;  // lowest cue elevation tried (raised until legal)
  // Position play (position_speed.h, listing 3.1): per aimed (candidate, a, b), up to this many
  // extra variants whose V0 stops the cue ball in the best crossing zones of the path of the same
  // shot played at position_probe_speed (m/s). 0: the speed grid only.
  int position_targets = 2;
  double position_probe_speed = 4.5;

  // --- Selection (§4.1–4.2): successive halving over the aimed variants. ---
  int samples_first_round = 8;  // per variant in the first round
  int samples_total = 400;      // what the survivor has seen at least, when time allows (thesis)
  int max_variants = 48;        // aimed variants entering the first round
  int safety_variants = 12;     // safeties entering the first round
  int sweep_below = 4;          // fewer aimed pots than this: also sweep φ for pots (safety.h)
  int sweep_variants = 8;       // sweep pots entering the first round
  // The 8-ball break (break_choice.h): the breaks to sample, 7 numbers each (a mm, b mm, θ °,
  // φ °, V0 m/s, cue x m, y m), in place of the stored ones; a single 0: the stored ones
  // (namesBreaks).
  std::vector<double> breaks{0.0};
  // The stored run-out break alone where one was measured for the game's noise (stored_break.h);
  // false, or at other noise levels: the stored breaks of every level and table 4.1's compete.
  bool runout_break = true;
  // Common random numbers: sample k of every variant draws the same noise (taskSeed(seed, 0, k)),
  // so the halving compares variants on the same executions and a difference in their means is
  // the shots' difference, not the draws'. false: each variant draws its own (taskSeed(seed, j,
  // k)).
  bool common_noise = false;
  // Depth 2 (lookahead.h): the best `lookahead_finalists` variants of the halving (0: off)
  // re-ranked by their depth-1 mean + lambda_next × the chance of keeping the turn twice −
  // lambda_opponent × the opponent's chance to pot after a passed turn, from their first
  // `lookahead_outcomes` samples; each outcome's next shot: the `lookahead_candidates`
  // easiest aimed at `lookahead_speeds` (m/s), the two widest sampled `lookahead_samples` times.
  // Only while the shooter has at most `lookahead_max_balls` legal balls (the 8 included; an
  // open table's are all 15), and only at a noise of at least `lookahead_min_noise` × E_FastFiz
  // (noiseScale; 0: under any noise, measured ahead at ×0.5, ×1 and ×2, planner README). In
  // 9-ball `nine_lookahead_finalists` stands in for lookahead_finalists.
  int lookahead_finalists = 6;
  double lookahead_min_noise = 0.0;
  // Without noise every sample of a variant is the same shot, so depth 2 is exact with one
  // outcome per finalist and one sample per next shot, and cheap: it then runs over the best
  // `noiseless_finalists` variants (0 or 1: off; the form under noise never runs without noise),
  // which avoids leaving no next shot, at every ball count (lookahead_max_balls and
  // lookahead_min_noise are for depth 2 under noise).
  int noiseless_finalists = 8;
  int lookahead_outcomes = 8;
  int lookahead_candidates = 3;
  std::vector<double> lookahead_speeds{1.8, 2.6};
  int lookahead_samples = 16;
  // 4, not 3: from four legal balls at ×1, 571 against 559 of 600 paired games (planner README).
  int lookahead_max_balls = 4;
  // Shots followed along one sampled path from each outcome (1: the next shot only); the
  // chance is then the product of each step's, an estimate of running that many balls.
  int lookahead_depth = 1;
  // The second level by the planner itself (issue 19 part 2; the two-shot audit's measure): when
  // > 0, depth 2 is an expectimax. Each outcome where we shoot again is planned by the whole
  // pipeline (step trees, aiming, position play, halving) with `lookahead_plan_samples` as
  // samples_total and `lookahead_plan_variants` as max_variants, without depth 2 or widening
  // inside, and is worth that plan's value in place of its depth-1 rating. A finalist's score is
  // its depth-1 mean over all its samples plus the mean over its outcomes of (plan value −
  // depth-1 rating), a control variate (lambda_next and lambda_opponent unused). 0: the cheap
  // next shot.
  int lookahead_plan_samples = 48;
  int lookahead_plan_variants = 16;
  double lambda_next = 30.0;
  double lambda_opponent = 30.0;
  // A hard position (issue 19 part 1: widen what is aimed where the losses are): when the best
  // shot found keeps the turn in under `widen_below` of its samples (0: never), the 8-ball shot
  // is searched again with the wide_* fields in place of max_candidates, max_variants, sides,
  // spins and speeds, and the better of the two estimates is played. 0.8: at ×2 off-break 474/800
  // against 445/800 without it; at ×1 it changed 1 game in 200 (agent/planner/README.md).
  double widen_below = 0.8;
  int wide_max_candidates = 20;
  int wide_max_variants = 96;
  std::vector<double> wide_sides{-0.3, 0.0, 0.3};
  std::vector<double> wide_spins{-0.5, 0.0, 0.5};
  std::vector<double> wide_speeds{0.8, 1.2, 1.8, 2.6, 3.6, 5.0};

  // --- Special situations (§4.4) ---
  int placements = 6;               // ball-in-hand spots whose shots enter the selection
  double keep_shooting_min = 0.55;  // decision turns: keep shooting when the best shot's estimated
                                    // success reaches this, else re-rack
  // 9-ball push-out (spec §10.5). On TT_NINEBALL_FIRST_SHOT the shot is played when the best pot
  // is estimated to keep the turn at least this often; otherwise pushes are searched and one is
  // played when the position it leaves is worth more than the pot (see jpool_player.cpp).
  double push_out_play_min = 0.6;
  // Answering a push-out: keep shooting when the best shot's estimated success reaches this
  // (the same position is the opponent's if handed back: 0.5 is the even split).
  double push_out_keep_min = 0.5;

  // --- 9-ball (issue 16): one ball on at a time leaves time for a wider search, so a 9-ball
  // decision uses these in place of max_candidates, max_variants, samples_total,
  // position_targets and speeds (8-ball play never reads them). ---
  int nine_max_candidates = 20;
  int nine_max_variants = 80;
  int nine_samples_total = 600;
  int nine_position_targets = 3;
  int nine_lookahead_finalists = 0;  // depth 2 under noise in 9-ball (lookahead_finalists)
  std::vector<double> nine_speeds{1.2, 1.8, 2.6, 3.6, 5.0};

  // --- Time (item 4) ---
  double unlimited_shot_seconds = 2.0;  // budget per shot when the game clock is unlimited
  // With a game clock, the cap on one shot's share of it (issue 19: the clock's 600 s over 8
  // balls is ~40 s a shot; the anytime search ends at its sample budget long before, so this
  // only stops a wide ball-in-hand search from being cut at the unlimited budget's 2 s).
  double max_shot_seconds = 30.0;
  double reserve_seconds = 1.0;  // never planned into
  double shots_per_ball = 1.6;   // expected shots per own ball left, for the budget

  bool operator==(const PlannerParams&) const = default;
};

// The parameters a 9-ball decision plans with: `p` with its nine_* fields in force.
PlannerParams nineBallParams(const PlannerParams& p);
// The parameters of a hard position's second search: `p` with its wide_* fields in force.
PlannerParams wideParams(const PlannerParams& p);

// `p` as the planner-level second level plans an outcome (lookahead_plan_samples): fewer
// samples and variants, no depth 2 of its own.
PlannerParams secondLevelParams(const PlannerParams& p);
// Whether `p.breaks` names breaks to play (7 numbers each) rather than the stored ones ([0]).
bool namesBreaks(const PlannerParams& p);

nlohmann::json paramsToJson(const PlannerParams& p);
// Throws std::invalid_argument naming `source` and the offending key.
PlannerParams paramsFromJson(const nlohmann::json& j, const std::string& source = "params");
// Parses a parameter file's content; throws as paramsFromJson, or for text that is not JSON.
PlannerParams paramsFromText(const std::string& text, const std::string& source);
// Reads a JSON file; throws std::invalid_argument naming the file (unreadable, not JSON, bad key).
PlannerParams loadParams(const std::string& path);

}  // namespace ghostball::agent::planner
