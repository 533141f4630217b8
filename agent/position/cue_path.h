// The cue ball's path in a simulated shot as a polyline (for crossing zones, thesis §2.3.3:
// "JPool simply simulates a shot using very strong shot parameters to determine the cue ball's
// potential path", §2.2.1). Between two events a ball follows one analytic motion (spec §4), so
// the curve of a sliding ball is sampled by advancing its state from the last event.
#pragma once

#include <vector>

#include "physics/events.h"
#include "physics/vec.h"

namespace ghostball::agent::position {

using physics::Vec2;

struct CuePath {
  std::vector<Vec2> points;  // m, from the cue ball's start to where it stopped or dropped
  int first_contact = -1;    // the point where it first struck a ball, or −1
  bool pocketed = false;
};

// Samples the cue ball's positions from the event log of one shot (its CUE_STRIKE first),
// at most `max_step` (m) apart along each stretch between its events. Reuses `out`'s storage.
void cuePathFromLog(const physics::EventLog& log, CuePath& out, double max_step = 0.01);

// The points of `path` from its first ball contact on: where the cue ball can come to rest
// after the strike. Empty when it never struck a ball. (A copy, for tools; a hot loop passes
// std::span(path.points).subspan(first_contact) to CrossingZones::compute instead.)
std::vector<Vec2> afterFirstContact(const CuePath& path);

}  // namespace ghostball::agent::position
