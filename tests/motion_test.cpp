// Classification, transition times and analytic advance of a single ball (spec §3, §4).
#include <catch2/catch.hpp>

#include <cmath>

#include "physics/motion.h"
#include "spec_reference.h"

using namespace ghostball::physics;
using spec::g;
using spec::R;

namespace {

Ball makeBall(BallState state, Vec2 pos, Vec2 vel, Vec3 spin) {
  Ball b;
  b.id = 3;
  b.state = state;
  b.pos = pos;
  b.vel = vel;
  b.spin = spin;
  return b;
}

// Natural roll for velocity v: u = v + R ẑ×ω = 0 ⇔ ω = (−vy/R, vx/R, ωz).
Vec3 naturalRoll(Vec2 v, double wz = 0.0) {
  return {-v.y / R, v.x / R, wz};
}

}  // namespace

TEST_CASE("classify: the 1e-10 speed threshold separates moving from resting", "[motion]") {
  Ball fast = makeBall(BallState::kStationary, {0.5, 0.5}, {1.01e-10, 0.0}, {});
  classify(fast);
  CHECK(fast.state == BallState::kSliding);  // |u| = |v| ≥ 1e-10
  CHECK(fast.vel.x == 1.01e-10);

  Ball slow = makeBall(BallState::kSliding, {0.5, 0.5}, {0.6e-10, 0.6e-10}, {3.0, -2.0, 0.0});
  classify(slow);  // |v| = 0.85e-10 < 1e-10 and ωz = 0
  CHECK(slow.state == BallState::kStationary);
  CHECK(slow.vel == Vec2{});
  CHECK(slow.spin == Vec3{});  // top/back spin lost at once (§3)
}

TEST_CASE("classify: rolling vs sliding at the 1e-10 slip threshold", "[motion]") {
  Ball roll = makeBall(BallState::kSliding, {0.5, 0.5}, {1.0, 0.0},
                       {0.0, (1.0 - 0.5e-10) / R, 0.0});  // |u| = 0.5e-10
  classify(roll);
  CHECK(roll.state == BallState::kRolling);
  CHECK(roll.spin.y == (1.0 - 0.5e-10) / R);  // v and ω untouched

  Ball slide = makeBall(BallState::kRolling, {0.5, 0.5}, {1.0, 0.0},
                        {0.0, (1.0 - 2e-10) / R, 0.0});  // |u| = 2e-10
  classify(slide);
  CHECK(slide.state == BallState::kSliding);

  Ball diagonal =
      makeBall(BallState::kStationary, {0.5, 0.5}, {0.3, -0.4}, naturalRoll({0.3, -0.4}, 7.0));
  classify(diagonal);
  CHECK(diagonal.state == BallState::kRolling);
}

TEST_CASE("classify: spinning keeps tiny v and drops ωx, ωy, ωz threshold 1e-10", "[motion]") {
  Ball spin = makeBall(BallState::kSliding, {0.5, 0.5}, {0.5e-10, 0.0}, {4.0, 5.0, 1.0e-10});
  classify(spin);
  CHECK(spin.state == BallState::kSpinning);
  CHECK(spin.vel.x == 0.5e-10);  // "v is left as it is"
  CHECK(spin.spin.x == 0.0);
  CHECK(spin.spin.y == 0.0);
  CHECK(spin.spin.z == 1.0e-10);

  Ball still = makeBall(BallState::kSpinning, {0.5, 0.5}, {}, {0.0, 0.0, -0.99e-10});
  classify(still);
  CHECK(still.state == BallState::kStationary);
  CHECK(still.spin == Vec3{});
}

TEST_CASE("classify leaves balls that are not in play alone", "[motion]") {
  for (BallState s : {BallState::kNotInPlay, BallState::kPocketedSW, BallState::kPocketedE,
                      BallState::kPocketedSE}) {
    const Ball before = makeBall(s, {0.1, 0.2}, {1.0, 1.0}, {1.0, 2.0, 3.0});
    Ball b = before;
    classify(b);
    CHECK(b == before);
  }
}

TEST_CASE("transition times match the §4 formulas", "[motion]") {
  // Sliding: τ = 2|u| / (7 μs g).
  const Ball slide = makeBall(BallState::kSliding, {0.5, 0.5}, {1.2, -0.5}, {10.0, 20.0, 3.0});
  const double ux = 1.2 - R * 20.0;
  const double uy = -0.5 + R * 10.0;
  CHECK(transitionTime(slide) ==
        Approx(2.0 * std::hypot(ux, uy) / (7.0 * spec::kMuS * g)).epsilon(1e-14));

  // Rolling: τ = |v| / (μr g).
  const Ball roll = makeBall(BallState::kRolling, {0.5, 0.5}, {0.9, 1.2}, naturalRoll({0.9, 1.2}));
  CHECK(transitionTime(roll) == Approx(1.5 / (spec::kMuR * g)).epsilon(1e-14));

  // Spinning: τ = 2 R |ωz| / (5 μsp g).
  const Ball spin = makeBall(BallState::kSpinning, {0.5, 0.5}, {}, {0.0, 0.0, -12.0});
  CHECK(transitionTime(spin) == Approx(2.0 * R * 12.0 / (5.0 * spec::kMuSp * g)).epsilon(1e-14));

  // Resting and out-of-play balls have none.
  for (BallState s : {BallState::kStationary, BallState::kNotInPlay, BallState::kPocketedNW}) {
    CHECK(transitionTime(makeBall(s, {0.5, 0.5}, {}, {})) < 0.0);
  }
}

TEST_CASE("a rolling ball stops at v²/(2 μr g) after its transition time", "[motion]") {
  for (const Vec2 v0 : {Vec2{0.6, 0.8}, Vec2{-1.5, 0.2}, Vec2{0.0, -2.0}, Vec2{0.05, 0.0}}) {
    const Vec2 p0{0.4, 1.1};
    Ball b = makeBall(BallState::kRolling, p0, v0, naturalRoll(v0));
    const double speed = norm(v0);
    const double tau = speed / (spec::kMuR * g);
    REQUIRE(transitionTime(b) == Approx(tau).epsilon(1e-14));
    REQUIRE(advance(b, tau));
    CHECK(b.state == BallState::kStationary);
    CHECK(b.vel == Vec2{});
    CHECK(b.spin == Vec3{});
    const double dist = speed * speed / (2.0 * spec::kMuR * g);
    CHECK(b.pos.x == Approx(p0.x + v0.x / speed * dist).epsilon(0).margin(1e-12));
    CHECK(b.pos.y == Approx(p0.y + v0.y / speed * dist).epsilon(0).margin(1e-12));
  }
}

TEST_CASE("rolling: intermediate state and side spin decay", "[motion]") {
  const Vec2 v0{0.3, -0.4};  // |v0| = 0.5
  const double wz0 = 300.0;
  Ball b = makeBall(BallState::kRolling, {0.5, 1.5}, v0, naturalRoll(v0, wz0));
  const double t = 1.0;
  REQUIRE(advance(b, t));
  const double decel = spec::kMuR * g;
  const double speed = 0.5 - decel * t;
  CHECK(b.vel.x == Approx(0.6 * speed).epsilon(1e-13));
  CHECK(b.vel.y == Approx(-0.8 * speed).epsilon(1e-13));
  CHECK(b.pos.x == Approx(0.5 + 0.6 * (0.5 * t - 0.5 * decel * t * t)).epsilon(1e-13));
  CHECK(b.pos.y == Approx(1.5 - 0.8 * (0.5 * t - 0.5 * decel * t * t)).epsilon(1e-13));
  // ωx, ωy scale with |v|: still natural roll.
  CHECK(b.spin.x == Approx(-b.vel.y / R).epsilon(1e-12));
  CHECK(b.spin.y == Approx(b.vel.x / R).epsilon(1e-12));
  CHECK(b.state == BallState::kRolling);
  // ωz at the full rate 5 μsp g / (2R) = 37.77 rad/s² while rolling.
  const double rate = 5.0 * spec::kMuSp * g / (2.0 * R);
  CHECK(rate == Approx(37.76).epsilon(0).margin(0.01));
  CHECK(b.spin.z == Approx(wz0 - rate * t).epsilon(1e-13));

  // Over the rest of the roll the ball stops translating but keeps spinning about z.
  const double rest = speed / decel;
  REQUIRE(advance(b, rest));
  CHECK(b.state == BallState::kSpinning);
  CHECK(b.spin.z == Approx(wz0 - rate * (t + rest)).epsilon(1e-12));
}

TEST_CASE("a sliding ball reaches the no-slip condition at 2|u|/(7 μs g)", "[motion]") {
  struct Case {
    Vec2 v;
    Vec3 w;
  };
  for (const Case& c : {Case{{3.0, 0.0}, {0.0, -20.0, 0.0}},  // draw
                        Case{{0.0, 1.0}, {-80.0, 0.0, 0.0}},  // overspin (follow)
                        Case{{1.0, 0.5}, {3.0, -4.0, 10.0}},  // curve: u not along v
                        Case{{-0.7, -2.0}, {30.0, 15.0, -50.0}}}) {
    const Vec2 p0{0.3, 0.9};
    Ball b = makeBall(BallState::kSliding, p0, c.v, c.w);
    const Vec2 u0{c.v.x - R * c.w.y, c.v.y + R * c.w.x};
    const double u = norm(u0);
    const Vec2 uhat = u0 / u;
    const double tau = 2.0 * u / (7.0 * spec::kMuS * g);
    REQUIRE(advance(b, tau));
    CHECK(b.state == BallState::kRolling);
    CHECK(norm(slipVelocity(b)) < 1e-10);
    const double dv = spec::kMuS * g * tau;  // = 2|u0|/7
    CHECK(b.vel.x == Approx(c.v.x - dv * uhat.x).epsilon(0).margin(1e-12));
    CHECK(b.vel.y == Approx(c.v.y - dv * uhat.y).epsilon(0).margin(1e-12));
    CHECK(b.pos.x == Approx(p0.x + c.v.x * tau - 0.5 * spec::kMuS * g * tau * tau * uhat.x)
                         .epsilon(0)
                         .margin(1e-12));
    CHECK(b.pos.y == Approx(p0.y + c.v.y * tau - 0.5 * spec::kMuS * g * tau * tau * uhat.y)
                         .epsilon(0)
                         .margin(1e-12));
    // Side spin decays at a quarter of the rolling rate while sliding (9.44 rad/s²).
    const double slide_rate = 0.25 * 5.0 * spec::kMuSp * g / (2.0 * R);
    CHECK(slide_rate == Approx(9.44).epsilon(0).margin(0.01));
    const double wz = c.w.z == 0.0 ? 0.0 : c.w.z - std::copysign(slide_rate * tau, c.w.z);
    CHECK(b.spin.z == Approx(wz).epsilon(0).margin(1e-12));
  }
}

TEST_CASE("a sliding ball half way to its transition is still sliding along û", "[motion]") {
  const Vec2 v0{1.0, 0.5};
  const Vec3 w0{3.0, -4.0, 10.0};
  Ball b = makeBall(BallState::kSliding, {0.3, 0.9}, v0, w0);
  const double tau = transitionTime(b);
  REQUIRE(advance(b, 0.5 * tau));
  CHECK(b.state == BallState::kSliding);
  // u decreases linearly in magnitude along a fixed direction (u(t) = u0 (1 − 7 μs g t / 2|u0|)).
  const Vec2 u0{v0.x - R * w0.y, v0.y + R * w0.x};
  const Vec2 u = slipVelocity(b);
  CHECK(u.x == Approx(0.5 * u0.x).epsilon(0).margin(1e-12));
  CHECK(u.y == Approx(0.5 * u0.y).epsilon(0).margin(1e-12));
}

TEST_CASE("spinning balls only lose ωz, which is clamped at zero", "[motion]") {
  const double rate = 5.0 * spec::kMuSp * g / (2.0 * R);
  Ball b = makeBall(BallState::kSpinning, {0.7, 0.7}, {}, {0.0, 0.0, -20.0});
  REQUIRE(advance(b, 0.25));
  CHECK(b.pos == Vec2{0.7, 0.7});
  CHECK(b.spin.z == Approx(-20.0 + rate * 0.25).epsilon(1e-13));
  CHECK(b.state == BallState::kSpinning);
  REQUIRE(advance(b, 10.0));  // far past the stop: no sign change
  CHECK(b.spin.z == 0.0);
  CHECK(b.state == BallState::kStationary);
}

TEST_CASE("advance never changes a ball that is pocketed, not in play or stationary", "[motion]") {
  for (BallState s : {BallState::kPocketedSW, BallState::kPocketedW, BallState::kPocketedNW,
                      BallState::kPocketedNE, BallState::kPocketedE, BallState::kPocketedSE,
                      BallState::kNotInPlay, BallState::kStationary}) {
    // Deliberately inconsistent v and ω: nothing may move the ball anyway.
    const Ball before = makeBall(s, {0.01, 2.2}, s == BallState::kStationary ? Vec2{} : Vec2{1, 2},
                                 s == BallState::kStationary ? Vec3{} : Vec3{1, 2, 3});
    Ball b = before;
    CHECK(advance(b, 3.0));
    CHECK(b == before);
  }
}

TEST_CASE("advance reports FastFiz's zero-vector failure for a moving state with v = 0",
          "[motion]") {
  Ball rolling = makeBall(BallState::kRolling, {0.5, 0.5}, {}, {});
  CHECK_FALSE(advance(rolling, 0.1));
  Ball sliding = makeBall(BallState::kSliding, {0.5, 0.5}, {}, {1.0, 0.0, 0.0});
  CHECK_FALSE(advance(sliding, 0.1));
}

TEST_CASE("frictionDirection: slip direction and μs while sliding, v and μr while rolling",
          "[motion]") {
  Vec2 d;
  double mu = 0.0;
  const Ball slide = makeBall(BallState::kSliding, {0.5, 0.5}, {1.0, 0.0}, {0.0, 0.0, 5.0});
  REQUIRE(frictionDirection(slide, d, mu));
  CHECK(mu == spec::kMuS);
  CHECK(d.x == Approx(1.0).epsilon(1e-14));
  CHECK(d.y == Approx(0.0).epsilon(0).margin(1e-15));

  const Ball curve = makeBall(BallState::kSliding, {0.5, 0.5}, {1.0, 0.0}, {10.0, 0.0, 0.0});
  REQUIRE(frictionDirection(curve, d, mu));  // u = (1, 10 R)
  CHECK(d.x == Approx(1.0 / std::hypot(1.0, 10.0 * R)).epsilon(1e-14));
  CHECK(d.y == Approx(10.0 * R / std::hypot(1.0, 10.0 * R)).epsilon(1e-14));

  const Ball roll =
      makeBall(BallState::kRolling, {0.5, 0.5}, {0.0, -2.0}, naturalRoll({0.0, -2.0}));
  REQUIRE(frictionDirection(roll, d, mu));
  CHECK(mu == spec::kMuR);
  CHECK(d.y == Approx(-1.0).epsilon(1e-14));

  // A SLIDING ball whose slip is (numerically) zero falls back to v (§6.4).
  const Ball degenerate =
      makeBall(BallState::kSliding, {0.5, 0.5}, {0.0, 1.0}, naturalRoll({0.0, 1.0}));
  REQUIRE(frictionDirection(degenerate, d, mu));
  CHECK(d.y == Approx(1.0).epsilon(1e-14));

  CHECK_FALSE(frictionDirection(makeBall(BallState::kSpinning, {0.5, 0.5}, {}, {0, 0, 1}), d, mu));
  CHECK_FALSE(frictionDirection(makeBall(BallState::kStationary, {0.5, 0.5}, {}, {}), d, mu));
}
