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
  // Simulates `shot` on `state` in place (no noise). On error the state is left as FastFiz
  // leaves it (possibly partly simulated): callers that must roll back keep a copy.
  // Appends every handled event to `log` when it is given.
  ShotOutcome simulate(TableState& state, const ShotParams& shot, EventLog* log = nullptr);

  // FastFiz's getFirstBallHit: runs the shot up to its first ball collision (not applied)
  // and returns that collision's ball2, or kUnknownBall. `state` is not modified.
  BallId firstBallHit(const TableState& state, const ShotParams& shot);

 private:
  struct Pending {
    double time;          // s, absolute
    std::uint32_t seq;    // insertion order: earlier wins a time tie (§6.2)
    EventType type;
    std::int8_t i;        // vector index of ball1
    std::int8_t j;        // vector index of ball2 (collisions) or -1
    std::uint8_t where;   // Rail or Pocket value
  };
  // Per ball: one transition and the earliest boundary; per unordered pair: one collision.
  static constexpr int kQueueCapacity = 2 * kMaxBalls + kMaxBalls * (kMaxBalls - 1) / 2;

  ShotOutcome run(TableState& state, const ShotParams& shot, EventLog* log, bool stop_at_contact);
  void push(double time, EventType type, int i, int j, std::uint8_t where);
  Pending popEarliest();
  void removeInvolving(int ball);
  [[nodiscard]] bool fixOverlap(TableState& state) const;
  void predictAfter(const TableState& state, int b1, int b2);
  void predictPair(const TableState& state, int i, int j, int b1, int b2);
  void predictBoundary(const TableState& state, int b);

  std::array<Pending, kQueueCapacity> queue_{};
  int queue_size_ = 0;
  std::uint32_t next_seq_ = 0;
  double now_ = 0.0;
};

// Convenience wrappers around a stack-allocated Simulator.
ShotOutcome simulateShot(TableState& state, const ShotParams& shot, EventLog* log = nullptr);

}  // namespace ghostball::physics
