// Aiming (issue 8 item 2, thesis §3.3): a candidate of the step tree (a φ from geometry) becomes
// shot variants with all five parameters.
//
// Per candidate and per (a, b, V0) of the parameter grid (§3.3.2's "characteristic
// combinations"): the naive shot at the geometric φ is simulated without noise; when it does not
// pocket legally it is repaired (§3.3.1). Our repair is a search on the simulator rather than the
// thesis's analytic rotation of velocities up the step tree: φ is scanned outwards from the naive
// aim in steps until a φ pockets legally. Either way the edges of the φ window that pockets are
// then found by walking out from it, and the variant is aimed at the window's centre, which is the
// direction most tolerant of φ noise. V0 comes from the grid (a small forward search);
// agent/inverse/ (speed to reach a distance) is the hook to replace it, as are the crossing
// zones of agent/position/ for stopping the cue ball in a shape zone (listing 3.1): neither
// exists here yet.
#pragma once

#include <cstdint>
#include <optional>

#include "agent/planner/params.h"
#include "agent/planner/rating.h"
#include "agent/shots/step_tree.h"
#include "rules/game_state.h"

namespace ghostball::agent::planner {

// One fully specified shot the selection can sample.
struct Variant {
  rules::GameShot shot;  // parameters, cue placement and call
  int placement = 0;     // index of the placed state it is played from
  int candidate = -1;    // step-tree shot index within its placement; −1 for a safety
  bool safety = false;
  bool position = false;    // its V0 stops the cue ball in a crossing zone (position_speed.h)
  bool naive_ok = false;    // the geometric φ pocketed without repair
  double window_deg = 0.0;  // width of the φ window that pockets (noiseless)
  double prior = 0.0;       // the noiseless outcome's value, shrunk for narrow windows
  physics::Vec2 cue_rest;   // m, where the noiseless shot leaves the cue ball (it pots: in play)
};

struct AimInput {
  const rules::GameState* placed = nullptr;  // cue placed, as prepareShot leaves it
  int placement = 0;
  const Evaluator* evaluator = nullptr;
  double sigma_phi_deg = 0.0;  // the noise model's φ deviation, for the prior
};

// The step-tree options the planner's candidates come from on `state`: the shooter's legal balls
// are struck first; 8-ball pots only those, 9-ball any ball (spec §10.5).
shots::ShotOptions candidateOptions(const PlannerParams& params, const rules::GameState& state);

// The lowest cue elevation from `theta_min` (degrees) in 5° steps that passes the
// preconditions on `table`; nullopt if none up to 70° does.
std::optional<physics::ShotParams> legalParams(const physics::TableState& table,
                                               physics::ShotParams p, double theta_min);

// Aims `candidate` at side offset a (mm), spin b (mm) and speed v (m/s). nullopt when no φ
// within params.repair_span_deg of the geometric aim pockets legally.
std::optional<Variant> aimCandidate(const AimInput& in, const shots::Shot& candidate,
                                    int candidate_index, double a_mm, double b_mm, double v,
                                    Scratch& scratch);

}  // namespace ghostball::agent::planner
