// A simulated shot played back at any time: between events each ball follows the analytic motion
// of spec §4 from its own last event, evaluated with the physics' own code (the viewer's
// motion.js is an independent port, checked against this by the browser test).
#pragma once

#include <array>

#include "physics/events.h"
#include "physics/table_state.h"

namespace ghostball::physics {

// The last known state of each ball (by table index) and when it was known, advanced event by
// event through a shot's log.
class BallTimeline {
 public:
  explicit BallTimeline(const TableState& start);
  void apply(const TableState& start, const Event& e);  // an event of the log, in order
  int count() const { return count_; }
  Ball at(int index, double t_s) const;  // the ball at `t_s`, from its last applied event

 private:
  void set(int index, const Ball& b, double time);
  std::array<Ball, kMaxBalls> ball_{};
  std::array<double, kMaxBalls> t_{};  // s
  int count_ = 0;
};

// Every ball at `t_s` seconds after the strike (clamped to [0, ∞)): each advanced by advance()
// from the last event at or before t_s that involved it (or from `start`).
TableState positionsAt(const TableState& start, const EventLog& events, double t_s);

}  // namespace ghostball::physics
