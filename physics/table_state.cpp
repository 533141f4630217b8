#include "physics/table_state.h"

namespace ghostball::physics {

int TableState::indexOf(BallId id) const {
  for (int i = 0; i < count; ++i) {
    if (balls[i].id == id) return i;
  }
  return -1;
}

const Ball* TableState::find(BallId id) const {
  const int i = indexOf(id);
  return i < 0 ? nullptr : &balls[i];
}

Ball* TableState::find(BallId id) {
  const int i = indexOf(id);
  return i < 0 ? nullptr : &balls[i];
}

bool TableState::setBall(BallId id, BallState state, Vec2 pos) {
  Ball* b = find(id);
  if (!b) {
    if (count >= kMaxBalls) return false;
    b = &balls[count++];
    *b = Ball{};
    b->id = id;
  }
  b->state = state;
  b->pos = pos;
  return true;
}

bool TableState::operator==(const TableState& o) const {
  if (count != o.count) return false;
  for (int i = 0; i < count; ++i) {
    if (!(balls[i] == o.balls[i])) return false;
  }
  return true;
}

}  // namespace ghostball::physics
