#include "physics/rack.h"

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

}  // namespace ghostball::physics
