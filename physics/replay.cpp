#include "physics/replay.h"

#include <algorithm>

#include "physics/motion.h"

namespace ghostball::physics {

BallTimeline::BallTimeline(const TableState& start) : count_(start.count) {
  for (int i = 0; i < count_; ++i) ball_[i] = start.balls[i];
}

void BallTimeline::apply(const TableState& start, const Event& e) {
  set(start.indexOf(e.ball1), e.ball1_after, e.time);
  if (e.type == EventType::kBallCollision) set(start.indexOf(e.ball2), e.ball2_after, e.time);
}

void BallTimeline::set(int index, const Ball& b, double time) {
  if (index < 0 || index >= count_) return;
  ball_[index] = b;
  t_[index] = time;
}

Ball BallTimeline::at(int index, double t_s) const {
  Ball b = ball_[index];
  // A false return is a ball FastFiz could not move (zero velocity while "moving"); it stays.
  (void)advance(b, std::max(0.0, t_s - t_[index]));
  return b;
}

TableState positionsAt(const TableState& start, const EventLog& events, double t_s) {
  t_s = std::max(0.0, t_s);
  BallTimeline timeline(start);
  for (const Event& e : events) {
    if (e.time > t_s) break;
    timeline.apply(start, e);
  }
  TableState out = start;
  for (int i = 0; i < out.count; ++i) out.balls[i] = timeline.at(i, t_s);
  return out;
}

}  // namespace ghostball::physics
