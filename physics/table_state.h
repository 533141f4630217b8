// The balls on the table as one flat value, in FastFiz's vector order (the order matters:
// it decides event ties and overlap repair, spec §6).
#pragma once

#include <array>
#include <cstddef>

#include "physics/ball.h"

namespace ghostball::physics {

inline constexpr int kMaxBalls = 16;

struct TableState {
  std::array<Ball, kMaxBalls> balls{};
  int count = 0;

  Ball* begin() { return balls.data(); }
  Ball* end() { return balls.data() + count; }
  const Ball* begin() const { return balls.data(); }
  const Ball* end() const { return balls.data() + count; }

  // Index of the first ball with this id, or -1 (FastFiz looks up the first duplicate).
  int indexOf(BallId id) const;
  const Ball* find(BallId id) const;
  Ball* find(BallId id);

  // FastFiz's setBall: change the entry with that id in place (keeping v and ω) or append one.
  // Returns false when the table is full.
  bool setBall(BallId id, BallState state, Vec2 pos);

  bool operator==(const TableState& o) const;
};

}  // namespace ghostball::physics
