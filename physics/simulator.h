// The event-based shot simulator (spec §6): one call runs a whole shot on a table-state value.
//
// Made for the planner's hot loop: a Simulator owns fixed-size scratch space, so simulating a
// shot allocates nothing unless an event log is requested. Keep one Simulator per thread.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "physics/events.h"
#include "physics/shot_params.h"
#include "physics/table_state.h"

namespace ghostball::physics {

// How a shot ended. Maps to FastFiz's exceptions (spec §8).
enum class ShotError : std::uint8_t {
  kNone = 0,
  kInvalidCueParams,  // BadShotException(INVALID_CUE_PARAMS): preconditions failed
  kPoolfizError,      // BadShotException(POOLFIZ_ERROR): overlap not repaired, event limit
  kZeroVector,        // the C string "Cannot normalize vector with magnitdue 0"
};

std::string_view shotErrorName(ShotError e);

struct ShotOutcome {
  ShotError error = ShotError::kNone;
  std::uint32_t precondition_bits = 0;  // see preconditions.h
  ShotSummary summary;

  bool ok() const { return error == ShotError::kNone; }
};

class Simulator {
 public:
  Simulator() = default;
  // exhaustive: predict every pair as FastFiz does (GSL for each, no horizon, no path boxes,
  // no lazy roots). Slow; it exists so tests can show the fast path changes no bit.
  explicit Simulator(bool exhaustive) : exhaustive_(exhaustive) {}

  // Simulates `shot` on `state` in place (no noise). On error the state is left as FastFiz
  // leaves it (possibly partly simulated): callers that must roll back keep a copy.
  // Appends every handled event to `log` when it is given.
  ShotOutcome simulate(TableState& state, const ShotParams& shot, EventLog* log = nullptr);

  // FastFiz's getFirstBallHit: runs the shot up to its first ball collision (not applied)
  // and returns that collision's ball2, or kUnknownBall. `state` is not modified.
  BallId firstBallHit(const TableState& state, const ShotParams& shot);

 private:
  struct Pending {
    double time;        // s, absolute
    std::uint32_t seq;  // insertion order: earlier wins a time tie (§6.2)
    EventType type;
    std::int8_t i;       // vector index of ball1
    std::int8_t j;       // vector index of ball2 (collisions) or -1
    std::uint8_t where;  // Rail or Pocket value
    bool exact;          // false: a collision time from the fast scan, not yet GSL's
  };
  // The quartic of a collision queued with an inexact time. At most one collision per
  // ordered pair is queued at a time: its balls' events are removed before re-prediction.
  struct LazyRoot {
    double coeffs[5];
    double base;      // s, the prediction time the root is added to
    double min_root;  // s
  };
  // Per ball: one transition and the earliest boundary; per unordered pair: one collision.
  static constexpr int kQueueCapacity = 2 * kMaxBalls + kMaxBalls * (kMaxBalls - 1) / 2;

  ShotOutcome run(TableState& state, const ShotParams& shot, EventLog* log, bool stop_at_contact);
  void push(double time, EventType type, int i, int j, std::uint8_t where, bool exact = true);
  Pending popEarliest();
  void removeInvolving(int ball);
  // `moved`: bit k set if ball k may have moved since the last call.
  [[nodiscard]] bool fixOverlap(TableState& state, std::uint32_t moved);
  void predictAfter(const TableState& state, int b1, int b2);
  void predictPair(const TableState& state, int i, int j, int b1, int b2);
  struct BoundaryHit {
    double time = 0.0;  // s, absolute
    EventType type = EventType::kNoEvent;
    std::uint8_t where = 0;
  };
  // The ball's first cushion or pocket line; `tau`: seconds to its own next state change
  // (negative: none).
  BoundaryHit nextBoundary(const TableState& state, int b, double tau);
  struct Box {
    double x_min, x_max, y_min, y_max;  // m
  };
  void updateBox(const TableState& state, int b);
  // frictionDirection of ball b, computed once per event (the balls change only between them).
  struct Friction {
    Vec2 direction;
    double mu = 0.0;
    bool defined = false;
  };
  const Friction& friction(const TableState& state, int b);
  // Recomputes ball b's row and column of near_ from the current boxes.
  void updateNear(int count, int b);

  static constexpr double kNoHorizon = 1e300;     // s: a ball with no own event queued
  static constexpr double kHorizonMargin = 1e-9;  // s per s of shot time, and absolute
  // A fast-scan root is within kMaxRootError (1e-9 s) of GSL's; an inexact time is queued
  // kLazyWindow early, far beyond that error, so it is made exact before anything it could
  // precede. Roots closer to "now" than kLazyRootMinimum go straight to GSL: the 1e-8 s rules of
  // §6.3/§6.4 must see GSL's value there; above it a scan root decides them as GSL's would.
  static constexpr double kLazyWindow = 1e-7;       // s
  static constexpr double kLazyRootMinimum = 5e-8;  // s

  std::array<Pending, kQueueCapacity> queue_{};
  int queue_size_ = 0;
  std::uint32_t next_seq_ = 0;
  double now_ = 0.0;
  // Per vector index: the absolute time of the ball's queued transition or boundary event,
  // whichever is first. Used only to skip quartics whose roots could never fire.
  std::array<double, kMaxBalls> horizon_{};
  LazyRoot lazy_roots_[kMaxBalls][kMaxBalls]{};
  // Per vector index: where the ball can be until its horizon (see updateBox).
  std::array<Box, kMaxBalls> boxes_{};
  // Per vector index: bit j set when ball j's box meets this ball's. Two balls can only touch
  // (a collision, or an overlap for fixOverlap) while their boxes meet, so the overlap check and
  // the pair predictions look at these pairs only: O(moved) instead of O(moved × balls).
  std::array<std::uint32_t, kMaxBalls> near_{};
  bool near_complete_ = false;  // every row of near_ is set up, not only moving balls' (fixOverlap)
  int overlap_repairs_ = 0;     // fixOverlap's full passes run so far in this shot
  std::array<Friction, kMaxBalls> friction_{};
  std::array<std::uint64_t, kMaxBalls> friction_stamp_{};
  std::uint64_t stamp_ = 0;  // bumped whenever the balls may have changed
  bool exhaustive_ = false;
};

// Convenience wrappers around a stack-allocated Simulator.
ShotOutcome simulateShot(TableState& state, const ShotParams& shot, EventLog* log = nullptr);

}  // namespace ghostball::physics
