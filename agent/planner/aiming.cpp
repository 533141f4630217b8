#include "agent/planner/aiming.h"

#include <cmath>

#include "physics/preconditions.h"

namespace ghostball::agent::planner {
namespace {

double wrapDegrees(double d) {
  d = std::fmod(d, 360.0);
  if (d < 0.0) d += 360.0;
  return d;
}

// The prior's window width, in units of the φ noise, beyond which it no longer helps (±3σ).
constexpr double kWindowSigmas = 6.0;

}  // namespace

shots::ShotOptions candidateOptions(const PlannerParams& params, const rules::GameState& state) {
  const std::uint32_t targets = targetMask(state);
  shots::ShotOptions options;
  options.depth = params.max_object_balls;
  options.direct = !params.allow_rails;
  options.pocketable =
      state.game_type == rules::GameType::kEightBall ? targets : objectBallMask(state.table);
  options.first_hit = targets;
  options.min_margin_deg = params.min_margin_deg;
  return options;
}

std::optional<physics::ShotParams> legalParams(const physics::TableState& table,
                                               physics::ShotParams p, double theta_min) {
  for (double theta = theta_min; theta <= 70.0; theta += 5.0) {
    p.theta = theta;
    if (physics::checkShotPreconditions(table, p) == 0) return p;
  }
  return std::nullopt;
}

std::optional<Variant> aimCandidate(const AimInput& in, const shots::Shot& candidate,
                                    int candidate_index, double a_mm, double b_mm, double v,
                                    Scratch& scratch) {
  const PlannerParams& P = in.evaluator->params();
  const physics::Ball* cue = in.placed->table.find(physics::kCueBall);
  if (cue == nullptr) return std::nullopt;
  rules::GameShot shot;
  shot.cue_x = cue->pos.x;
  shot.cue_y = cue->pos.y;
  shot.ball = candidate.ball;
  shot.pocket = candidate.pocket;
  const auto base =
      legalParams(in.placed->table, {a_mm, b_mm, 0.0, candidate.phi_deg, v}, P.theta_deg);
  if (!base) return std::nullopt;

  const auto pots = [&](double offset, Outcome* out = nullptr) {
    physics::ShotParams p = *base;
    p.phi = wrapDegrees(candidate.phi_deg + offset);
    const Outcome o = in.evaluator->simulate(*in.placed, shot, p, scratch);
    if (out) *out = o;
    return o.kept;
  };

  const double step = P.repair_step_deg;
  const int reach = static_cast<int>(std::floor(P.repair_span_deg / step + 1e-9));
  Variant var;
  var.placement = in.placement;
  var.candidate = candidate_index;
  var.naive_ok = pots(0.0);
  double found = 0.0;
  bool any = var.naive_ok;
  for (int k = 1; !any && k <= reach; ++k) {
    for (const double s : {+1.0, -1.0}) {
      if (pots(s * k * step)) {
        found = s * k * step;
        any = true;
        break;
      }
    }
  }
  if (!any) return std::nullopt;
  // The window's edges: walk out from `found` in half steps (bounded by the span around it).
  const double fine = 0.5 * step;
  const int walk = 2 * reach + 2;
  double lo = found, hi = found;
  for (int k = 1; k <= walk && pots(found - k * fine); ++k) lo = found - k * fine;
  for (int k = 1; k <= walk && pots(found + k * fine); ++k) hi = found + k * fine;
  double centre = 0.5 * (lo + hi);
  Outcome at;
  if (!pots(centre, &at)) pots(centre = found, &at);  // a window with a hole: keep the found φ
  var.window_deg = hi - lo + fine;
  shot.params = *base;
  shot.params.phi = wrapDegrees(candidate.phi_deg + centre);
  var.shot = shot;
  const double spread = in.sigma_phi_deg > 0.0 ? kWindowSigmas * in.sigma_phi_deg : 0.0;
  const double shrink = spread > 0.0 ? std::min(1.0, var.window_deg / spread) : 1.0;
  var.prior = at.value * shrink;
  var.cue_rest = at.cue_rest;
  return var;
}

}  // namespace ghostball::agent::planner
