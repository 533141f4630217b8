// JPool planner part 1 (issue 5 items 1–4): pocket windows, ghost balls, the FastFiz rail law
// and step trees, checked by hand-derived geometry and against the simulator.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <random>

#include "agent/shots/geometry.h"
#include "agent/shots/step_tree.h"
#include "physics/constants.h"
#include "physics/simulator.h"

using namespace ghostball;
using namespace ghostball::agent::shots;
using physics::BallState;
using physics::kBallRadius;
using physics::Pocket;
using physics::Vec2;

namespace {

constexpr double R = kBallRadius;
constexpr double D = physics::kCornerPocketInset;

physics::TableState table(std::initializer_list<std::pair<physics::BallId, Vec2>> balls) {
  physics::TableState t;
  for (const auto& [id, pos] : balls) t.setBall(id, BallState::kStationary, pos);
  return t;
}

const Shot* findShot(const std::vector<Shot>& shots, ShotType type, physics::BallId ball,
                     Pocket pocket) {
  for (const Shot& s : shots) {
    if (s.type == type && s.ball == ball && s.pocket == pocket) return &s;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("shots: a straight-in shot's margin is the pocket's angular width from the ball",
          "[shots]") {
  // Ball 1 on the SW diagonal at (a, a), cue ball further up the diagonal. The SW mouth runs
  // from (R, d) to (d, R) (spec §1): half-length (d − R)/√2, centre ((R + d)/2, (R + d)/2),
  // so seen from the ball it subtends 2·atan(((d − R)/√2) / (√2·(a − (R + d)/2))).
  const double a = 0.4;
  const double c = 0.7;
  const double half_mouth = (D - R) / std::sqrt(2.0);
  const double dist = std::sqrt(2.0) * (a - 0.5 * (R + D));
  const double width = 2.0 * std::atan(half_mouth / dist);
  const auto t = table({{0, {c, c}}, {1, {a, a}}});
  const Obstacles obs = obstaclesOf(t);
  const auto w = pocketWindow({a, a}, Pocket::kSW, obs, ballBit(0) | ballBit(1));
  REQUIRE(w.has_value());
  CHECK(w->width == Approx(width).epsilon(1e-12));
  CHECK(w->marginDegrees() == Approx(physics::radiansToDegrees(width)).epsilon(1e-12));
  CHECK(w->aim() == Approx(-0.75 * physics::kPi).epsilon(1e-12));  // straight down the diagonal

  // The cue ball's margin: the ghost balls at the window's edges are 2R from the object ball
  // at ±width/2 off the diagonal, so the cue sees them under
  // 2·atan(2R·sin(width/2) / (|cue − ball| − 2R·cos(width/2))).
  const double cue_dist = std::sqrt(2.0) * (c - a);
  const double cue_width = 2.0 * std::atan(2.0 * R * std::sin(0.5 * width) /
                                           (cue_dist - 2.0 * R * std::cos(0.5 * width)));
  ShotGenerator gen;
  ShotOptions plain;
  plain.cushion_assist = false;  // the bare mouth, as derived above
  const auto& shots = gen.generate(t, plain);
  const Shot* direct = findShot(shots, ShotType::kDirect, 1, Pocket::kSW);
  REQUIRE(direct != nullptr);
  CHECK(direct->margin_deg == Approx(physics::radiansToDegrees(cue_width)).epsilon(1e-9));
  CHECK(direct->phi_deg == Approx(225.0).epsilon(1e-9));
  CHECK(shots.front().margin_deg == Approx(direct->margin_deg));  // the easiest shot
  // The step tree: cue strike → strike 1 → pocket SW, with the pocket window on the last step.
  const Step& root = gen.step(direct->root);
  CHECK(root.type == StepType::kCueStrike);
  const Step& strike = gen.step(root.next);
  CHECK(strike.type == StepType::kStrike);
  CHECK(strike.other == 1);
  const Step& pocket = gen.step(strike.next);
  CHECK(pocket.type == StepType::kPocket);
  CHECK(pocket.window.width == Approx(width).epsilon(1e-12));
  CHECK(pocket.next == -1);
  // Sorted easiest first.
  for (std::size_t i = 1; i < shots.size(); ++i) {
    CHECK(shots[i - 1].margin_deg >= shots[i].margin_deg);
  }
}

TEST_CASE("shots: a ball in the path removes the direct shot and leaves a kick or a bank",
          "[shots]") {
  ShotGenerator gen;
  SECTION("in the cue ball's path: a kick remains") {
    const auto t = table({{0, {0.7, 0.7}}, {1, {0.4, 0.4}}, {2, {0.55, 0.55}}});
    const auto& shots = gen.generate(t, ShotOptions{});
    CHECK(findShot(shots, ShotType::kDirect, 1, Pocket::kSW) == nullptr);
    CHECK(findShot(shots, ShotType::kKick, 1, Pocket::kSW) != nullptr);
  }
  SECTION("in the object ball's path: a bank remains") {
    // Ball 1 cut into SW from above; ball 2 sits on its line to the mouth. Off the east
    // cushion the ball returns to SW on a line that clears ball 2.
    const auto open = table({{0, {0.7, 1.0}}, {1, {0.8, 0.5}}});
    CHECK(findShot(gen.generate(open, ShotOptions{}), ShotType::kDirect, 1, Pocket::kSW) !=
          nullptr);
    const auto t = table({{0, {0.7, 1.0}}, {1, {0.8, 0.5}}, {2, {0.45, 0.29}}});
    const Obstacles obs = obstaclesOf(t);
    CHECK_FALSE(pocketWindow({0.8, 0.5}, Pocket::kSW, obs, ballBit(0) | ballBit(1)));
    const auto& shots = gen.generate(t, ShotOptions{});
    CHECK(findShot(shots, ShotType::kDirect, 1, Pocket::kSW) == nullptr);
    const Shot* bank = findShot(shots, ShotType::kBank, 1, Pocket::kSW);
    REQUIRE(bank != nullptr);
    // cue strike → strike 1 → rail (east) → pocket.
    const Step& rail = gen.step(gen.step(gen.step(bank->root).next).next);
    CHECK(rail.type == StepType::kRail);
    CHECK(rail.cushion == Cushion::kEast);
    CHECK(gen.step(rail.next).type == StepType::kPocket);
  }
  SECTION("the direct flag drops cushions") {
    const auto t = table({{0, {0.7, 0.7}}, {1, {0.4, 0.4}}, {2, {0.55, 0.55}}});
    ShotOptions o;
    o.direct = true;
    for (const Shot& s : gen.generate(t, o)) {
      CHECK(s.cue_rails == 0);
      CHECK(s.object_rails == 0);
    }
  }
}

TEST_CASE("shots: a pulk rates easier than an ordinary combination", "[shots]") {
  // Ball 1 on the SW diagonal; ball 2 behind it on the same line, frozen (0.5 mm gap) or 0.2 m
  // away. The frozen pair sends ball 1 down the line whatever the direction ball 2 is hit in.
  const Vec2 cue{0.9, 0.5};
  const Vec2 one{0.3, 0.3};
  const double frozen = 0.3 + (2.0 * R + 0.0005) / std::sqrt(2.0);
  ShotGenerator gen;
  const auto& pulks = gen.generate(table({{0, cue}, {1, one}, {2, {frozen, frozen}}}), {});
  const Shot* pulk = findShot(pulks, ShotType::kPulk, 1, Pocket::kSW);
  REQUIRE(pulk != nullptr);
  CHECK(pulk->first == 2);
  const double pulk_margin = pulk->margin_deg;
  const auto& combos = gen.generate(table({{0, cue}, {1, one}, {2, {0.45, 0.45}}}), {});
  const Shot* combo = findShot(combos, ShotType::kCombination, 1, Pocket::kSW);
  REQUIRE(combo != nullptr);
  CHECK(combo->first == 2);
  CHECK(pulk_margin > 3.0 * combo->margin_deg);
  CHECK(findShot(combos, ShotType::kPulk, 1, Pocket::kSW) == nullptr);
}

TEST_CASE("shots: a kiss shot deflects the cue ball along the stop-ball line", "[shots]") {
  // The cue ball cannot see ball 1's ghost directly (ball 3 is in the way) but can kiss ball 2
  // onto it.
  const auto t = table({{0, {0.2, 1.0}}, {1, {0.6, 0.5}}, {2, {0.5, 1.0}}, {3, {0.35, 0.8}}});
  ShotGenerator gen;
  const auto& shots = gen.generate(t, {});
  const Shot* kiss = nullptr;
  for (const Shot& s : shots) {
    if (s.type == ShotType::kKiss && s.ball == 1 && s.first == 2) kiss = &s;
  }
  REQUIRE(kiss != nullptr);
  const Step& k = gen.step(gen.step(kiss->root).next);
  REQUIRE(k.type == StepType::kKiss);
  CHECK(k.other == 2);
  const Step& strike = gen.step(k.next);
  REQUIRE(strike.type == StepType::kStrike);
  // The contact is 2R from ball 2 and the cue ball leaves it perpendicular to the centre line.
  const Vec2 contact = k.target_first;
  CHECK(norm(contact - Vec2{0.5, 1.0}) == Approx(2.0 * R));
  CHECK(dot(strike.target_first - contact, Vec2{0.5, 1.0} - contact) == Approx(0.0).margin(1e-9));
}

TEST_CASE("shots: a corner pocket's window widens over its cushions, as the simulator agrees",
          "[shots]") {
  // The cue ball itself is the ball, shot from (0.4, 0.25) into SW with a = b = 0 and
  // θ = 5° (hardly any swerve; θ = 0 trips FastFiz's cue-stick test). The window's south side
  // extends along the south cushion as far as the rail law (not a mirror) still drops it.
  const Vec2 ball{0.4, 0.25};
  const auto t = table({{0, ball}});
  const Obstacles obs = obstaclesOf(t);
  const auto bare = pocketWindow(ball, Pocket::kSW, obs, ballBit(0));
  const auto wide = pocketWindow(ball, Pocket::kSW, obs, ballBit(0), 1e-6, true);
  REQUIRE(bare.has_value());
  REQUIRE(wide.has_value());
  CHECK(wide->width > 1.3 * bare->width);
  auto dropsInSW = [&](double angle) {
    physics::TableState post = t;
    double phi = physics::radiansToDegrees(wrapAngle(angle));
    if (phi < 0.0) phi += 360.0;
    const auto out = physics::simulateShot(post, physics::ShotParams{0.0, 0.0, 5.0, phi, 1.5});
    REQUIRE(out.ok());
    return out.summary.num_pocketed == 1 && out.summary.pocketed[0].ball == 0 &&
           out.summary.pocketed[0].pocket == Pocket::kSW;
  };
  // Inside the widened window it drops (in the bare part and in the cushion part); well past
  // either edge it does not.
  for (double f : {0.05, 0.3, 0.5, 0.7, 0.95}) CHECK(dropsInSW(wide->right + f * wide->width));
  CHECK_FALSE(dropsInSW(wide->right - 0.3 * wide->width));
  CHECK_FALSE(dropsInSW(wide->left() + 0.3 * wide->width));
}

TEST_CASE("shots: a partly blocked pocket window is narrowed, not closed", "[shots]") {
  // A blocker just off the line to the SW mouth cuts one side of the window.
  const Vec2 ball{0.4, 0.4};
  const auto open = table({{1, ball}});
  const auto full = pocketWindow(ball, Pocket::kSW, obstaclesOf(open), ballBit(1));
  REQUIRE(full.has_value());
  const auto blocked = table({{1, ball}, {2, {0.296, 0.204}}});
  const auto narrow = pocketWindow(ball, Pocket::kSW, obstaclesOf(blocked), ballBit(1));
  REQUIRE(narrow.has_value());
  CHECK(narrow->width < full->width);
  CHECK(narrow->width > 0.1 * full->width);
}

TEST_CASE("shots: ghost balls, cut angles and the thin-cut limit", "[shots]") {
  CHECK(ghostBall({0.5, 0.5}, {0.0, -3.0}).x == Approx(0.5));
  CHECK(ghostBall({0.5, 0.5}, {0.0, -3.0}).y == Approx(0.5 + 2.0 * R));
  CHECK(cutAngle({1.0, 0.0}, {1.0, 1.0}) == Approx(0.25 * physics::kPi));
  // A window of object directions from a straight shot (0°) to a 100° cut: the part beyond
  // the 80° limit is rotated away, the rest kept.
  Obstacles none;
  const AngleWindow object{physics::degreesToRadians(-50.0), physics::degreesToRadians(150.0)};
  const auto sw =
      strikeWindow({0.0, 0.0}, {1.0, 0.0}, object, none, 0, physics::degreesToRadians(80.0));
  REQUIRE(sw.has_value());
  CHECK(sw->object.width < object.width);
  CHECK(sw->object.width > physics::degreesToRadians(100.0));
  // Kiss: the kissing ball leaves perpendicular to the line of centres.
  const Vec2 k = kissDeflection({1.0, 0.0}, {0.0, 0.0}, {2.0 * R, 2.0 * R});
  CHECK(dot(k, Vec2{1.0, 1.0}) == Approx(0.0).margin(1e-12));
  CHECK(k.x > 0.0);
}

TEST_CASE("shots: cushion aiming uses FastFiz's rail law, not a mirror", "[shots]") {
  const Vec2 from{0.3, 1.5};
  const Vec2 to{0.8, 1.9};
  const auto c = railContact(from, to, Cushion::kEast);
  REQUIRE(c.has_value());
  CHECK(c->x == Approx(physics::kTableWidth - R));
  const Vec2 out = railRebound(*c - from, Cushion::kEast);
  const Vec2 want = to - *c;
  CHECK(out.x * want.y - out.y * want.x == Approx(0.0).margin(1e-12));  // parallel
  CHECK(dot(out, want) > 0.0);
  CHECK(out.x == Approx(-0.6 * (c->x - from.x)));
  CHECK(out.y == Approx(0.9 * (c->y - from.y)));
  // A mirror would touch where the angles of incidence and reflection are equal.
  const double h_from = physics::kTableWidth - R - from.x;
  const double h_to = physics::kTableWidth - R - to.x;
  const double mirror_y = (to.y * h_from + h_to * from.y) / (h_from + h_to);
  CHECK(std::abs(c->y - mirror_y) > 0.01);
  // No contact in a pocket mouth.
  CHECK_FALSE(railContact({0.5, 1.0}, {0.5, 1.236}, Cushion::kWest).has_value());
}

TEST_CASE("shots: naive parameters pocket generated direct and bank shots in the simulator",
          "[shots]") {
  // Thesis eq. 3.61's naive shot: a = b = 0, θ = 25°, V0 = 4.5 m/s along the cue ball's aim.
  // Geometry ignores throw, the θ = 25° swerve and the sliding curve after a cushion, so not
  // every shot drops; direct shots are the easiest model and must drop more often than not.
  constexpr int kPositions = 200;
  constexpr int kPerType = 4;  // the easiest few of each type per position
  std::array<int, kShotTypes> tried{};
  std::array<int, kShotTypes> made{};
  physics::Simulator sim;
  ShotGenerator gen;
  for (int i = 0; i < kPositions; ++i) {
    const auto t = randomTable(static_cast<std::uint64_t>(77 + i), 3 + i % 10);
    std::array<int, kShotTypes> taken{};
    for (const Shot& s : gen.generate(t, ShotOptions{})) {
      const auto k = static_cast<std::size_t>(s.type);
      if (taken[k] >= kPerType) continue;
      ++taken[k];
      ++tried[k];
      physics::TableState post = t;
      const auto out = sim.simulate(post, physics::ShotParams{0.0, 0.0, 25.0, s.phi_deg, 4.5});
      if (!out.ok()) continue;
      for (int p = 0; p < out.summary.num_pocketed; ++p) {
        const auto& pb = out.summary.pocketed[static_cast<std::size_t>(p)];
        if (pb.ball == s.ball && pb.pocket == s.pocket) ++made[k];
      }
    }
  }
  for (std::size_t k = 0; k < tried.size(); ++k) {
    if (tried[k] == 0) continue;
    std::printf("shots naive pocketing: %-12s %4d / %4d = %.3f\n",
                shotTypeName(static_cast<ShotType>(k)), made[k], tried[k],
                static_cast<double>(made[k]) / tried[k]);
  }
  const auto direct = static_cast<std::size_t>(ShotType::kDirect);
  const auto bank = static_cast<std::size_t>(ShotType::kBank);
  REQUIRE(tried[direct] > 200);
  REQUIRE(tried[bank] > 50);
  CHECK(made[direct] > tried[direct] / 2);
}

TEST_CASE("pocket windows: the wedge test that skips the angles never drops a blocking ball",
          "[agent][shots]") {
  // blockedPart rejects an obstacle wholly beyond either edge of the wedge before it computes any
  // angle. Against the angles alone (the part of [right, right + width] within asin(2R / dist)
  // of the obstacle's direction) on random balls, pockets and obstacles, it must agree exactly.
  std::mt19937_64 rng(20261225);
  const double w = physics::kTableWidth, l = physics::kTableLength;
  std::uniform_real_distribution<double> x(R, w - R), y(R, l - R), coin(0.0, 1.0);
  int blocked = 0, skipped = 0;
  for (int i = 0; i < 200000; ++i) {
    const Vec2 ball{x(rng), y(rng)};
    const auto pocket = static_cast<Pocket>(i % 6);
    const auto wedge = pocketWedge(ball, pocket, coin(rng) < 0.5);
    if (!wedge) continue;
    // Near the ball half the time, where the wedge's edges decide.
    const Vec2 obstacle = coin(rng) < 0.5
                              ? Vec2{x(rng), y(rng)}
                              : ball + Vec2{0.3 * coin(rng) - 0.15, 0.3 * coin(rng) - 0.15};
    const Vec2 rel = obstacle - ball;
    const double dist = physics::norm(rel);
    std::optional<BlockedPart> angles;
    if (dist - 2.0 * R <= wedge->reach) {
      const double half = dist <= 2.0 * R ? 0.5 * std::numbers::pi : std::asin(2.0 * R / dist);
      const double at = wrapAngle(std::atan2(rel.y, rel.x) - wedge->full.right);
      const double lo = std::max(0.0, at - half), hi = std::min(wedge->full.width, at + half);
      if (lo < hi)
        angles = BlockedPart{lo, hi};
      else
        ++skipped;
    }
    const auto part = blockedPart(*wedge, ball, obstacle);
    REQUIRE(part.has_value() == angles.has_value());
    if (part) {
      ++blocked;
      CHECK(part->lo == angles->lo);
      CHECK(part->hi == angles->hi);
    }
  }
  // Both kinds occur often enough for the comparison to mean something.
  CHECK(blocked > 10000);
  CHECK(skipped > 10000);
}
