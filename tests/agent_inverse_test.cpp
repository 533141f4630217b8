// Inverse physics (issue 8 item 1, thesis §3.2): the thesis's worked examples checked against
// our FastFiz forward model, exactness properties of each inverse, bad input, and seeded round
// trips through physics::Simulator (agent/inverse/round_trip.h) for every inverse.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "agent/inverse/collision_inverse.h"
#include "agent/inverse/motion_inverse.h"
#include "agent/inverse/rail_inverse.h"
#include "agent/inverse/shot_inverse.h"
#include "physics/collisions.h"
#include "physics/constants.h"
#include "physics/motion.h"
#include "physics/rng.h"
#include "tests/support/round_trip.h"

using namespace ghostball;
using namespace ghostball::agent::inverse;
using physics::kBallRadius;
using physics::ShotParams;

namespace {

constexpr double R = kBallRadius;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Figure 3.2's shot: V0 = 0.5, φ = 25°, θ = 30°, a = 0.008 m, b = 0.001 m.
constexpr ShotParams kFigure32{8.0, 1.0, 30.0, 25.0, 0.5};

double dist(Vec2 a, Vec2 b) {
  return norm(a - b);
}
double dist(Vec3 a, Vec3 b) {
  return norm(a - b);
}

physics::Ball looseBall(Vec2 pos, const BallMotion& m) {
  physics::Ball b;
  b.pos = pos;
  b.vel = m.vel;
  b.spin = m.spin;
  b.state = physics::BallState::kStationary;
  physics::classify(b);
  return b;
}

// The paper model the thesis computes with (eqs. 3.1–3.4): a not negated, I = 2/5 m R² with
// m = 163.01 g, no strike fudge c1; rotated like spec §5. Written here independently.
BallMotion paperStrike(const ShotParams& s) {
  const double m = physics::kBallMass;
  const double inertia = 0.4 * m * R * R;
  const double a = s.a / 1000.0;
  const double b = s.b / 1000.0;
  const double c = std::sqrt(R * R - a * a - b * b);
  const double t = s.theta * physics::kPi / 180.0;
  const double f =
      2.0 * m * s.v /
      (1.0 + m / physics::kCueMass +
       5.0 / (2.0 * R * R) *
           (a * a + b * b * std::cos(t) * std::cos(t) + c * c * std::sin(t) * std::sin(t) -
            2.0 * b * c * std::cos(t) * std::sin(t)));
  const double phi = s.phi * physics::kPi / 180.0;
  const double psi = phi + physics::kPi / 2.0;
  const Vec3 wb{(-c * f * std::sin(t) + b * f * std::cos(t)) / inertia,
                a * f * std::sin(t) / inertia, -a * f * std::cos(t) / inertia};
  const double speed = f * std::cos(t) / m;
  return {{speed * std::cos(phi), speed * std::sin(phi)},
          {wb.x * std::cos(psi) - wb.y * std::sin(psi), wb.x * std::sin(psi) + wb.y * std::cos(psi),
           wb.z}};
}

}  // namespace

TEST_CASE("inverse: thesis figure 3.2 is the paper's strike, ours negates a and has the fudges",
          "[inverse]") {
  // The thesis's table for figure 3.2, to its six decimals.
  const Vec2 thesis_v{0.390659, 0.182167};
  const Vec3 thesis_w{2.745495, -20.311257, -10.557965};
  const BallMotion paper = paperStrike(kFigure32);
  CHECK(dist(paper.vel, thesis_v) < 1e-6);
  CHECK(dist(paper.spin, thesis_w) < 1e-5);

  // Ours (spec §5): with the thesis's a the side spin turns the other way...
  const BallMotion ours = strikeMotion(kFigure32);
  CHECK(ours.spin.z > 0.0);
  CHECK(thesis_w.z < 0.0);
  // ...and with a negated the spin is the thesis's scaled by FastFiz's inertia fudge
  // (160 g × 0.995473 instead of 163.01 g) and the force's c1; the speed differs by c1 only.
  ShotParams mirrored = kFigure32;
  mirrored.a = -kFigure32.a;
  const BallMotion ours_mirrored = strikeMotion(mirrored);
  const double speed_ratio = norm(ours_mirrored.vel) / norm(paper.vel);
  CHECK(speed_ratio > 1.0001);  // c1 < 1 raises F
  CHECK(speed_ratio < 1.0004);
  const double inertia_ratio = 0.4 * physics::kBallMass * R * R / physics::kBallInertia;
  CHECK(dist(ours_mirrored.spin, paper.spin * (inertia_ratio * speed_ratio)) < 1e-9);
  CHECK(dist(ours_mirrored.spin, thesis_w) > 0.3);  // so the thesis's numbers are not ours
}

TEST_CASE("inverse: thesis figure 3.4 (sliding reach) on our forward model", "[inverse]") {
  // The thesis's path numbers (τs = 1.464131 s) come from μs = 0.02, not the 0.2 of its
  // appendix and of FastFiz, and its ω_D from eq. 3.7's sign; on our model its D, v_D, ω_D
  // are not a sliding state of any path: the inverse must say so.
  const Vec2 thesis_d{0.235211, 0.119730};
  const BallMotion thesis_at{{0.251937, 0.144936}, {6.002839, -32.447911, 0.0}};
  const auto thesis_reach = reachSliding(thesis_d, thesis_at);
  CHECK_FALSE(thesis_reach.has_value());

  // The same construction on our model: the a-mirrored shot (the thesis's spin direction),
  // D at half its sliding time.
  ShotParams shot = kFigure32;
  shot.a = -shot.a;
  const BallMotion start = strikeMotion(shot);
  const double ts = slidingTime(start);
  CHECK(ts < 0.16);  // about a tenth of the thesis's 1.464131 s: μs is 0.2 here
  const MotionAt d = freeMotionAfter(start, ts / 2.0);
  const auto reach = reachSliding(d.offset, d.motion);
  REQUIRE(reach.has_value());
  CHECK(reach->time == Approx(ts / 2.0).epsilon(1e-12));
  CHECK(dist(reach->start.vel, start.vel) < 1e-12);
  CHECK(dist(reach->start.spin, start.spin) < 1e-9);
  // From D, v_D and the slip's size alone the same start comes back, and the spin at D.
  const auto by_slip = reachSlidingWithSlip(d.offset, d.motion.vel, norm(slipOf(d.motion)));
  REQUIRE(by_slip.has_value());
  CHECK(by_slip->time == Approx(ts / 2.0).epsilon(1e-12));
  CHECK(dist(by_slip->start.vel, start.vel) < 1e-12);
  CHECK(dist(Vec2{by_slip->start.spin.x, by_slip->start.spin.y}, Vec2{start.spin.x, start.spin.y}) <
        1e-9);
  CHECK(dist(Vec2{by_slip->spin_at_target.x, by_slip->spin_at_target.y},
             Vec2{d.motion.spin.x, d.motion.spin.y}) < 1e-9);
  // A different slip at D: the same path (position and velocity at D), another spin.
  const auto more = reachSlidingWithSlip(d.offset, d.motion.vel, 2.0 * norm(slipOf(d.motion)));
  REQUIRE(more.has_value());
  const MotionAt there = freeMotionAfter(more->start, more->time);
  CHECK(dist(there.offset, d.offset) < 1e-12);
  CHECK(dist(there.motion.vel, d.motion.vel) < 1e-12);
  CHECK(norm(slipOf(there.motion)) == Approx(2.0 * norm(slipOf(d.motion))).epsilon(1e-9));
  // The thesis's Newton on eq. 3.32 (with the code's spin sign) lands on the same time.
  const auto newton = thesisSlidingTime(d.offset, d.motion, ts / 4.0);
  REQUIRE(newton.has_value());
  CHECK(*newton == Approx(ts / 2.0).epsilon(1e-9));
}

TEST_CASE("inverse: thesis table 3.1 (rolling reach) on our forward model", "[inverse]") {
  ShotParams shot = kFigure32;
  shot.a = -shot.a;
  const BallMotion start = strikeMotion(shot);
  const double ts = slidingTime(start);
  const double tr = movingTime(start) - ts;
  const MotionAt d = freeMotionAfter(start, ts + tr / 2.0);  // table 3.1: half the rolling
  const double speed = norm(d.motion.vel);
  const Vec2 dir = d.motion.vel / speed;
  const Vec2 rest = haltingOffset(start);

  // With the original rolling time the original start comes back.
  const auto same = reachRolling(d.offset, dir, speed, tr / 2.0);
  REQUIRE(same.has_value());
  CHECK(same->sliding_time == Approx(ts).epsilon(1e-9));
  CHECK(dist(same->start.vel, start.vel) < 1e-9);
  CHECK(dist(Vec2{same->start.spin.x, same->start.spin.y}, Vec2{start.spin.x, start.spin.y}) <
        1e-7);

  // Like the thesis's (t_D' = 1.314162, t' = 1.046995), another member of the family: a
  // different start that passes D with v_D and halts at the same C.
  for (const double other : {0.1 * tr, 0.9 * tr, 1.5 * tr}) {
    const auto alt = reachRolling(d.offset, dir, speed, other);
    REQUIRE(alt.has_value());
    CHECK(dist(alt->start.vel, start.vel) > 1e-3);
    const MotionAt there = freeMotionAfter(alt->start, alt->sliding_time + alt->rolling_time);
    CHECK(dist(there.offset, d.offset) < 1e-12);
    CHECK(dist(there.motion.vel, d.motion.vel) < 1e-12);
    CHECK(dist(haltingOffset(alt->start), rest) < 1e-12);
  }
  // The least-slip member starts with less slip than the original shot.
  const auto least = reachRollingLeastSlip(d.offset, dir, speed);
  REQUIRE(least.has_value());
  CHECK(norm(slipOf(least->start)) < norm(slipOf(start)));
  CHECK(dist(haltingOffset(least->start), rest) < 1e-12);
}

TEST_CASE("inverse: closed-form motion and halting point agree with physics::advance",
          "[inverse]") {
  physics::Rng rng(7);
  for (int i = 0; i < 200; ++i) {
    ShotParams s;
    s.a = (rng.uniform() - 0.5) * 30.0;
    s.b = (rng.uniform() - 0.5) * 30.0;
    s.theta = 5.0 + 40.0 * rng.uniform();
    s.phi = 360.0 * rng.uniform();
    s.v = 0.2 + 3.0 * rng.uniform();
    const BallMotion m = strikeMotion(s);
    const double t = movingTime(m) * rng.uniform();
    physics::Ball b = looseBall({}, m);
    REQUIRE(advanceLone(b, t));
    const MotionAt closed = freeMotionAfter(m, t);
    CHECK(dist(closed.offset, b.pos) < 1e-12);
    CHECK(dist(closed.motion.vel, b.vel) < 1e-12);
    physics::Ball rest = looseBall({}, m);
    REQUIRE(advanceLone(rest, 1e3));
    CHECK(dist(haltingOffset(m), rest.pos) < 1e-12);
  }
}

TEST_CASE("inverse: the cue strike inverse returns FastFiz's shot and both genuine b roots",
          "[inverse]") {
  // An ordinary shot: one root, and it is the shot itself.
  const ShotParams follow{4.0, 9.0, 12.0, 123.0, 2.5};
  const StrikeSolutions one = shotsForCueMotion(strikeMotion(follow));
  REQUIRE(one.count == 1);
  CHECK(one.shots[0].a == Approx(follow.a).margin(1e-9));
  CHECK(one.shots[0].b == Approx(follow.b).margin(1e-9));
  CHECK(one.shots[0].theta == Approx(follow.theta).margin(1e-9));
  CHECK(one.shots[0].phi == Approx(follow.phi).margin(1e-9));
  CHECK(one.shots[0].v == Approx(follow.v).epsilon(1e-12));
  // The thesis's other root of eq. 3.59, b = q cosθ − sinθ √(ρ² − q²), is the mirror contact
  // c < 0: struck by FastFiz (c = +√) it gives a different spin.
  {
    const BallMotion m = strikeMotion(follow);
    const double t = follow.theta * physics::kPi / 180.0;
    const double a = -follow.a / 1000.0;
    const double speed = norm(m.vel);
    const double k = physics::kBallMass * speed / std::cos(t) / physics::kBallInertia;
    const Vec2 e = m.vel / speed;
    const double q = (-m.spin.x * e.y + m.spin.y * e.x) / k;
    const double rho2 = R * R - a * a;
    const double b_other = q * std::cos(t) - std::sin(t) * std::sqrt(rho2 - q * q);
    ShotParams other = follow;
    other.b = b_other * 1000.0;
    CHECK(dist(strikeMotion(other).spin, m.spin) > 1.0);
  }

  // Heavy draw: both roots have c > 0 and reproduce the motion exactly, with the same V0.
  const ShotParams draw{3.0, -26.0, 20.0, 200.0, 3.0};
  const BallMotion target = strikeMotion(draw);
  const StrikeSolutions two = shotsForCueMotion(target);
  REQUIRE(two.count == 2);
  CHECK(two.shots[0].b != Approx(two.shots[1].b).margin(0.1));
  CHECK(two.shots[0].v == Approx(two.shots[1].v).epsilon(1e-12));
  for (int k = 0; k < 2; ++k) {
    const BallMotion again = strikeMotion(two.shots[k]);
    CHECK(dist(again.vel, target.vel) < 1e-12);
    CHECK(dist(again.spin, target.spin) < 1e-9);
  }
  const bool draw_found =
      std::fabs(two.shots[0].b - draw.b) < 1e-9 || std::fabs(two.shots[1].b - draw.b) < 1e-9;
  CHECK(draw_found);

  // a = 0: θ is free and the caller's is used.
  const ShotParams centre{0.0, -5.0, 17.0, 300.0, 1.5};
  const StrikeSolutions free_theta = shotsForCueMotion(strikeMotion(centre), 17.0);
  REQUIRE(free_theta.count >= 1);
  CHECK(free_theta.shots[0].theta == Approx(17.0));
  CHECK(free_theta.shots[0].b == Approx(-5.0).margin(1e-9));
  CHECK(free_theta.shots[0].v == Approx(1.5).epsilon(1e-12));

  // Given only v and ω's x, y parts and an elevation, ωz follows and the path is the same.
  const ShotParams masse{-12.0, 3.0, 35.0, 10.0, 2.0};
  const BallMotion mm = strikeMotion(masse);
  const StrikeSolutions at = shotsForCueMotionAt(mm.vel, {mm.spin.x, mm.spin.y}, 35.0);
  REQUIRE(at.count >= 1);
  CHECK(at.shots[0].a == Approx(masse.a).margin(1e-9));
  const StrikeSolutions higher = shotsForCueMotionAt(mm.vel, {mm.spin.x, mm.spin.y}, 50.0);
  REQUIRE(higher.count >= 1);
  CHECK(std::fabs(higher.shots[0].a) < std::fabs(masse.a));  // more elevation, less english
  CHECK(dist(haltingOffset(higher.shots[0]), haltingOffset(masse)) < 1e-12);
}

TEST_CASE("inverse: V0 for a halting or arrival distance", "[inverse]") {
  // Halting distance scales as V0²: an independent check of the scaling the helpers use.
  const ShotParams s{5.0, -8.0, 15.0, 40.0, 1.0};
  ShotParams twice = s;
  twice.v = 2.0;
  CHECK(haltingDistance(twice) == Approx(4.0 * haltingDistance(s)).epsilon(1e-12));
  const auto v = speedToHaltAt(s.a, s.b, s.theta, 0.8);
  REQUIRE(v.has_value());
  ShotParams hit = s;
  hit.v = *v;
  CHECK(haltingDistance(hit) == Approx(0.8).epsilon(1e-12));
  // More than 10 m/s would be needed: no answer.
  CHECK_FALSE(speedToHaltAt(s.a, s.b, s.theta, 200.0).has_value());

  const auto va = speedToArriveWith(s.a, s.b, s.theta, 0.5, 0.7);
  REQUIRE(va.has_value());
  hit.v = *va;
  const BallMotion m = strikeMotion(hit);
  // Find by bisection when the ball is 0.5 m out, and check its speed then.
  double lo = 0.0;
  double hi = movingTime(m);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (norm(freeMotionAfter(m, mid).offset) < 0.5 ? lo : hi) = mid;
  }
  CHECK(norm(freeMotionAfter(m, hi).motion.vel) == Approx(0.7).epsilon(1e-9));
  CHECK(speedToArriveWith(s.a, s.b, s.theta, 0.5, 0.0) == speedToHaltAt(s.a, s.b, s.theta, 0.5));

  // A massé-draw path that goes out, turns back a little and out again (found by the round
  // trips): the only V0 arrives just before the first turn, where the speed is briefly right.
  const ShotParams curl{-7.6560014615176817, -8.2505023072178467, 39.929816881194711, 0.0, 1.0};
  const double far = 0.44154214477166537;
  const double slow = 0.19957435114774852;
  const auto vc = speedToArriveWith(curl.a, curl.b, curl.theta, far, slow);
  REQUIRE(vc.has_value());
  ShotParams curled = curl;
  curled.v = *vc;
  const BallMotion mc = strikeMotion(curled);
  // First time `far` out: a 0.1 ms scan, then bisection.
  double t0 = 0.0;
  double t1 = -1.0;
  for (double t = 1e-4; t < movingTime(mc); t += 1e-4) {
    if (norm(freeMotionAfter(mc, t).offset) >= far) {
      t1 = t;
      break;
    }
    t0 = t;
  }
  REQUIRE(t1 > 0.0);
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (t0 + t1);
    (norm(freeMotionAfter(mc, mid).offset) < far ? t0 : t1) = mid;
  }
  CHECK(norm(freeMotionAfter(mc, t1).motion.vel) == Approx(slow).epsilon(1e-9));
}

TEST_CASE("inverse: the collision mirror equals physics::resolveBallCollision", "[inverse]") {
  physics::Rng rng(11);
  for (int i = 0; i < 200; ++i) {
    const double angle = 2.0 * physics::kPi * rng.uniform();
    const Vec2 n{std::cos(angle), std::sin(angle)};
    const BallMotion cue_f{
        {0.2 + 2.0 * rng.uniform(), rng.uniform() - 0.5},
        {40.0 * (rng.uniform() - 0.5), 40.0 * (rng.uniform() - 0.5), 40.0 * (rng.uniform() - 0.5)}};
    physics::Ball cue = looseBall(
        {0.5, 0.5}, {fromCollisionFrame(n, cue_f.vel), fromCollisionFrame(n, cue_f.spin)});
    physics::Ball object;
    object.pos = cue.pos + n * (2.0 * R);
    object.state = physics::BallState::kStationary;
    physics::resolveBallCollision(cue, object);
    const HitResult h = hitRestingBall(cue_f);
    CHECK(dist(fromCollisionFrame(n, h.object.vel), object.vel) < 1e-12);
    CHECK(dist(fromCollisionFrame(n, h.object.spin), object.spin) < 1e-10);
    CHECK(dist(fromCollisionFrame(n, h.cue.vel), cue.vel) < 1e-12);
    CHECK(dist(fromCollisionFrame(n, h.cue.spin), cue.spin) < 1e-10);
  }
}

TEST_CASE("inverse: aiming the object ball allows for throw", "[inverse]") {
  // A 30° cut with a rolling cue ball: the line of centres is off the wanted direction by the
  // throw, and the re-simulated object ball leaves exactly along it at the wanted speed.
  const Vec2 object{0.6, 0.8};
  const Vec2 want = Vec2{std::cos(-2.0), std::sin(-2.0)} * 1.2;
  const Vec2 cue_from = object + Vec2{std::cos(-2.0 + 2.6), std::sin(-2.0 + 2.6)} * 0.5;
  const auto aim = aimForObjectVelocity(object, want, cue_from, kRollingSpinPerSpeed);
  REQUIRE(aim.has_value());
  CHECK(std::fabs(aim->throw_angle) > 1e-3);
  CHECK(std::fabs(aim->throw_angle) <= std::atan(physics::kMuBallBall) + 1e-12);
  CHECK(dist(aim->ghost, object - aim->normal * (2.0 * R)) < 1e-15);
  physics::Ball cue = looseBall(aim->ghost, {aim->cue_vel, aim->cue_spin});
  CHECK(cue.state == physics::BallState::kRolling);
  physics::Ball ob;
  ob.pos = object;
  ob.state = physics::BallState::kStationary;
  physics::resolveBallCollision(cue, ob);
  CHECK(dist(ob.vel, want) < 1e-12);
  // Aiming the line of centres along `want` instead (no allowance for throw) sends the object
  // ball off by about the throw angle.
  const Vec2 naive_normal = want / norm(want);
  const Vec2 naive_ghost = object - naive_normal * (2.0 * R);
  const Vec2 naive_dir = (naive_ghost - cue_from) / norm(naive_ghost - cue_from);
  const double cue_speed = norm(aim->cue_vel);
  const Vec2 left{-naive_dir.y, naive_dir.x};
  const Vec2 roll = left * (cue_speed / R);  // natural roll of the naive approach
  physics::Ball naive_cue = looseBall(naive_ghost, {naive_dir * cue_speed, {roll.x, roll.y, 0.0}});
  physics::Ball naive_ob;
  naive_ob.pos = object;
  naive_ob.state = physics::BallState::kStationary;
  physics::resolveBallCollision(naive_cue, naive_ob);
  const double off = std::atan2(naive_ob.vel.y, naive_ob.vel.x) - std::atan2(want.y, want.x);
  CHECK(std::fabs(off) == Approx(std::fabs(aim->throw_angle)).epsilon(0.05));
}

TEST_CASE("inverse: bad input gets no answer and no crash", "[inverse]") {
  CHECK(shotsForCueMotion({{0.0, 0.0}, {1.0, 2.0, 3.0}}).count == 0);
  CHECK(shotsForCueMotion({{kNaN, 1.0}, {}}).count == 0);
  CHECK(shotsForCueMotion({{1.0, 0.0}, {0.0, 1e6, 0.0}}).count == 0);        // spin no cue can give
  CHECK(shotsForCueMotion({{30.0, 0.0}, {0.0, 30.0 / R, 0.0}}).count == 0);  // V0 > 10 m/s
  CHECK(shotsForCueMotionAt({1.0, 0.0}, {5.0, 0.0}, 0.0).count == 0);        // massé needs θ > 0
  CHECK(shotsForCueMotionAt({1.0, 0.0}, {0.0, 1.0 / R}, kNaN).count == 0);
  CHECK_FALSE(speedToHaltAt(0.0, 0.0, 10.0, -1.0).has_value());
  CHECK_FALSE(speedToHaltAt(0.0, 0.0, 10.0, kNaN).has_value());
  CHECK_FALSE(speedToArriveWith(0.0, 0.0, 10.0, 0.5, -1.0).has_value());
  CHECK_FALSE(speedToArriveWith(0.0, 0.0, 10.0, 0.5, 20.0).has_value());  // beyond 10 m/s
  // A rolling state is not a sliding target.
  CHECK_FALSE(reachSliding({0.3, 0.0}, {{1.0, 0.0}, {0.0, 1.0 / R, 0.0}}).has_value());
  CHECK_FALSE(reachSliding({kNaN, 0.0}, {{1.0, 0.0}, {0.0, 0.0, 0.0}}).has_value());
  CHECK_FALSE(reachRolling({0.3, 0.0}, {0.0, 0.0}, 1.0, 0.1).has_value());
  CHECK_FALSE(reachRolling({0.3, 0.0}, {1.0, 0.0}, kNaN, 0.1).has_value());
  CHECK_FALSE(reachRolling({0.3, 0.0}, {1.0, 0.0}, 1.0, -0.1).has_value());
  CHECK_FALSE(reachSlidingWithSlip({0.3, 0.0}, {1.0, 0.0}, -0.1).has_value());
  CHECK_FALSE(reachSlidingWithSlip({0.3, 0.0}, {0.0, 0.0}, 0.1).has_value());
  // Object ball asked to move backwards, or with more throw than friction gives.
  CHECK_FALSE(cueForObjectExit({{-1.0, 0.0}, {}}).has_value());
  CHECK_FALSE(cueForObjectExit({{1.0, 0.02}, {}}).has_value());
  CHECK_FALSE(aimForObjectVelocity({0.5, 0.5}, {0.0, 0.0}, {0.5, 1.0}, {}).has_value());
  CHECK_FALSE(aimForObjectVelocity({0.5, 0.5}, {0.0, 1.0}, {0.5, 1.0}, {}).has_value());
  CHECK_FALSE(cueBeforeHit(0.0, 0.1, {}).has_value());
  CHECK_FALSE(cueForBoth({kNaN, 0.0}, 0.1, {}).has_value());
  // After a bounce off the south cushion the ball moves north; anything else is not a bounce.
  CHECK_FALSE(beforeRail({{0.3, -0.2}, {}}, physics::Rail::kS).has_value());
  CHECK_FALSE(beforeRail({{0.3, 0.2}, {}}, physics::Rail::kUnknown).has_value());
  const auto before = beforeRail({{0.3, 0.2}, {1.0, 2.0, 3.0}}, physics::Rail::kS);
  REQUIRE(before.has_value());
  physics::Ball b = looseBall({0.5, R}, *before);
  physics::resolveRailCollision(b, physics::Rail::kS);
  CHECK(dist(b.vel, Vec2{0.3, 0.2}) < 1e-15);
  CHECK(dist(b.spin, Vec3{1.0, 2.0, 3.0}) < 1e-14);
}

TEST_CASE("inverse: seeded round trips re-simulate to within 1 mm", "[inverse]") {
  // The bar (issue 8): per inverse, the fraction of round trips that re-simulate to within
  // 1 mm of the target. Exact inverses must get every case; the chain through the cue with
  // the rolling family is limited by what a cue can strike and by cushions on the new path.
  for (int k = 0; k < kRoundTripCount; ++k) {
    const auto which = static_cast<RoundTrip>(k);
    const RoundTripStats s = runRoundTrip(which, 150, 20261214u + static_cast<unsigned>(k));
    INFO(s.name << ": cases " << s.cases << ", solved " << s.solved << ", within 1 mm "
                << s.within_1mm << ", worst " << s.worst_m << " m");
    CHECK(s.cases == 150);
    if (which == RoundTrip::kRollingShot) {
      CHECK(s.within_1mm >= 0.95 * s.cases);
    } else if (which == RoundTrip::kSpeedToArrive) {
      // Some random (distance, speed) pairs are unreachable: a draw path that turns back never
      // gets to the distance that slowly. A scan over V0 must confirm each one.
      CHECK(s.solved + s.confirmed_unsolvable == s.cases);
      CHECK(s.within_1mm == s.solved);
    } else {
      CHECK(s.solved == s.cases);
      CHECK(s.within_1mm == s.cases);
    }
    if (which == RoundTrip::kShot) CHECK(s.two_roots > 0);
  }
}
