// Ball–ball, ball–rail and pocket event handling (spec §7).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "physics/collisions.h"
#include "physics/motion.h"
#include "physics/simulator.h"
#include "spec_reference.h"

using namespace ghostball::physics;
using spec::R;

namespace {

Ball makeBall(BallId id, BallState state, Vec2 pos, Vec2 vel = {}, Vec3 spin = {}) {
  Ball b;
  b.id = id;
  b.state = state;
  b.pos = pos;
  b.vel = vel;
  b.spin = spin;
  return b;
}

Vec3 naturalRoll(Vec2 v, double wz = 0.0) {
  return {-v.y / R, v.x / R, wz};
}

// Ball 2 touching ball 1 in direction `deg` (line of centres, counter-clockwise from +x).
Vec2 touching(Vec2 p1, double deg) {
  return {p1.x + 2.0 * R * std::cos(spec::rad(deg)), p1.y + 2.0 * R * std::sin(spec::rad(deg))};
}

Vec2 momentum(const Ball& a, const Ball& b) {
  return a.vel + b.vel;
}

// §7.1 steps 1–5 written out independently (in radians, without the degree round trip, so
// agreement is to rounding only). Does not classify.
void referenceCollision(Ball& b1, Ball& b2) {
  const double ang = std::atan2(b2.pos.y - b1.pos.y, b2.pos.x - b1.pos.x);
  const double c = std::cos(ang), s = std::sin(ang);
  auto to = [&](double x, double y, double& ox, double& oy) {
    ox = x * c + y * s;
    oy = -x * s + y * c;
  };
  auto from = [&](double x, double y, double& ox, double& oy) {
    ox = x * c - y * s;
    oy = x * s + y * c;
  };
  double v1x, v1y, v2x, v2y, w1x, w1y, w2x, w2y;
  to(b1.vel.x, b1.vel.y, v1x, v1y);
  to(b2.vel.x, b2.vel.y, v2x, v2y);
  to(b1.spin.x, b1.spin.y, w1x, w1y);
  to(b2.spin.x, b2.spin.y, w2x, w2y);
  double w1z = b1.spin.z, w2z = b2.spin.z;
  const double v0x = v1x;
  const double bbx = v1x - v2x;
  const double bby = v1y - v2y + R * (w1z + w2z);
  const double bbz = -R * (w1y + w2y);
  const double bbn = std::sqrt(bbx * bbx + bby * bby + bbz * bbz);
  const double k = spec::kMuBB * v0x * bby / bbn;
  const double n1x = v2x, n1y = v1y - k;
  const double n2x = v1x, n2y = v2y + k;
  if (b2.state == BallState::kStationary || b2.state == BallState::kSpinning) {
    const double f = -2.5 * spec::kMuBB * v0x / bbn / R / spec::kBBSpinDivisor;
    const double dy = -bbz * f, dz = bby * f;
    w2y += dy;
    w2z += dz;
    w1y -= dy;
    w1z -= dz;
  } else {
    w1x = -n1y / R;
    w1y = n1x / R;
    w2x = -n2y / R;
    w2y = n2x / R;
  }
  from(n1x, n1y, b1.vel.x, b1.vel.y);
  from(n2x, n2y, b2.vel.x, b2.vel.y);
  from(w1x, w1y, b1.spin.x, b1.spin.y);
  from(w2x, w2y, b2.spin.x, b2.spin.y);
  b1.spin.z = w1z;
  b2.spin.z = w2z;
}

void checkClose(const Ball& got, const Ball& want) {
  const double vs = norm(want.vel) + 1.0;
  const double ws = norm(want.spin) + 1.0;
  CHECK(got.vel.x == Approx(want.vel.x).epsilon(0).margin(1e-12 * vs));
  CHECK(got.vel.y == Approx(want.vel.y).epsilon(0).margin(1e-12 * vs));
  CHECK(got.spin.x == Approx(want.spin.x).epsilon(0).margin(1e-12 * ws));
  CHECK(got.spin.y == Approx(want.spin.y).epsilon(0).margin(1e-12 * ws));
  CHECK(got.spin.z == Approx(want.spin.z).epsilon(0).margin(1e-12 * ws));
}

}  // namespace

TEST_CASE("head-on stun shot: equal masses exchange the velocity exactly", "[collisions]") {
  // No spin anywhere: the slip vBB is along the line of centres, so the friction terms vanish.
  for (double deg : {0.0, 90.0, 225.0}) {
    const Vec2 v{1.7 * std::cos(spec::rad(deg)), 1.7 * std::sin(spec::rad(deg))};
    Ball b1 = makeBall(0, BallState::kSliding, {0.5, 1.0}, v);
    Ball b2 = makeBall(5, BallState::kStationary, touching(b1.pos, deg));
    resolveBallCollision(b1, b2);
    CHECK(norm(b1.vel) < 1e-10);
    CHECK(b1.state == BallState::kStationary);
    CHECK(b2.vel.x == Approx(v.x).epsilon(0).margin(1e-12));
    CHECK(b2.vel.y == Approx(v.y).epsilon(0).margin(1e-12));
    CHECK(norm(b2.spin) < 1e-9);
    CHECK(b2.state == BallState::kSliding);
  }
}

TEST_CASE("head-on with a rolling cue ball: its spin is discarded, the target gets throw spin",
          "[collisions]") {
  const Vec2 v{2.0, 0.0};
  Ball b1 = makeBall(0, BallState::kRolling, {0.5, 1.0}, v, naturalRoll(v));
  Ball b2 = makeBall(1, BallState::kStationary, touching(b1.pos, 0.0));
  resolveBallCollision(b1, b2);
  // v1 → 0 exactly, which classifies as STATIONARY and drops the topspin (§7.1, §16.1).
  CHECK(b1.state == BallState::kStationary);
  CHECK(b1.vel == Vec2{});
  CHECK(b1.spin == Vec3{});
  CHECK(b2.vel.x == Approx(2.0).epsilon(1e-15));
  CHECK(b2.vel.y == Approx(0.0).epsilon(0).margin(1e-15));
  // vBB = (2, 0, −R·2/R) = (2, 0, −2): Δω = (0, 2, 0)·(−2.5 μ 2 / (2√2) / R / 1.000575).
  const double dwy =
      2.0 * (-2.5 * spec::kMuBB * 2.0 / (2.0 * std::sqrt(2.0)) / R / spec::kBBSpinDivisor);
  CHECK(b2.spin.y == Approx(dwy).epsilon(1e-12));
  CHECK(b2.spin.x == Approx(0.0).epsilon(0).margin(1e-12));
  CHECK(b2.spin.z == Approx(0.0).epsilon(0).margin(1e-12));
  CHECK(b2.state == BallState::kSliding);
}

TEST_CASE(
    "cut shots: normal components swap, momentum is conserved, translational energy "
    "does not grow",
    "[collisions]") {
  for (double cut : {10.0, 30.0, 45.0, 60.0, 80.0}) {
    for (double heading : {0.0, 137.0, 290.0}) {
      INFO("cut " << cut << " heading " << heading);
      const Vec2 v{1.3 * std::cos(spec::rad(heading)), 1.3 * std::sin(spec::rad(heading))};
      // A stun ball (no spin): vBB has no z part, no ωz.
      Ball b1 = makeBall(0, BallState::kSliding, {0.5, 1.0}, v);
      Ball b2 = makeBall(4, BallState::kStationary, touching(b1.pos, heading + cut));
      const Vec2 n{std::cos(spec::rad(heading + cut)), std::sin(spec::rad(heading + cut))};
      const Vec2 p_before = momentum(b1, b2);
      const double e_before = spec::translationalEnergy(b1) + spec::translationalEnergy(b2);
      const double v1n = dot(b1.vel, n), v2n = dot(b2.vel, n);
      resolveBallCollision(b1, b2);
      CHECK(dot(b1.vel, n) == Approx(v2n).epsilon(0).margin(1e-12));
      CHECK(dot(b2.vel, n) == Approx(v1n).epsilon(0).margin(1e-12));
      const Vec2 p_after = momentum(b1, b2);
      CHECK(p_after.x == Approx(p_before.x).epsilon(0).margin(1e-12));
      CHECK(p_after.y == Approx(p_before.y).epsilon(0).margin(1e-12));
      const double e_after = spec::translationalEnergy(b1) + spec::translationalEnergy(b2);
      CHECK(e_after <= e_before * (1.0 + 1e-12));
      // The tangential friction impulse is at most μbb times ball1's normal speed.
      const Vec2 t{-n.y, n.x};
      CHECK(std::fabs(dot(b2.vel, t)) <= spec::kMuBB * std::fabs(v1n) * (1.0 + 1e-12));
    }
  }
}

TEST_CASE("ball–ball handling matches the §7.1 formulas (resting, spinning and moving targets)",
          "[collisions]") {
  struct Case {
    Ball b1, b2;
  };
  const Vec2 p{0.6, 1.2};
  const std::vector<Case> cases = {
      // rolling cue, resting target, 25° cut
      {makeBall(0, BallState::kRolling, p, {1.0, 0.4}, naturalRoll({1.0, 0.4})),
       makeBall(2, BallState::kStationary, touching(p, 40.0))},
      // draw + side spin, spinning target
      {makeBall(0, BallState::kSliding, p, {-0.8, 0.1}, {5.0, 30.0, -40.0}),
       makeBall(7, BallState::kSpinning, touching(p, 170.0), {}, {0.0, 0.0, 12.0})},
      // moving target: both forced to natural roll
      {makeBall(3, BallState::kSliding, p, {0.2, -1.5}, {10.0, 3.0, 8.0}),
       makeBall(9, BallState::kRolling, touching(p, 280.0), {0.3, 0.2},
                naturalRoll({0.3, 0.2}, -5.0))},
  };
  for (const Case& c : cases) {
    Ball got1 = c.b1, got2 = c.b2;
    Ball want1 = c.b1, want2 = c.b2;
    resolveBallCollision(got1, got2);
    referenceCollision(want1, want2);
    checkClose(got1, want1);
    checkClose(got2, want2);
    // Linear momentum is conserved in every case (both friction terms are equal and opposite).
    CHECK((got1.vel + got2.vel).x == Approx((c.b1.vel + c.b2.vel).x).epsilon(0).margin(1e-12));
    CHECK((got1.vel + got2.vel).y == Approx((c.b1.vel + c.b2.vel).y).epsilon(0).margin(1e-12));
  }
}

TEST_CASE("a moving target forces both balls into natural roll", "[collisions]") {
  const Vec2 p{0.6, 1.2};
  Ball b1 = makeBall(0, BallState::kSliding, p, {1.5, 0.3}, {20.0, -40.0, 6.0});
  Ball b2 = makeBall(11, BallState::kSliding, touching(p, 15.0), {0.2, 0.1}, {0.0, 0.0, -3.0});
  resolveBallCollision(b1, b2);
  CHECK(norm(slipVelocity(b1)) < 1e-12);
  CHECK(norm(slipVelocity(b2)) < 1e-12);
  CHECK(b1.state == BallState::kRolling);
  CHECK(b2.state == BallState::kRolling);
  CHECK(b1.spin.z == 6.0);  // ωz kept
  CHECK(b2.spin.z == -3.0);
}

TEST_CASE("rail collisions damp v by (0.9, -0.6) along/across the cushion and spin by 0.1",
          "[collisions]") {
  const Vec2 v{0.8, -1.1};
  const Vec3 w{12.0, -7.0, 30.0};
  for (Rail rail : {Rail::kN, Rail::kS}) {
    Ball b = makeBall(6, BallState::kSliding, {0.5, 1.0}, v, w);
    resolveRailCollision(b, rail);
    CHECK(b.vel.x == Approx(0.9 * v.x).epsilon(1e-15));
    CHECK(b.vel.y == Approx(-0.6 * v.y).epsilon(1e-15));
    CHECK(b.spin.x == Approx(0.1 * w.x).epsilon(1e-15));
    CHECK(b.spin.y == Approx(0.1 * w.y).epsilon(1e-15));
    CHECK(b.spin.z == Approx(0.1 * w.z).epsilon(1e-15));
    CHECK(b.state == BallState::kSliding);
    CHECK(spec::kineticEnergy(b) < spec::kineticEnergy(makeBall(6, BallState::kSliding, {}, v, w)));
  }
  for (Rail rail : {Rail::kSW, Rail::kNW, Rail::kSE, Rail::kNE}) {
    Ball b = makeBall(6, BallState::kRolling, {0.5, 1.0}, v, naturalRoll(v));
    resolveRailCollision(b, rail);
    CHECK(b.vel.x == Approx(-0.6 * v.x).epsilon(1e-15));
    CHECK(b.vel.y == Approx(0.9 * v.y).epsilon(1e-15));
    CHECK(b.spin.x == Approx(0.1 * -v.y / R).epsilon(1e-14));
    CHECK(b.spin.y == Approx(0.1 * v.x / R).epsilon(1e-14));
    CHECK(b.state == BallState::kSliding);
  }
}

TEST_CASE("pocketing zeroes v and ω and keeps the position", "[collisions]") {
  for (Pocket p : {Pocket::kSW, Pocket::kW, Pocket::kNW, Pocket::kNE, Pocket::kE, Pocket::kSE}) {
    Ball b =
        makeBall(13, BallState::kRolling, {0.03, 0.05}, {-1.0, -1.0}, naturalRoll({-1.0, -1.0}));
    resolvePocketed(b, p);
    CHECK(static_cast<int>(b.state) == 5 + static_cast<int>(p));
    CHECK(b.vel == Vec2{});
    CHECK(b.spin == Vec3{});
    CHECK(b.pos == Vec2{0.03, 0.05});
  }
}

TEST_CASE("a simulated shot into the north cushion bounces per §7.2", "[collisions]") {
  // Cue ball alone, shot straight north (phi = 90): slides, rolls, hits N_RAIL at y = L − R.
  TableState state;
  state.setBall(kCueBall, BallState::kStationary, {spec::W / 2, 1.0});
  EventLog log;
  const ShotOutcome out = simulateShot(state, ShotParams{0.0, 0.0, 5.0, 90.0, 1.0}, &log);
  REQUIRE(out.ok());
  REQUIRE(log.size() >= 3);
  CHECK(log[0].type == EventType::kCueStrike);
  CHECK(log[1].type == EventType::kStateChange);
  CHECK(log[1].ball1_after.state == BallState::kRolling);
  REQUIRE(log[2].type == EventType::kRailCollision);
  CHECK(log[2].rail == Rail::kN);
  const Ball& hit = log[2].ball1_after;
  CHECK(hit.pos.y == Approx(spec::L - R).epsilon(0).margin(1e-9));
  // Speed just before the cushion, from the rolling formula started at the STATE_CHANGE.
  const Ball& rolled = log[1].ball1_after;
  const double dt = log[2].time - log[1].time;
  const double vy_before = rolled.vel.y - spec::kMuR * spec::g * dt;
  CHECK(rolled.pos.y + rolled.vel.y * dt - 0.5 * spec::kMuR * spec::g * dt * dt ==
        Approx(spec::L - R).epsilon(0).margin(1e-9));
  CHECK(hit.vel.y == Approx(-0.6 * vy_before).epsilon(1e-9));
  CHECK(hit.spin.x == Approx(0.1 * (-vy_before / R)).epsilon(1e-9));
  CHECK(hit.state == BallState::kSliding);
}

TEST_CASE("the spec's spin transfer can add energy on thin cuts of a rolling ball",
          "[collisions]") {
  // Documents a property of FastFiz's §7.1 model (not of physics): ball1 receives −Δω while
  // ball2 receives +Δω, whereas a frictional contact torques both balls the same way. For a
  // rolling cue ball and a resting target at cut angle α the first-order energy change is
  // ≈ μbb m v² cos α cos 2α / √(1 + cos² α) > 0 for α < 45° (derived by hand from §7.1).
  const double alpha = 20.0;
  const Vec2 v{1.0, 0.0};
  Ball b1 = makeBall(0, BallState::kRolling, {0.5, 1.0}, v, naturalRoll(v));
  Ball b2 = makeBall(1, BallState::kStationary, touching(b1.pos, -alpha));
  const double before = spec::kineticEnergy(b1) + spec::kineticEnergy(b2);
  resolveBallCollision(b1, b2);
  const double after = spec::kineticEnergy(b1) + spec::kineticEnergy(b2);
  const double ca = std::cos(spec::rad(alpha));
  const double predicted =
      spec::kMuBB * ca * std::cos(spec::rad(2 * alpha)) / std::sqrt(1.0 + ca * ca);
  CHECK(after > before);
  CHECK(after - before == Approx(predicted).epsilon(0.05));
}
