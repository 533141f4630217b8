#include "physics/rack.h"

#include <algorithm>
#include <cmath>

#include "physics/constants.h"
#include "physics/preconditions.h"

namespace ghostball::physics {

TableState idealEightBallRack() {
  // (ball, row, x offset in units of dx), spec §9.
  struct Slot {
    BallId id;
    int row;
    int column;
  };
  static constexpr Slot kSlots[] = {{1, 0, 0},   {2, 1, -1},  {3, 1, 1},   {4, 2, -2},
                                    {5, 2, 0},   {6, 2, 2},   {7, 3, -3},  {8, 3, -1},
                                    {9, 3, 1},   {10, 3, 3},  {11, 4, -4}, {12, 4, -2},
                                    {13, 4, 0},  {14, 4, 2},  {15, 4, 4}};
  const double dx = kBallRadius * kRackSpacingFactor;
  const double dy = std::sqrt(3.0) * kBallRadius * kRackSpacingFactor;
  TableState state;
  state.setBall(kCueBall, BallState::kStationary, {0.5 * kTableWidth, kHeadStringY});
  for (const Slot& s : kSlots) {
    state.setBall(s.id, BallState::kStationary,
                  {kFootSpotX + s.column * dx, kFootSpotY - s.row * dy});
  }
  return state;
}

Vec2 ditherPosition(Vec2 p, Rng& rng) {
  const double dx = rng.gaussian(kRackDitherSigma);
  const double dy = rng.gaussian(kRackDitherSigma);
  return {p.x + dx, p.y + dy};
}

TableState rackEightBall(Rng& rng) {
  const TableState ideal = idealEightBallRack();
  TableState state = ideal;
  for (int attempt = 0; attempt < kMaxRackAttempts; ++attempt) {
    for (int i = 0; i < ideal.count; ++i) state.balls[i].pos = ditherPosition(ideal.balls[i].pos, rng);
    if (checkBallPlacement(state) == 0) return state;
  }
  return ideal;
}

TableState idealNineBallRack() {
  struct Slot {
    BallId id;
    int row;
    int column;
  };
  // Vector order 1, 2, 3, 4, 9, 5, 6, 7, 8 after the cue (spec §9).
  static constexpr Slot kSlots[] = {{1, 0, 0},  {2, 1, -1}, {3, 1, 1}, {4, 2, -2}, {9, 2, 0},
                                    {5, 2, 2},  {6, 3, 1},  {7, 3, -1}, {8, 4, 0}};
  const double dx = kBallRadius * kRackSpacingFactor;
  const double dy = std::sqrt(3.0) * kBallRadius * kRackSpacingFactor;
  TableState state;
  state.setBall(kCueBall, BallState::kStationary, {0.5 * kTableWidth, kHeadStringY});
  // FastFiz's vector order puts 7 before 6 although 6 sits at +1 and 7 at -1 in row 3.
  static constexpr BallId kOrder[] = {1, 2, 3, 4, 9, 5, 6, 7, 8};
  for (BallId id : kOrder) {
    for (const Slot& s : kSlots) {
      if (s.id != id) continue;
      state.setBall(s.id, BallState::kStationary,
                    {kFootSpotX + s.column * dx, kFootSpotY - s.row * dy});
    }
  }
  return state;
}

TableState rackNineBall(Rng& rng) {
  const TableState ideal = idealNineBallRack();
  TableState state = ideal;
  for (int attempt = 0; attempt < kMaxRackAttempts; ++attempt) {
    for (int i = 0; i < ideal.count; ++i) state.balls[i].pos = ditherPosition(ideal.balls[i].pos, rng);
    if (checkBallPlacement(state) == 0) return state;
  }
  return ideal;
}

namespace {

// Index of the first in-play ball other than `self` that overlaps it, or -1.
int firstOverlap(const TableState& state, int self) {
  constexpr double R = kBallRadius;
  const Vec2 p = state.balls[self].pos;
  for (int k = 0; k < state.count; ++k) {
    if (k == self || !isInPlay(state.balls[k].state)) continue;
    if (4.0 * R * R - normSquared(state.balls[k].pos - p) > kEpsilon) return k;
  }
  return -1;
}

}  // namespace

SpotError spotBall(TableState& state, BallId id, Rng* rng) {
  constexpr double R = kBallRadius;
  int self = state.indexOf(id);
  if (self < 0) {
    if (!state.setBall(id, BallState::kStationary, {kFootSpotX, kFootSpotY})) {
      return SpotError::kCouldNotSpot;
    }
    self = state.indexOf(id);
  }
  Ball& ball = state.balls[self];
  ball.state = BallState::kStationary;
  ball.vel = {};
  ball.spin = {};
  const Vec2 spot{kFootSpotX, kFootSpotY};
  ball.pos = rng ? ditherPosition(spot, *rng) : spot;
  for (int tries = 0; tries < 100; ++tries) {
    const int k = firstOverlap(state, self);
    if (k < 0) return SpotError::kNone;
    const Vec2 other = state.balls[k].pos;
    const double off = other.x - 0.5 * kTableWidth;
    const double along = std::sqrt(std::max(0.0, 4.0 * R * R - off * off));
    Vec2 p{0.5 * kTableWidth, other.y - along};
    if (rng) {
      const double dx = rng->gaussian(kRackDitherSigma);
      const double dy = rng->gaussian(kRackDitherSigma);
      p.x += dx;
      p.y -= std::fabs(dy);
    }
    ball.pos = p;
    if (p.y < R) return SpotError::kOutOfBounds;
  }
  return firstOverlap(state, self) < 0 ? SpotError::kNone : SpotError::kCouldNotSpot;
}

}  // namespace ghostball::physics
