// The simulator's shortcuts (pair horizons, path boxes, the Bernstein root scan with lazy GSL
// roots, near-pair overlap fixing) must not change a single bit of any shot compared with
// predicting every pair with GSL and running full overlap passes, as FastFiz does.
#include <catch2/catch.hpp>

#include "physics/constants.h"
#include "physics/rack.h"
#include "physics/rng.h"
#include "physics/simulator.h"

namespace {

using namespace ghostball::physics;

double uniform(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * rng.uniform();
}

// Equality of doubles as ==, which is bit equality here (no NaN, and -0 never arises
// differently on the two paths because both run the same arithmetic).
void requireSameShot(const TableState& fast, const TableState& slow, const EventLog& fast_log,
                     const EventLog& slow_log) {
  REQUIRE(fast_log.size() == slow_log.size());
  for (std::size_t k = 0; k < fast_log.size(); ++k) {
    INFO("event " << k);
    REQUIRE(fast_log[k].time == slow_log[k].time);
    REQUIRE(fast_log[k].type == slow_log[k].type);
    REQUIRE(fast_log[k].ball1 == slow_log[k].ball1);
    REQUIRE(fast_log[k].ball2 == slow_log[k].ball2);
    REQUIRE(fast_log[k].ball1_after == slow_log[k].ball1_after);
    REQUIRE(fast_log[k].ball2_after == slow_log[k].ball2_after);
  }
  REQUIRE(fast.count == slow.count);
  for (int k = 0; k < fast.count; ++k) REQUIRE(fast.balls[k] == slow.balls[k]);
}

void compareOn(const TableState& start, const ShotParams& shot) {
  Simulator fast;
  Simulator slow(/*exhaustive=*/true);
  TableState a = start, b = start;
  EventLog log_a, log_b;
  const ShotOutcome out_a = fast.simulate(a, shot, &log_a);
  const ShotOutcome out_b = slow.simulate(b, shot, &log_b);
  REQUIRE(out_a.error == out_b.error);
  requireSameShot(a, b, log_a, log_b);
}

}  // namespace

TEST_CASE("fast prediction is bit-identical to exhaustive prediction on breaks", "[simulator]") {
  Rng rng(424242);
  for (int n = 0; n < 150; ++n) {
    const TableState rack = rackEightBall(rng);
    const ShotParams shot{uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, 5, 15),
                          uniform(rng, 266, 274), uniform(rng, 3, 10)};
    INFO("break " << n);
    compareOn(rack, shot);
  }
}

TEST_CASE("fast prediction is bit-identical to exhaustive prediction on open tables",
          "[simulator]") {
  Rng rng(99);
  constexpr double R = kBallRadius;
  for (int n = 0; n < 300; ++n) {
    TableState state;
    const int balls = 2 + static_cast<int>(rng.uniform() * 14);  // 2..15 object balls
    for (BallId id = 0; id <= balls; ++id) {
      for (int attempt = 0; attempt < 100; ++attempt) {
        const Vec2 p{uniform(rng, R, kTableWidth - R), uniform(rng, R, kTableLength - R)};
        bool free = true;
        for (const Ball& b : state) free = free && norm(b.pos - p) > 2 * R + 1e-6;
        if (!free) continue;
        state.setBall(id, BallState::kStationary, p);
        break;
      }
    }
    const ShotParams shot{uniform(rng, -8, 8), uniform(rng, -8, 8), uniform(rng, 0, 40),
                          uniform(rng, 0, 360), uniform(rng, 0.2, 8)};
    INFO("table " << n);
    compareOn(state, shot);
  }
}
