// The cue strike (spec §5): shot parameters → the cue ball's initial v and ω.
#include <catch2/catch.hpp>

#include <cmath>

#include "physics/cue_strike.h"
#include "physics/motion.h"
#include "spec_reference.h"

using namespace ghostball::physics;

namespace {

Ball restingCue() {
  Ball b;
  b.id = kCueBall;
  b.state = BallState::kStationary;
  b.pos = {0.558, 1.677};
  return b;
}

Ball strike(double a, double b, double theta, double phi, double v) {
  Ball cue = restingCue();
  applyCueStrike(cue, ShotParams{a, b, theta, phi, v});
  return cue;
}

// Compares the implementation against the spec formula evaluated in spec_reference.h.
void checkAgainstFormula(double a, double b, double theta, double phi, double v) {
  INFO("a=" << a << " b=" << b << " theta=" << theta << " phi=" << phi << " V=" << v);
  const Ball cue = strike(a, b, theta, phi, v);
  const spec::Strike s = spec::cueStrike(a, b, theta, phi, v);
  const double vs = std::hypot(s.vx, s.vy);
  const double ws = std::sqrt(s.wx * s.wx + s.wy * s.wy + s.wz * s.wz);
  // Relative to the vector's magnitude: trigonometric rounding (GSL vs libm) is ~1e-16.
  CHECK(cue.vel.x == Approx(s.vx).epsilon(0).margin(1e-12 * vs + 1e-15));
  CHECK(cue.vel.y == Approx(s.vy).epsilon(0).margin(1e-12 * vs + 1e-15));
  CHECK(cue.spin.x == Approx(s.wx).epsilon(0).margin(1e-12 * ws + 1e-15));
  CHECK(cue.spin.y == Approx(s.wy).epsilon(0).margin(1e-12 * ws + 1e-15));
  CHECK(cue.spin.z == Approx(s.wz).epsilon(0).margin(1e-12 * ws + 1e-15));
}

}  // namespace

TEST_CASE("spec §5 worked example: a=b=0, theta=5, phi=270, V=4.5", "[cue_strike]") {
  const Ball cue = strike(0.0, 0.0, 5.0, 270.0, 4.5);
  // The spec quotes F = 1105.32, v = (≈0, −6.75486), ω = (−52.9159, ≈0, 0) to 6 figures.
  const double force = spec::kBallMass * norm(cue.vel) / std::cos(spec::rad(5.0));
  CHECK(force == Approx(1105.32).epsilon(0).margin(0.005));
  CHECK(std::fabs(cue.vel.x) < 1e-12);
  CHECK(cue.vel.y == Approx(-6.75486).epsilon(0).margin(5e-6));
  CHECK(cue.spin.x == Approx(-52.9159).epsilon(0).margin(5e-5));
  CHECK(std::fabs(cue.spin.y) < 1e-9);
  CHECK(cue.spin.z == 0.0);
  CHECK(cue.state == BallState::kSliding);
  // Position is not touched by the strike.
  CHECK(cue.pos == restingCue().pos);
}

TEST_CASE("centre hit with a level cue: v = 2V/(1+m/M), no spin at all", "[cue_strike]") {
  // a = b = 0 and θ = 0 make the offset term of F vanish: F = 2mV/(1+m/M) and every ω term has
  // a factor a', b' or sin θ. (The spec rounds the factor to 1.528667; evaluated from its own
  // constants it is 1.5286723.)
  const double factor = 2.0 / (1.0 + spec::kBallMass / spec::kCueMass);
  CHECK(factor == Approx(1.528667).epsilon(1e-5));
  for (double phi : {0.0, 37.0, 90.0, 200.0, 359.0}) {
    for (double v : {0.1, 1.0, 4.5, 10.0}) {
      const Ball cue = strike(0.0, 0.0, 0.0, phi, v);
      CHECK(norm(cue.vel) == Approx(factor * v).epsilon(1e-13));
      CHECK(cue.vel.x == Approx(factor * v * std::cos(spec::rad(phi))).epsilon(0).margin(1e-12));
      CHECK(cue.vel.y == Approx(factor * v * std::sin(spec::rad(phi))).epsilon(0).margin(1e-12));
      CHECK(cue.spin.x == 0.0);
      CHECK(cue.spin.y == 0.0);
      CHECK(cue.spin.z == 0.0);
      // No spin means the contact point slips at v: SLIDING.
      CHECK(cue.state == BallState::kSliding);
    }
  }
}

TEST_CASE("centre hit with an elevated cue gives pure backspin about the horizontal axis",
          "[cue_strike]") {
  // a = b = 0: ω_ball = (−c F sinθ / I, 0, 0) with c = R, i.e. no side spin and a spin axis
  // perpendicular to the direction of travel, turning the bottom of the ball forward (draw).
  for (double theta : {5.0, 20.0, 45.0}) {
    const double phi = 30.0;
    const Ball cue = strike(0.0, 0.0, theta, phi, 3.0);
    const spec::Strike s = spec::cueStrike(0.0, 0.0, theta, phi, 3.0);
    CHECK(cue.spin.z == 0.0);
    // ω is horizontal and perpendicular to v.
    CHECK(std::fabs(cue.spin.x * cue.vel.x + cue.spin.y * cue.vel.y) < 1e-9 * norm(cue.vel));
    const double w_expected = spec::R * s.force * std::sin(spec::rad(theta)) / spec::kInertia;
    CHECK(std::hypot(cue.spin.x, cue.spin.y) == Approx(w_expected).epsilon(1e-12));
    // Backspin: the contact point slips forward faster than the centre, u·v > |v|².
    const Vec2 u = slipVelocity(cue);
    CHECK(dot(u, cue.vel) > normSquared(cue.vel));
    CHECK(cue.state == BallState::kSliding);
  }
}

TEST_CASE("right english (a > 0) spins the ball counter-clockwise, a and -a mirror",
          "[cue_strike]") {
  for (double theta : {0.0, 10.0}) {
    const Ball right = strike(10.0, 0.0, theta, 120.0, 2.0);
    const Ball left = strike(-10.0, 0.0, theta, 120.0, 2.0);
    CHECK(right.spin.z > 0.0);
    CHECK(left.spin.z < 0.0);
    CHECK(right.spin.z == Approx(-left.spin.z).epsilon(1e-14));
    // F depends on a only through a'², so the speed is the same.
    CHECK(norm(right.vel) == Approx(norm(left.vel)).epsilon(1e-14));
    // ωz = a F cosθ / (1000 I) with a in mm (a' = −a/1000, ωz = −a' F cosθ / I).
    const spec::Strike s = spec::cueStrike(10.0, 0.0, theta, 120.0, 2.0);
    CHECK(right.spin.z ==
          Approx(0.010 * s.force * std::cos(spec::rad(theta)) / spec::kInertia).epsilon(1e-12));
  }
}

TEST_CASE("follow (b > 0) gives forward roll, b = 1000 I/(m R) mm gives exact natural roll",
          "[cue_strike]") {
  const double phi = 250.0;
  const Ball follow = strike(0.0, 8.0, 0.0, phi, 2.0);
  const Ball draw = strike(0.0, -8.0, 0.0, phi, 2.0);
  // Forward roll: ω along ẑ × v̂ (positive), so the contact point slips slower than the centre.
  const Vec2 vhat = follow.vel / norm(follow.vel);
  const Vec2 zxv{-vhat.y, vhat.x};
  CHECK(follow.spin.x * zxv.x + follow.spin.y * zxv.y > 0.0);
  CHECK(draw.spin.x * zxv.x + draw.spin.y * zxv.y < 0.0);
  CHECK(follow.spin.z == 0.0);

  // With θ = 0: v = F/m and ω = b' F / I, so R ω = v exactly when b' = I / (m R). The ball then
  // leaves rolling. This is 11.168 mm, not 2R/5 = 11.43 mm, because of the 160 g / 0.995473 fudge
  // in I.
  const double b_roll = 1000.0 * spec::kInertia / (spec::kBallMass * spec::R);
  CHECK(b_roll == Approx(11.168).epsilon(0).margin(0.001));
  const Ball rolling = strike(0.0, b_roll, 0.0, phi, 2.0);
  CHECK(norm(slipVelocity(rolling)) < 1e-12);
  CHECK(rolling.state == BallState::kRolling);
  const Ball overspun = strike(0.0, b_roll + 0.5, 0.0, phi, 2.0);
  CHECK(overspun.state == BallState::kSliding);
  const Ball underspun = strike(0.0, b_roll - 0.5, 0.0, phi, 2.0);
  CHECK(underspun.state == BallState::kSliding);
}

TEST_CASE("cue strike matches the §5 formula over a grid of a, b, theta, phi, V", "[cue_strike]") {
  for (double a : {-20.0, -5.0, 0.0, 3.0, 17.0}) {
    for (double b : {-18.0, 0.0, 6.0, 20.0}) {
      for (double theta : {0.0, 5.0, 33.0, 69.0}) {
        for (double phi : {0.0, 45.0, 181.0, 270.0, -90.0, 359.9}) {
          checkAgainstFormula(a, b, theta, phi, 2.5);
        }
      }
    }
  }
  // Linear in V.
  for (double v : {0.01, 0.5, 7.0, 10.0}) checkAgainstFormula(4.0, -3.0, 12.0, 77.0, v);
}

TEST_CASE("speed falls with elevation as F cos(theta)/m", "[cue_strike]") {
  double previous = 1e300;
  for (double theta : {0.0, 10.0, 20.0, 40.0, 60.0, 69.0}) {
    const Ball cue = strike(0.0, 0.0, theta, 0.0, 3.0);
    const spec::Strike s = spec::cueStrike(0.0, 0.0, theta, 0.0, 3.0);
    CHECK(norm(cue.vel) ==
          Approx(s.force * std::cos(spec::rad(theta)) / spec::kBallMass).epsilon(1e-13));
    CHECK(norm(cue.vel) < previous);
    previous = norm(cue.vel);
  }
}

TEST_CASE("phi only rotates the result about z", "[cue_strike]") {
  const Ball base = strike(7.0, 5.0, 25.0, 0.0, 2.0);
  for (double phi : {30.0, 90.0, 215.0, -120.0}) {
    const Ball turned = strike(7.0, 5.0, 25.0, phi, 2.0);
    const double c = std::cos(spec::rad(phi));
    const double s = std::sin(spec::rad(phi));
    CHECK(turned.vel.x == Approx(base.vel.x * c - base.vel.y * s).epsilon(0).margin(1e-12));
    CHECK(turned.vel.y == Approx(base.vel.x * s + base.vel.y * c).epsilon(0).margin(1e-12));
    CHECK(turned.spin.x == Approx(base.spin.x * c - base.spin.y * s).epsilon(0).margin(1e-10));
    CHECK(turned.spin.y == Approx(base.spin.x * s + base.spin.y * c).epsilon(0).margin(1e-10));
    CHECK(turned.spin.z == base.spin.z);
  }
}

TEST_CASE("V = 0 leaves the cue ball stationary", "[cue_strike]") {
  const Ball cue = strike(5.0, 5.0, 30.0, 10.0, 0.0);
  CHECK(cue.state == BallState::kStationary);
  CHECK(cue.vel == Vec2{});
  CHECK(cue.spin == Vec3{});
}

TEST_CASE("thesis Figure 3.2 speed (V=0.5, phi=25, theta=30, a=8 mm, b=1 mm)", "[cue_strike]") {
  // The seed thesis lists v_A = (0.390659, 0.182167). Its spins use a different a-sign
  // convention and its constants differ slightly, so only the speed is compared, loosely
  // (2e-4 relative disagreement with the spec formula, which the code follows).
  const Ball cue = strike(8.0, 1.0, 30.0, 25.0, 0.5);
  CHECK(norm(cue.vel) == Approx(std::hypot(0.390659, 0.182167)).epsilon(5e-4));
  CHECK(std::atan2(cue.vel.y, cue.vel.x) == Approx(spec::rad(25.0)).epsilon(1e-12));
}
