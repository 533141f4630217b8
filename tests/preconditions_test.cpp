// Shot preconditions (isPhysicallyPossible, spec §8) and ball placement checks.
#include <catch2/catch.hpp>

#include <cmath>

#include "physics/preconditions.h"
#include "physics/simulator.h"
#include "spec_reference.h"

using namespace ghostball::physics;
using spec::R;

namespace {

// The cue ball alone in the middle of the table: with theta = 30 the cue clears every cushion,
// so only the parameter bits can fire.
TableState lonelyCue(Vec2 at = {0.558, 1.118}) {
  TableState s;
  s.setBall(kCueBall, BallState::kStationary, at);
  return s;
}

std::uint32_t bits(const ShotParams& shot, const TableState& s = lonelyCue()) {
  return checkShotPreconditions(s, shot);
}

ShotParams ok() {
  return ShotParams{0.0, 0.0, 30.0, 45.0, 2.0};
}

ShotParams with(void (*edit)(ShotParams&)) {
  ShotParams p = ok();
  edit(p);
  return p;
}

}  // namespace

TEST_CASE("the baseline shot is possible", "[preconditions]") {
  CHECK(bits(ok()) == 0u);
}

TEST_CASE("BAD_V_VAL: V outside [0, 10] with 1e-11 tolerance", "[preconditions]") {
  CHECK(bits(with([](ShotParams& p) { p.v = 10.001; })) == kBadVValue);
  CHECK(bits(with([](ShotParams& p) { p.v = -0.001; })) == kBadVValue);
  CHECK(bits(with([](ShotParams& p) { p.v = 0.0; })) == 0u);
  CHECK(bits(with([](ShotParams& p) { p.v = 10.0; })) == 0u);
  CHECK(bits(with([](ShotParams& p) { p.v = 10.0 + 1e-12; })) == 0u);
  CHECK(bits(with([](ShotParams& p) { p.v = -1e-12; })) == 0u);
  CHECK(kBadVValue == 16u);
}

TEST_CASE("BAD_PHI_VAL: |phi| > 360 degrees, not normalised", "[preconditions]") {
  CHECK(bits(with([](ShotParams& p) { p.phi = 360.001; })) == kBadPhiValue);
  CHECK(bits(with([](ShotParams& p) { p.phi = -360.001; })) == kBadPhiValue);
  CHECK(bits(with([](ShotParams& p) { p.phi = 720.0; })) == kBadPhiValue);
  CHECK(bits(with([](ShotParams& p) { p.phi = 360.0; })) == 0u);
  CHECK(bits(with([](ShotParams& p) { p.phi = -360.0; })) == 0u);
  CHECK(bits(with([](ShotParams& p) { p.phi = -90.0; })) == 0u);
  CHECK(kBadPhiValue == 8u);
}

TEST_CASE("BAD_THETA_VAL: theta + 0.001 outside [0, 70]", "[preconditions]") {
  CHECK(bits(with([](ShotParams& p) { p.theta = 70.0; })) == kBadThetaValue);  // rejected!
  CHECK(bits(with([](ShotParams& p) { p.theta = 69.9991; })) == kBadThetaValue);
  CHECK(bits(with([](ShotParams& p) { p.theta = 69.999; })) == 0u);
  CHECK(bits(with([](ShotParams& p) { p.theta = 80.0; })) == kBadThetaValue);
  CHECK(bits(with([](ShotParams& p) { p.theta = -0.01; })) & kBadThetaValue);
  // −0.001 passes the theta test (it normally fails the cue-stick test instead).
  CHECK((bits(with([](ShotParams& p) { p.theta = -0.001; })) & kBadThetaValue) == 0u);
  CHECK(kBadThetaValue == 4u);
}

TEST_CASE("BAD_A_VAL / BAD_B_VAL: offsets outside the ball", "[preconditions]") {
  CHECK(bits(with([](ShotParams& p) { p.a = 29.0; })) == kBadAValue);
  CHECK(bits(with([](ShotParams& p) { p.a = -29.0; })) == kBadAValue);
  CHECK(bits(with([](ShotParams& p) { p.b = 29.0; })) == kBadBValue);
  CHECK(bits(with([](ShotParams& p) { p.b = -29.0; })) == kBadBValue);
  CHECK(bits(with([](ShotParams& p) {
          p.a = 40.0;
          p.b = 40.0;
        })) == (kBadAValue | kBadBValue));
  // Both inside |.| < R but outside the disk: c² < 0 sets both bits.
  CHECK(bits(with([](ShotParams& p) {
          p.a = 21.0;
          p.b = 21.0;
        })) == (kBadAValue | kBadBValue));
  CHECK(bits(with([](ShotParams& p) {
          p.a = 20.0;
          p.b = 20.0;
        })) == 0u);
  // b gets +0.001 mm before the test: b = R (in mm) is rejected, b = R − 0.001 mm is not.
  CHECK(bits(with([](ShotParams& p) { p.b = 28.575; })) == kBadBValue);
  CHECK(bits(with([](ShotParams& p) { p.b = 28.574; })) == 0u);
  CHECK(bits(with([](ShotParams& p) { p.a = 28.575; })) == 0u);
  CHECK(kBadAValue == 1u);
  CHECK(kBadBValue == 2u);
}

TEST_CASE("precondition bits are OR-ed together", "[preconditions]") {
  const ShotParams p{30.0, 0.0, 75.0, 400.0, 11.0};
  CHECK(bits(p) == (kBadAValue | kBadThetaValue | kBadPhiValue | kBadVValue));
}

TEST_CASE("CUE_STICK_COLLISION: a ball right behind the cue ball", "[preconditions]") {
  // phi = 90: the tip is at (x, y − c, R + b'), exactly behind the ball (the §8 mirror bug
  // vanishes at 0/90/180/270). A ball 9 cm behind on the axis lies on the cue line.
  const Vec2 cue{0.558, 1.118};
  TableState s = lonelyCue(cue);
  const ShotParams shot{0.0, 0.0, 5.0, 90.0, 2.0};
  CHECK(bits(shot, s) == 0u);
  s.setBall(3, BallState::kStationary, {cue.x, cue.y - 0.09});
  CHECK(bits(shot, s) == kCueStickCollision);
  // 1.5 R to either side is clear of a zero-thickness cue.
  s.setBall(3, BallState::kStationary, {cue.x + 1.5 * R, cue.y - 0.09});
  CHECK(bits(shot, s) == 0u);
  s.setBall(3, BallState::kStationary, {cue.x - 1.5 * R, cue.y - 0.09});
  CHECK(bits(shot, s) == 0u);
  // Balls that are not in play are ignored.
  s.setBall(3, BallState::kPocketedSW, {cue.x, cue.y - 0.09});
  CHECK(bits(shot, s) == 0u);
  CHECK(kCueStickCollision == 128u);
}

TEST_CASE("CUE_STICK_COLLISION replicates the mirrored tip point at phi = 45 and 135",
          "[preconditions]") {
  // §8/§16.3: the cue line is shifted sideways by c·sin 2φ (= R at 45°, −R at 135°) to the right
  // of the direction of travel. A ball 9 cm behind, offset +1.0 R to the right, blocks at 45°;
  // one offset −0.5 R (which a true cue axis would hit) does not. Mirrored at 135°.
  const Vec2 cue{0.558, 1.118};
  for (double phi : {45.0, 135.0}) {
    const Vec2 d{std::cos(spec::rad(phi)), std::sin(spec::rad(phi))};
    const Vec2 right{d.y, -d.x};
    const double sign = phi == 45.0 ? 1.0 : -1.0;
    const ShotParams shot{0.0, 0.0, 5.0, phi, 2.0};
    TableState s = lonelyCue(cue);
    s.setBall(6, BallState::kStationary, cue - d * 0.09 + right * (sign * 1.0 * R));
    CHECK(bits(shot, s) == kCueStickCollision);
    s.setBall(6, BallState::kStationary, cue - d * 0.09 + right * (-sign * 0.5 * R));
    CHECK(bits(shot, s) == 0u);
  }
}

TEST_CASE("CUE_STICK_COLLISION replicates the D-for-sqrt(D) root bug near the butt",
          "[preconditions]") {
  // Level cue (theta = 0) shooting north from near the north cushion, so the butt stays over
  // the table. A ball on the axis whose centre is 1.44 m behind the tip is blocked; at 1.46 m
  // the segment (ending at 1.45 m) still enters the ball (entry at 1.46 − R), but the replicated
  // roots l·q ∓ D with D ≈ R² = 8.2e-4 are both beyond 1.45, so FastFiz lets it pass.
  const Vec2 cue{0.558, 2.15};
  const double c = std::sqrt(R * R - 1e-12);  // b' = 0.001 mm
  const ShotParams shot{0.0, 0.0, 0.0, 90.0, 2.0};
  TableState s = lonelyCue(cue);
  CHECK(bits(shot, s) == 0u);
  s.setBall(9, BallState::kStationary, {cue.x, cue.y - c - 1.44});
  CHECK(bits(shot, s) == kCueStickCollision);
  s.setBall(9, BallState::kStationary, {cue.x, cue.y - c - 1.46});
  CHECK(bits(shot, s) == 0u);
}

TEST_CASE("CUE_STICK_COLLISION: the butt crossing a cushion below the rail height",
          "[preconditions]") {
  // Centre of the table, shooting north: the butt leaves over the S cushion. A level cue is at
  // height R + b' < 0.040005 there; at 5° it is far above.
  CHECK(bits(ShotParams{0.0, 0.0, 0.0, 90.0, 2.0}) == kCueStickCollision);
  CHECK(bits(ShotParams{0.0, 0.0, 5.0, 90.0, 2.0}) == 0u);

  // Break position (0.558, 1.677), phi = 270: the butt crosses the N cushion at distance
  // L − (1.677 + c) from the tip, at height R + b' + dist·tan(θ + 0.001°). Threshold by hand:
  const double dist = spec::L - 1.677 - R;
  const double theta_star =
      std::atan((0.040005 - R - 1e-6) / dist) * 180.0 / spec::kPi - 0.001;  // ≈ 1.2334°
  CHECK(theta_star == Approx(1.2334).epsilon(0).margin(0.001));
  const TableState rack_cue = lonelyCue({0.558, 1.677});
  CHECK(bits(ShotParams{0.0, 0.0, theta_star - 0.01, 270.0, 5.0}, rack_cue) == kCueStickCollision);
  CHECK(bits(ShotParams{0.0, 0.0, theta_star + 0.01, 270.0, 5.0}, rack_cue) == 0u);
  // The client's default break, theta = 5, is fine.
  CHECK(bits(ShotParams{0.0, 0.0, 5.0, 270.0, 10.0}, rack_cue) == 0u);
}

TEST_CASE("simulate rejects failing preconditions before touching the state", "[preconditions]") {
  TableState s = lonelyCue();
  s.setBall(1, BallState::kStationary, {0.3, 0.4});
  const TableState before = s;
  EventLog log;
  const ShotOutcome out = simulateShot(s, ShotParams{0.0, 0.0, 30.0, 45.0, 12.0}, &log);
  CHECK(out.error == ShotError::kInvalidCueParams);
  CHECK(out.precondition_bits == kBadVValue);
  CHECK(spec::sameTable(s, before));
  CHECK(log.empty());
}

TEST_CASE("edge values the spec accepts simulate normally", "[preconditions]") {
  for (const ShotParams& p :
       {ShotParams{0.0, 0.0, 30.0, 45.0, 0.0}, ShotParams{0.0, 0.0, 30.0, 45.0, 10.0},
        ShotParams{0.0, 0.0, 30.0, 360.0, 1.0}, ShotParams{0.0, 0.0, 30.0, -360.0, 1.0},
        ShotParams{0.0, 0.0, 69.999, 10.0, 1.0}}) {
    TableState s = lonelyCue();
    EventLog log;
    const ShotOutcome out = simulateShot(s, p, &log);
    CHECK(out.ok());
    REQUIRE_FALSE(log.empty());
    CHECK(log.front().type == EventType::kCueStrike);
    if (p.v == 0.0) {
      // V = 0: the only event is the strike and the duration is 0 (§6.6).
      CHECK(log.size() == 1);
      CHECK(out.summary.duration == 0.0);
    }
  }
}

TEST_CASE("ball placement: off-table and overlap bits", "[preconditions]") {
  TableState s;
  s.setBall(kCueBall, BallState::kStationary, {0.5, 1.0});
  s.setBall(1, BallState::kStationary, {0.5 + 2.0 * R, 1.0});  // exactly touching
  CHECK(checkBallPlacement(s) == 0u);
  s.setBall(1, BallState::kStationary, {0.5 + 2.0 * R - 1e-6, 1.0});
  CHECK(checkBallPlacement(s) == kBallOverlap);
  s.setBall(1, BallState::kStationary, {R - 1e-6, 1.0});
  CHECK(checkBallPlacement(s) == kBadXValue);
  s.setBall(1, BallState::kStationary, {0.5, spec::L - R + 1e-6});
  CHECK(checkBallPlacement(s) == kBadYValue);
  s.setBall(1, BallState::kPocketedNE, {5.0, 5.0});  // not in play: ignored
  CHECK(checkBallPlacement(s) == 0u);
}
