// What happened during a shot: the event log (optional) and the always-kept summary.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "physics/ball.h"
#include "physics/table.h"

namespace ghostball::physics {

// Event::Type, with FastFiz's integer values.
enum class EventType : std::uint8_t {
  kNoEvent = 0,
  kStateChange = 1,
  kBallCollision = 2,
  kRailCollision = 3,
  kPocketed = 4,
  kCueStrike = 5,
  kMiscue = 6,  // never produced
  kUnknown = 7,
};

std::string_view eventTypeName(EventType t);  // "BALL_COLLISION", ...

struct Event {
  double time = 0.0;  // s since the strike
  EventType type = EventType::kNoEvent;
  BallId ball1 = kUnknownBall;
  BallId ball2 = kUnknownBall;       // set for kBallCollision only
  Rail rail = Rail::kUnknown;        // set for kRailCollision only
  Pocket pocket = Pocket::kUnknown;  // set for kPocketed only
  Ball ball1_after;                  // ball1 just after the event was applied
  Ball ball2_after;                  // ball2 likewise (collisions only)
};

using EventLog = std::vector<Event>;

struct PocketedBall {
  BallId ball = kUnknownBall;
  Pocket pocket = Pocket::kUnknown;
};

// Everything the rules and the planner ask of a shot, gathered while it runs.
struct ShotSummary {
  std::array<PocketedBall, 16> pocketed{};  // in the order they dropped
  int num_pocketed = 0;
  BallId first_collision_ball1 = kUnknownBall;  // first BALL_COLLISION's balls, or unknown
  BallId first_collision_ball2 = kUnknownBall;
  int rail_contacts = 0;                      // every RAIL_COLLISION, any ball
  int rail_contacts_after_first_contact = 0;  // any ball, after the first ball collision
  bool scratch = false;                       // cue ball pocketed
  // Largest ball1 y among the events after the strike up to and including the first ball
  // collision (FastFiz's behind-the-line test, spec §10.4); -1 if there were none.
  double max_ball1_y_to_first_contact = -1.0;
  // Smallest ball1 y over the same events (the BCA head-string test: did the cue ball cross
  // y = 1.677 towards the foot before its first contact); +inf if there were none.
  double min_ball1_y_to_first_contact = std::numeric_limits<double>::infinity();
  int object_rail_contacts = 0;  // RAIL_COLLISION events of object balls (9-ball break)
  std::uint16_t rail_balls = 0;  // bit k: ball id k hit a cushion at least once (BCA break)
  int num_events = 0;            // including the CUE_STRIKE
  double duration = 0.0;         // s, time of the last event

  // FastFiz's getFirstBallHit: ball2 of the first ball collision, or UNKNOWN_ID.
  BallId firstBallHit() const { return first_collision_ball2; }
  bool wasPocketed(BallId id) const;
  // Number of distinct object balls (ids 1..15) that touched a cushion.
  int objectBallsOnRails() const;

  // Folds one handled event (the CUE_STRIKE included) into the summary, as the simulator
  // does after each event. Also lets callers summarise an event list from elsewhere.
  void add(const Event& e);
};

}  // namespace ghostball::physics
