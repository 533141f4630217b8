// Ball–rail inverse (thesis §3.2.3) on FastFiz's cushion law (spec §7.2): the rail scales the
// velocity component across it by −0.6, the one along it by 0.9, and the spin by 0.1, so the
// motion before the bounce is the motion after it with those factors divided out (eqs.
// 3.52–3.53). Exact and allocation-free.
#pragma once

#include <optional>

#include "agent/inverse/motion_inverse.h"
#include "physics/table.h"

namespace ghostball::agent::inverse {

// The motion just before hitting `rail` that leaves it with `after`. nullopt for an unknown
// rail, or if `after` does not move away from the cushion (a bounce always reverses the
// normal component).
std::optional<BallMotion> beforeRail(const BallMotion& after, physics::Rail rail);

// The forward law, for checks: physics::resolveRailCollision on the velocities only.
BallMotion afterRail(const BallMotion& before, physics::Rail rail);

}  // namespace ghostball::agent::inverse
