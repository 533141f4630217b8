// Speeds for position play (issue 8 item 2, thesis §3.3.3 and listing 3.1): stop the cue ball in
// a crossing zone of its path.
//
// As JPool does (§2.2.1), the cue ball's potential path is that of a strong version of the aimed
// shot (`position_probe_speed`); where it crosses the shape zones of the balls left for the
// shooter (agent/position/crossing_zones.h) are the places worth stopping in. For the best
// `position_targets` crossing zones, V0 is found that halts the cue ball at the zone's centre
// along the path. Listing 3.1 gets V0 by chaining the inverses backwards (halting point → the
// velocity after the last contact → before it → the strike); we solve the same equation on the
// forward simulator instead, with §3.2's scaling law as the Newton step: for fixed (a, b, θ)
// every distance the cue ball travels scales as V0² (shot_inverse.h, speedToHaltAt), so
// V0 ← V0·√(s*/s) converges in a few simulations, and it stays exact with cushions, throw and
// second contacts where the backward chain would need one inverse per event. The shot is then
// re-aimed at that speed (aiming.h) and kept when its noiseless cue ball rests in the zone.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "agent/planner/aiming.h"
#include "agent/position/shape_zones.h"

namespace ghostball::agent::planner {

struct PositionInput {
  AimInput aim;
  const position::ShapeZones* zones = nullptr;  // of placed->table, for the shooter's next balls
  // Zones of these balls never count (8-ball: the 8 while the shooter has group balls left).
  std::uint32_t exclude = 0;
};

struct PositionVariants {
  std::array<std::optional<Variant>, kMaxPositionTargets> variants;
  int zones_found = 0;  // crossing zones on the strong path (for the plan's statistics)
};

// Position variants of `candidate` at side a and spin b (mm): one per crossing zone reached.
PositionVariants positionVariants(const PositionInput& in, const shots::Shot& candidate,
                                  int candidate_index, double a_mm, double b_mm, Scratch& scratch);

}  // namespace ghostball::agent::planner
