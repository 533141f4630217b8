#include "agent/planner/safety.h"

#include <algorithm>
#include <cmath>

#include "physics/constants.h"

namespace ghostball::agent::planner {
namespace {

// Where the cue ball's centre meets the target at contact, as a fraction of 2R off the line of
// centres: 0 full, ±0.5 half ball, ±0.85 thin.
constexpr double kOffsets[] = {0.0, 0.5, -0.5, 0.85, -0.85};
constexpr double kSpeeds[] = {0.9, 1.6, 2.6};  // m/s: soft, medium, firm
constexpr double kSweepStepDeg = 2.0;          // the all-round sweep's φ step
constexpr double kSweepSpeeds[] = {1.5, 3.0};  // m/s: a kick needs more pace
constexpr double kPotSweepStepDeg = 0.5;       // finer: a pot's window is narrower

}  // namespace

std::vector<Variant> safetyVariants(const AimInput& in, std::uint32_t targets, int max,
                                    Scratch& scratch) {
  std::vector<Variant> out;
  if (max <= 0) return out;
  const physics::Ball* cue = in.placed->table.find(physics::kCueBall);
  if (cue == nullptr) return out;
  const PlannerParams& P = in.evaluator->params();
  // A safety calls nothing; it is kept when its noiseless outcome is no foul and no loss.
  const auto trySafety = [&](double phi, double v) {
    rules::GameShot shot;
    shot.cue_x = cue->pos.x;
    shot.cue_y = cue->pos.y;
    shot.ball = physics::kUnknownBall;
    shot.pocket = physics::Pocket::kUnknown;
    double wrapped = std::fmod(phi, 360.0);
    if (wrapped < 0.0) wrapped += 360.0;
    const auto p = legalParams(in.placed->table, {0.0, 0.0, 0.0, wrapped, v}, P.theta_deg);
    if (!p) return;
    shot.params = *p;
    const Outcome o = in.evaluator->simulate(*in.placed, shot, *p, scratch);
    if (o.foul || o.lost || o.impossible) return;
    Variant var;
    var.shot = shot;
    var.placement = in.placement;
    var.safety = true;
    var.prior = o.value;
    out.push_back(var);
  };
  for (const physics::Ball& b : in.placed->table) {
    if (b.id == physics::kCueBall || !physics::isInPlay(b.state)) continue;
    if ((targets & shots::ballBit(b.id)) == 0) continue;
    const physics::Vec2 d = b.pos - cue->pos;
    const double dist = norm(d);
    if (dist < 2.0 * physics::kBallRadius) continue;
    const double centre = std::atan2(d.y, d.x);
    for (const double f : kOffsets) {
      const double s = std::clamp(2.0 * physics::kBallRadius * f / dist, -1.0, 1.0);
      const double phi = physics::radiansToDegrees(centre + std::asin(s));
      for (const double v : kSpeeds) trySafety(phi, v);
    }
  }
  // Too few direct contacts (the targets hidden or the cue ball on a cushion): sweep φ all
  // round, so kicks off the cushions that reach a target first are found by the simulator.
  if (static_cast<int>(out.size()) < max / 2) {
    for (double phi = 0.0; phi < 360.0; phi += kSweepStepDeg) {
      for (const double v : kSweepSpeeds) trySafety(phi, v);
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Variant& a, const Variant& b) { return a.prior > b.prior; });
  if (static_cast<int>(out.size()) > max) out.resize(static_cast<std::size_t>(max));
  return out;
}

std::vector<Variant> sweepPots(const AimInput& in, std::uint32_t targets, int max,
                               Scratch& scratch) {
  std::vector<Variant> out;
  const physics::Ball* cue = in.placed->table.find(physics::kCueBall);
  if (cue == nullptr || max <= 0) return out;
  const PlannerParams& P = in.evaluator->params();
  for (double phi = 0.0; phi < 360.0; phi += kPotSweepStepDeg) {
    for (const double v : kSweepSpeeds) {
      rules::GameShot shot;
      shot.cue_x = cue->pos.x;
      shot.cue_y = cue->pos.y;
      shot.ball = physics::kUnknownBall;
      shot.pocket = physics::Pocket::kUnknown;
      const auto p = legalParams(in.placed->table, {0.0, 0.0, 0.0, phi, v}, P.theta_deg);
      if (!p) continue;
      const Outcome o = in.evaluator->simulate(*in.placed, shot, *p, scratch);
      if (o.foul || o.lost || o.impossible || o.first_pocketed == physics::kUnknownBall) continue;
      if ((targets & shots::ballBit(o.first_pocketed)) == 0) continue;
      shots::Shot c;
      c.ball = o.first_pocketed;
      c.pocket = o.first_pocket;
      c.phi_deg = phi;
      if (auto var = aimCandidate(in, c, -1, 0.0, 0.0, v, scratch)) out.push_back(*var);
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Variant& a, const Variant& b) { return a.prior > b.prior; });
  if (static_cast<int>(out.size()) > max) out.resize(static_cast<std::size_t>(max));
  return out;
}

}  // namespace ghostball::agent::planner
