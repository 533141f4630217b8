#include "agent/inverse/rail_inverse.h"

#include "physics/constants.h"

namespace ghostball::agent::inverse {
namespace {

using physics::Rail;

bool acrossIsY(Rail rail) {
  return rail == Rail::kN || rail == Rail::kS;
}

// +1 if moving away from this cushion means a growing coordinate (the S and W cushions).
double awaySign(Rail rail) {
  return rail == Rail::kS || rail == Rail::kSW || rail == Rail::kNW ? 1.0 : -1.0;
}

}  // namespace

BallMotion afterRail(const BallMotion& before, Rail rail) {
  BallMotion out = before;
  if (acrossIsY(rail)) {
    out.vel = {physics::kRailParallelFactor * before.vel.x,
               physics::kRailPerpendicularFactor * before.vel.y};
  } else {
    out.vel = {physics::kRailPerpendicularFactor * before.vel.x,
               physics::kRailParallelFactor * before.vel.y};
  }
  out.spin = before.spin * physics::kRailSpinFactor;
  return out;
}

std::optional<BallMotion> beforeRail(const BallMotion& after, Rail rail) {
  if (rail == Rail::kUnknown) return std::nullopt;
  const double across = acrossIsY(rail) ? after.vel.y : after.vel.x;
  if (!(across * awaySign(rail) > 0.0)) return std::nullopt;
  BallMotion out = after;
  if (acrossIsY(rail)) {
    out.vel = {after.vel.x / physics::kRailParallelFactor,
               after.vel.y / physics::kRailPerpendicularFactor};
  } else {
    out.vel = {after.vel.x / physics::kRailPerpendicularFactor,
               after.vel.y / physics::kRailParallelFactor};
  }
  out.spin = after.spin * (1.0 / physics::kRailSpinFactor);
  return out;
}

}  // namespace ghostball::agent::inverse
