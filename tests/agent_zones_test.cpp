// JPool planner part 1 (issue 5 item 5): shape zones (thesis §2.3.2), the cue path of a simulated
// shot and its crossing zones (§2.3.3).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "agent/position/crossing_zones.h"
#include "agent/position/cue_path.h"
#include "agent/position/pixel_rating.h"
#include "agent/position/shape_zones.h"
#include "agent/shots/step_tree.h"
#include "cli/analyze.h"
#include "physics/constants.h"
#include "physics/rng.h"
#include "physics/simulator.h"
#include "process_support.h"
#include "rules/game_codec.h"

using namespace ghostball;
using namespace ghostball::agent;
using physics::BallState;
using physics::Pocket;
using physics::Vec2;
using position::ConvexPolygon;
using position::ShapeZone;

namespace {

constexpr double R = physics::kBallRadius;
constexpr double W = physics::kTableWidth;
constexpr double L = physics::kTableLength;
constexpr double kTol = 1e-9;  // m

double segmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = normSquared(ab);
  const double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + ab * t));
}

// On the cue ball's side of every cushion line and corner pocket mouth (spec §1), checked
// against the mouths themselves rather than the library's playable octagon.
bool onTable(Vec2 p) {
  if (p.x < R - kTol || p.x > W - R + kTol || p.y < R - kTol || p.y > L - R + kTol) return false;
  const Vec2 middle{0.5 * W, 0.5 * L};
  for (const shots::PocketMouth& m : shots::pocketMouths()) {
    const Vec2 e = m.second - m.first;
    const double side_mid = position::cross(e, middle - m.first);
    const double side_p = position::cross(e, p - m.first) / norm(e);
    if (side_mid > 0.0 ? side_p < -kTol : side_p > kTol) return false;
  }
  return true;
}

Vec2 polar(double deg, double len) {
  const double a = physics::degreesToRadians(deg);
  return {len * std::cos(a), len * std::sin(a)};
}

ConvexPolygon square(Vec2 lo, Vec2 hi) {
  ConvexPolygon p;
  p.push(lo);
  p.push({hi.x, lo.y});
  p.push(hi);
  p.push({lo.x, hi.y});
  return p;
}

ShapeZone handZone(Vec2 lo, Vec2 hi, float rating, physics::BallId ball) {
  ShapeZone z;
  z.polygon = square(lo, hi);
  z.lo = lo;
  z.hi = hi;
  z.centre = z.polygon.centroid();
  z.area = z.polygon.area();
  z.rating = rating;
  z.ball = ball;
  z.pocket = Pocket::kNE;
  return z;
}

// Ball 1 alone on the south-west corner pocket's diagonal: its zone lies at 45° behind it.
physics::TableState diagonalTable() {
  physics::TableState t;
  t.setBall(0, BallState::kStationary, {0.9, 2.0});
  t.setBall(1, BallState::kStationary, {0.5, 0.5});
  return t;
}

double zoneArea(const position::ShapeZones& zones, Pocket pocket) {
  double a = 0.0;
  for (const ShapeZone& z : zones.zones()) a += z.pocket == pocket ? z.area : 0.0;
  return a;
}

bool inAnyZone(const position::ShapeZones& zones, Pocket pocket, Vec2 p) {
  for (const ShapeZone& z : zones.zones()) {
    if (z.pocket == pocket && z.polygon.contains(p)) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("zones: shape zones never extend off the table or through a ball", "[agent][zones]") {
  position::ShapeZones zones;
  std::size_t checked = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const physics::TableState t = shots::randomTable(seed, 3 + static_cast<int>(seed % 13));
    position::ShapeZoneOptions options;
    options.pocketable = seed % 2 == 0 ? 0xFEu : 0xFE00u;
    options.min_rating = 0.0;  // every piece, however poor
    options.min_area = 0.0;
    zones.compute(t, options);
    for (const ShapeZone& z : zones.zones()) {
      const ConvexPolygon& p = z.polygon;
      REQUIRE(p.count >= 3);
      CHECK(z.area > 0.0);
      for (int i = 0; i < p.count; ++i) {
        const Vec2 a = p[i];
        const Vec2 b = p[(i + 1) % p.count];
        CHECK(onTable(a));
        // Convex and counter-clockwise: every other vertex on the left of each edge.
        for (int k = 0; k < p.count; ++k) CHECK(position::cross(b - a, p[k] - a) >= -1e-12);
        for (const physics::Ball& ball : t) {
          if (ball.id == physics::kCueBall || !physics::isInPlay(ball.state)) continue;
          CHECK(segmentDistance(ball.pos, a, b) >= 2.0 * R - kTol);
        }
      }
      ++checked;
    }
  }
  CHECK(checked > 5000);
}

TEST_CASE("zones: a straight-in zone lies behind the ball, best on the pocket line",
          "[agent][zones]") {
  position::ShapeZones zones;
  position::ShapeZoneOptions options;
  options.pocketable = 0x2u;
  options.min_rating = 0.0;
  zones.compute(diagonalTable(), options);
  const Vec2 ball{0.5, 0.5};
  const Vec2 back = polar(45.0, 1.0);  // away from the SW pocket
  std::vector<const ShapeZone*> sw;
  for (const ShapeZone& z : zones.zones()) {
    CHECK(z.ball == 1);
    if (z.pocket == Pocket::kSW) sw.push_back(&z);
  }
  REQUIRE(sw.size() == 36);  // 6 rings × 6 sectors, nothing clipped or cut away
  for (const ShapeZone* z : sw) {
    for (int i = 0; i < z->polygon.count; ++i) {
      const Vec2 d = z->polygon[i] - ball;
      // Within ±45° of the line extended backwards from the ghost ball (2R behind the ball), at
      // most 60 cm from it.
      const Vec2 from_ghost = d - back * (2.0 * R);
      CHECK(dot(from_ghost, back) >= norm(from_ghost) * std::cos(physics::kPi / 4.0) - 1e-9);
      CHECK(norm(from_ghost) <= 0.60 + 1e-9);
    }
  }
  // The margin on each ring is best on the pocket line and falls towards the ±45° edges (cut
  // shots see a narrower window); each sector's nearest cell beats its farthest one. Ratings
  // follow but saturate at 1 for easy shots.
  const auto at = [&](int ring, int sector) -> const ShapeZone& {
    for (const ShapeZone* z : sw) {
      if (z->ring == ring && z->sector == sector) return *z;
    }
    FAIL("no cell " << ring << " " << sector);
    return *sw.front();
  };
  for (int ring = 0; ring < 6; ++ring) {
    for (int sector = 0; sector < 6; ++sector) CHECK(at(ring, sector).ball == 1);
    CHECK(at(ring, 2).margin_deg > at(ring, 1).margin_deg);
    CHECK(at(ring, 1).margin_deg > at(ring, 0).margin_deg);
    CHECK(at(ring, 3).margin_deg > at(ring, 4).margin_deg);
    CHECK(at(ring, 4).margin_deg > at(ring, 5).margin_deg);
    CHECK(at(ring, 2).rating >= at(ring, 0).rating);
    if (ring > 0) CHECK(at(ring, 2).margin_deg < at(ring - 1, 2).margin_deg);
  }
  // The rating at a point follows the zones: on the line behind the ball, not in front of it.
  CHECK(zones.ratingAt(ball + back * 0.3) > 0.0);
  CHECK(inAnyZone(zones, Pocket::kSW, ball + back * 0.3));
  CHECK_FALSE(inAnyZone(zones, Pocket::kSW, ball - back * 0.2));
  CHECK_FALSE(inAnyZone(zones, Pocket::kSW, ball + polar(45.0 + 60.0, 0.3)));
}

TEST_CASE("zones: a blocker ball cuts its disc and the shadow behind it out of the zone",
          "[agent][zones]") {
  position::ShapeZoneOptions options;
  options.pocketable = 0x2u;
  options.min_rating = 0.0;
  const Vec2 ball{0.5, 0.5};
  const Vec2 back = polar(45.0, 1.0);
  const Vec2 ghost = ball + back * (2.0 * R);
  const Vec2 blocker = ghost + back * 0.30;
  position::ShapeZones free_zones, cut_zones;
  physics::TableState t = diagonalTable();
  free_zones.compute(t, options);
  t.setBall(2, BallState::kStationary, blocker);
  cut_zones.compute(t, options);

  const Vec2 shadow = ghost + back * 0.45;        // behind the blocker seen from the ghost ball
  const Vec2 beside = ghost + polar(75.0, 0.30);  // 30° off the line, clear of the blocker
  REQUIRE(inAnyZone(free_zones, Pocket::kSW, blocker));
  REQUIRE(inAnyZone(free_zones, Pocket::kSW, shadow));
  CHECK_FALSE(inAnyZone(cut_zones, Pocket::kSW, shadow));
  CHECK(inAnyZone(cut_zones, Pocket::kSW, beside));
  for (int k = 0; k < 72; ++k) {  // the blocker's 2R disc (a cue ball there would overlap it)
    CHECK_FALSE(inAnyZone(cut_zones, Pocket::kSW, blocker + polar(5.0 * k, 2.0 * R - 1e-6)));
  }
  CHECK_FALSE(inAnyZone(cut_zones, Pocket::kSW, blocker));
  // At least the disc and the shadow strip behind it (4R wide, to the grid's end) are gone.
  const double lost = zoneArea(free_zones, Pocket::kSW) - zoneArea(cut_zones, Pocket::kSW);
  CHECK(lost > physics::kPi * 4.0 * R * R + 4.0 * R * (0.60 - 0.30));
}

TEST_CASE("zones: every zone's centre has the direct shot its tag names", "[agent][zones]") {
  position::ShapeZones zones;
  position::ShapeZoneOptions options;
  options.pocketable = 0xFEu;
  shots::ShotGenerator gen;
  shots::ShotOptions so;
  so.direct = true;
  so.depth = 1;
  so.cushion_assist = false;
  so.pocketable = so.first_hit = options.pocketable;
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    physics::TableState t = shots::randomTable(seed, 15);
    zones.compute(t, options);
    for (std::size_t i = 0; i < zones.zones().size(); i += 7) {
      const ShapeZone& z = zones.zones()[i];
      t.setBall(physics::kCueBall, BallState::kStationary, z.centre);
      double margin = -1.0;
      for (const shots::Shot& s : gen.generate(t, so)) {
        if (s.ball == z.ball && s.pocket == z.pocket) margin = s.margin_deg;
      }
      CHECK(margin > 0.0);
      CHECK(zones.pointRating(z.ball, z.pocket, z.centre) ==
            Approx(position::marginRating(margin, options.aim_sigma_deg)).margin(1e-6));
      ++compared;
    }
  }
  CHECK(compared > 200);
}

TEST_CASE("zones: the ball-in-hand placement lies in a zone and beats random spots",
          "[agent][zones]") {
  position::ShapeZones zones;
  position::ShapeZoneOptions options;
  options.pocketable = 0xFEu;
  position::PixelOptions po;
  po.pocketable = options.pocketable;
  position::PixelRater rater;
  physics::Rng rng(5);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const physics::TableState t = shots::randomTable(seed, 15);
    zones.compute(t, options);
    rater.reset(t, po);
    const auto p = zones.placement();
    REQUIRE(p.has_value());
    const ShapeZone& z = zones.zones()[static_cast<std::size_t>(p->zone)];
    CHECK(z.polygon.contains(p->point));
    CHECK(onTable(p->point));
    for (const physics::Ball& b : t) {
      if (b.id != physics::kCueBall) CHECK(norm(b.pos - p->point) > 2.0 * R);
    }
    // The direct shot from there (the pixel rater, independent of the zones) is at least as
    // easy as from 95 % of random free spots.
    const double placed = rater.rate(p->point).margin_deg;
    std::vector<double> random;
    while (random.size() < 200) {
      const Vec2 q{R + rng.uniform() * (W - 2.0 * R), R + rng.uniform() * (L - 2.0 * R)};
      bool free = onTable(q);
      for (const physics::Ball& b : t) {
        if (b.id != physics::kCueBall && norm(b.pos - q) < 2.0 * R) free = false;
      }
      if (!free) continue;
      random.push_back(rater.rate(q).margin_deg);
      CHECK(zones.ratingAt(q) <= zones.ratingAt(p->point));
    }
    std::sort(random.begin(), random.end());
    CHECK(placed >= random[190]);
  }
}

TEST_CASE("crossing zones: a path through a zone gives one rhombus at the crossing",
          "[agent][zones]") {
  const std::vector<ShapeZone> shape = {handZone({0.4, 1.0}, {0.6, 1.2}, 0.8f, 1)};
  // A straight path up x = 0.5, split into points inside the zone as a sampled path is.
  const std::vector<Vec2> path = {{0.5, 0.8}, {0.5, 1.05}, {0.5, 1.15}, {0.5, 1.5}};
  position::CrossingOptions options;
  position::CrossingZones cz;
  cz.compute(path, shape, options);
  REQUIRE(cz.allRhombi().size() == 1);
  REQUIRE(cz.zones().size() == 1);
  const position::Rhombus& r = cz.rhombi()[0];
  CHECK(r.entry.x == Approx(0.5));
  CHECK(r.entry.y == Approx(1.0));
  CHECK(r.exit.y == Approx(1.2));
  CHECK(r.s_entry == Approx(0.2));
  CHECK(r.s_exit == Approx(0.4));
  const double half = R + 0.3 * std::tan(physics::degreesToRadians(options.spread_deg));
  CHECK(r.half_width == Approx(half));
  CHECK(r.polygon.contains({0.5 + 0.99 * half, 1.1}));
  CHECK_FALSE(r.polygon.contains({0.5 + 1.01 * half, 1.1}));
  const position::CrossingZone& z = cz.zones()[0];
  CHECK(z.s_centre == Approx(0.3));
  CHECK(z.centre.y == Approx(1.1));
  CHECK(z.rating == Approx(0.8));
  CHECK(z.area == Approx(0.2 * half));
  CHECK(z.balls == shots::ballBit(1));
  CHECK(cz.zoneAt({0.5, 1.1}) == 0);
  CHECK(cz.zoneAt({0.5, 0.9}) == -1);

  // The shot moves ball 1: its zone is not aimed for.
  options.exclude = shots::ballBit(1);
  cz.compute(path, shape, options);
  CHECK(cz.allRhombi().empty());
  // A path that leaves and comes back crosses twice.
  options.exclude = 0;
  const std::vector<Vec2> twice = {{0.5, 0.8}, {0.5, 1.1}, {0.3, 1.1}, {0.55, 1.1}, {0.55, 0.8}};
  cz.compute(twice, shape, options);
  CHECK(cz.allRhombi().size() == 2);
  // Below the threshold: crossed, not kept.
  const std::vector<ShapeZone> poor = {handZone({0.4, 1.0}, {0.6, 1.2}, 0.35f, 1)};
  cz.compute(path, poor, options);
  CHECK(cz.allRhombi().size() == 1);
  CHECK(cz.zones().empty());
}

TEST_CASE("crossing zones: overlapping crossings merge when similarly rated", "[agent][zones]") {
  const std::vector<Vec2> path = {{0.5, 0.8}, {0.5, 1.6}};
  position::CrossingOptions options;
  position::CrossingZones cz;
  // Two zones the path crosses on overlapping stretches: s 0.2–0.4 and 0.3–0.5.
  const auto pair = [](float a, float b) {
    return std::vector<ShapeZone>{handZone({0.4, 1.0}, {0.6, 1.2}, a, 1),
                                  handZone({0.45, 1.1}, {0.65, 1.3}, b, 7)};
  };
  cz.compute(path, pair(0.8f, 0.7f), options);  // 0.1 apart ≤ 30 % of 0.8
  REQUIRE(cz.allRhombi().size() == 2);
  REQUIRE(cz.zones().size() == 1);
  const position::CrossingZone& z = cz.zones()[0];
  CHECK(z.count == 2);
  CHECK(z.rating == Approx(0.75));
  CHECK(z.s_begin == Approx(0.2));
  CHECK(z.s_end == Approx(0.5));
  CHECK(z.s_centre == Approx(0.35));
  CHECK(z.balls == (shots::ballBit(1) | shots::ballBit(7)));
  // The union's area, by counting points of a 1 mm grid inside either rhombus.
  int inside = 0;
  for (double x = 0.40; x < 0.60; x += 0.001) {
    for (double y = 0.95; y < 1.35; y += 0.001) inside += cz.contains(z, {x, y}) ? 1 : 0;
  }
  CHECK(z.area == Approx(inside * 1e-6).epsilon(0.02));
  CHECK(z.area < cz.rhombi()[0].area + cz.rhombi()[1].area);

  cz.compute(path, pair(0.8f, 0.5f), options);  // 0.3 apart > 30 % of 0.8
  CHECK(cz.zones().size() == 2);
  // Similar ratings but apart along the path: no overlap, no merge.
  const std::vector<ShapeZone> apart = {handZone({0.4, 1.0}, {0.6, 1.1}, 0.8f, 1),
                                        handZone({0.4, 1.3}, {0.6, 1.4}, 0.8f, 7)};
  cz.compute(path, apart, options);
  CHECK(cz.zones().size() == 2);
  // Neighbouring cells of one grid touch on the path: one zone.
  const std::vector<ShapeZone> touching = {handZone({0.4, 1.0}, {0.6, 1.1}, 0.8f, 1),
                                           handZone({0.4, 1.1}, {0.6, 1.2}, 0.9f, 1)};
  cz.compute(path, touching, options);
  CHECK(cz.allRhombi().size() == 2);
  CHECK(cz.zones().size() == 1);
}

TEST_CASE("cue path: a simulated shot's polyline follows the cue ball", "[agent][zones]") {
  physics::TableState t;
  t.setBall(0, BallState::kStationary, {0.5, 0.5});
  t.setBall(1, BallState::kStationary, {0.52, 1.0});
  physics::TableState post = t;
  physics::Simulator sim;
  physics::EventLog log;
  // Straight up the table into a thin-ish cut: the cue ball is deflected and runs on.
  REQUIRE(sim.simulate(post, {0.0, 0.0, 5.0, 90.0, 1.2}, &log).ok());
  position::CuePath path;
  position::cuePathFromLog(log, path, 0.01);
  REQUIRE(path.points.size() > 10);
  CHECK(path.points.front() == Vec2{0.5, 0.5});
  CHECK_FALSE(path.pocketed);
  REQUIRE(path.first_contact > 0);
  const auto contact_index = static_cast<std::size_t>(path.first_contact);
  const Vec2 contact = path.points[contact_index];
  // Touching ball 1 where a straight path up x = 0.5 first comes 2R from it.
  CHECK(contact.x == Approx(0.5).margin(1e-9));
  CHECK(contact.y == Approx(1.0 - std::sqrt(4.0 * R * R - 0.02 * 0.02)).margin(1e-6));
  const Vec2 rest = post.find(physics::kCueBall)->pos;
  CHECK(norm(path.points.back() - rest) < 1e-9);
  CHECK(norm(rest - contact) > 0.1);  // it ran on after the contact
  for (std::size_t i = 1; i < path.points.size(); ++i) {
    if (i <= contact_index) CHECK(path.points[i].x == Approx(0.5).margin(1e-9));
    CHECK(norm(path.points[i] - path.points[i - 1]) <= 0.01 + 1e-9);
    CHECK(onTable(path.points[i]));
  }
  const std::vector<Vec2> tail = position::afterFirstContact(path);
  CHECK(tail.size() == path.points.size() - contact_index);
  CHECK(tail.front() == contact);
}

TEST_CASE("shots: the both step's branch follows the simulated cue ball after its strike",
          "[agent][zones][shots]") {
  physics::TableState t;
  t.setBall(0, BallState::kStationary, {0.3, 0.6});
  t.setBall(1, BallState::kStationary, {0.55, 1.2});
  shots::ShotGenerator gen;
  shots::ShotOptions so;
  so.direct = true;
  so.depth = 1;
  so.pocketable = so.first_hit = shots::ballBit(1);
  const auto& list = gen.generate(t, so);
  REQUIRE(list.size() >= 2);
  physics::TableState post = t;
  physics::Simulator sim;
  physics::EventLog log;
  // A strong naive shot (thesis eq. 3.61) so that the cue ball meets cushions afterwards.
  REQUIRE(sim.simulate(post, {0.0, 0.0, 25.0, list[0].phi_deg, 4.5}, &log).ok());
  const std::int32_t branch = gen.addBranch(0, log);
  REQUIRE(branch >= 0);

  const shots::Step& root = gen.step(list[0].root);
  const shots::Step& strike = gen.step(root.next);
  CHECK(strike.type == shots::StepType::kBoth);
  CHECK(strike.branch == branch);
  CHECK(strike.other == 1);
  CHECK(gen.step(strike.next).type == shots::StepType::kPocket);  // the main line goes on
  // Another shot keeps its plain strike.
  CHECK(gen.step(gen.step(list[1].root).next).type == shots::StepType::kStrike);

  // The cue ball's contacts after its first ball collision, read from the log here.
  std::vector<Vec2> expected;
  bool struck = false;
  Vec2 contact;
  for (const physics::Event& e : log) {
    const bool mine = e.ball1 == physics::kCueBall ||
                      (e.type == physics::EventType::kBallCollision && e.ball2 == 0);
    if (!mine) continue;
    const Vec2 at = (e.ball1 == physics::kCueBall ? e.ball1_after : e.ball2_after).pos;
    if (!struck) {
      if (e.type == physics::EventType::kBallCollision) contact = at;
      struck = e.type == physics::EventType::kBallCollision;
      continue;
    }
    if (e.type == physics::EventType::kRailCollision ||
        e.type == physics::EventType::kBallCollision || e.type == physics::EventType::kPocketed) {
      expected.push_back(at);
    }
  }
  REQUIRE(expected.size() >= 1);
  CHECK(norm(contact - Vec2{0.55, 1.2}) == Approx(2.0 * R).margin(1e-6));
  std::size_t n = 0;
  Vec2 from = contact;
  for (std::int32_t i = branch; i >= 0; i = gen.step(i).next, ++n) {
    const shots::Step& s = gen.step(i);
    REQUIRE(n < expected.size());
    CHECK(s.ball == physics::kCueBall);
    CHECK(s.start == from);
    CHECK(norm(s.target_first - expected[n]) < 1e-12);
    if (s.type == shots::StepType::kRail) {
      // On the cushion line it names (spec §1: the ball-centre lines R inside the table).
      const Vec2 p = s.target_first;
      switch (s.cushion) {
        case shots::Cushion::kWest:
          CHECK(p.x == Approx(R).margin(1e-6));
          break;
        case shots::Cushion::kEast:
          CHECK(p.x == Approx(W - R).margin(1e-6));
          break;
        case shots::Cushion::kSouth:
          CHECK(p.y == Approx(R).margin(1e-6));
          break;
        case shots::Cushion::kNorth:
          CHECK(p.y == Approx(L - R).margin(1e-6));
          break;
        case shots::Cushion::kNone:
          FAIL("a rail step without its cushion");
          break;
      }
    }
    from = s.target_first;
  }
  CHECK(n == expected.size());
  // A log in which the cue ball strikes nothing adds no branch.
  physics::TableState lone;
  lone.setBall(0, BallState::kStationary, {0.3, 0.6});
  physics::EventLog miss;
  REQUIRE(sim.simulate(lone, {0.0, 0.0, 5.0, 0.0, 1.0}, &miss).ok());
  CHECK(gen.addBranch(1, miss) == -1);
  CHECK(gen.step(gen.step(list[1].root).next).type == shots::StepType::kStrike);
}

TEST_CASE("analyze: the SVG shows the shape zones, the cue path and its crossing zones",
          "[agent][zones]") {
  rules::GameState state;
  state.turn_type = rules::TurnType::kNormal;
  state.open_table = false;
  state.solids = true;
  state.table = shots::randomTable(13, 9);
  const std::string text = rules::formatGameState(state);
  const std::string svg_path =
      (std::filesystem::temp_directory_path() / "ghostball_agent_zones_test.svg").string();
  cli::AnalyzeOptions options;
  options.state = text;
  options.svg = svg_path;
  options.cell = 0.02;
  options.shot = 1;
  options.speed = 2.5;
  std::ostringstream out;
  REQUIRE(cli::runAnalyze(options, out) == 0);
  const std::string report = out.str();
  CHECK(report.find("shape zones; ball in hand: (") != std::string::npos);
  CHECK(report.find("crossing zones rated above 0.4") != std::string::npos);
  CHECK(report.find("cue ball after the strike:") != std::string::npos);
  std::ifstream in(svg_path);
  REQUIRE(in);
  const std::string svg{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  in.close();
  // A real XML parser reads the whole document (libxml2's xmllint, as in the render tests).
  const test_support::Run lint = test_support::run("xmllint --noout " + svg_path);
  INFO(lint.output);
  CHECK(lint.status == 0);
  std::remove(svg_path.c_str());
  const auto count = [&svg](const std::string& s, std::size_t from = 0,
                            std::size_t to = std::string::npos) {
    int n = 0;
    for (auto p = svg.find(s, from); p != std::string::npos && p < to; p = svg.find(s, p + 1)) {
      ++n;
    }
    return n;
  };
  CHECK(count("<g class=\"ball\"") == 10);  // one group per ball in play
  // Zones and marks are not circles: every circle is part of a ball's group (a ball group holds
  // no other group, so its circles come after its start and before any </g>).
  for (auto p = svg.find("<circle"); p != std::string::npos; p = svg.find("<circle", p + 1)) {
    const auto ball = svg.rfind("<g class=\"ball\"", p);
    const auto closed = svg.rfind("</g>", p);
    CHECK(ball != std::string::npos);
    CHECK((closed == std::string::npos || closed < ball));
  }
  CHECK(count("<g") == count("</g>"));
  CHECK(count("<polyline") == 1);  // the cue path

  // One polygon per shape zone of the balls the shot leaves alone, tagged.
  shots::ShotGenerator gen;
  shots::ShotOptions so;
  so.pocketable = so.first_hit = cli::playerMask(state);
  const auto& list = gen.generate(state.table, so);
  REQUIRE_FALSE(list.empty());
  const std::uint32_t moved = cli::shotBalls(gen, list[0]);
  CHECK((moved & shots::ballBit(list[0].ball)) != 0);
  position::ShapeZones zones;
  position::ShapeZoneOptions zo;
  zo.pocketable = so.pocketable;
  zones.compute(state.table, zo);
  int drawn = 0;
  for (const ShapeZone& z : zones.zones()) drawn += (moved & shots::ballBit(z.ball)) == 0 ? 1 : 0;
  REQUIRE(drawn > 0);
  const auto begin = svg.find("<g id=\"shape-zones\"");
  const auto end = svg.find("<g id=\"zone-tags\"");
  REQUIRE(begin != std::string::npos);
  REQUIRE(end != std::string::npos);
  CHECK(count("<polygon", begin, end) == drawn);
  CHECK(count("&#8594;", end) > 0);
  CHECK(svg.find("<g id=\"crossings\"") != std::string::npos);
}
