#include "agent/planner/placement.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "agent/position/shape_zones.h"
#include "agent/shots/geometry.h"
#include "physics/constants.h"
#include "physics/preconditions.h"
#include "physics/table.h"

namespace ghostball::agent::planner {
namespace {

using physics::kBallRadius;
using physics::Vec2;
constexpr double W = physics::kTableWidth;
constexpr double L = physics::kTableLength;
constexpr double kMinSeparation = 0.05;            // m between two spots offered
constexpr double kBacks[] = {0.10, 0.22, 0.40};    // m of cue travel before the ghost ball
constexpr double kCutsDeg[] = {0.0, 12.0, -12.0};  // a slight cut lets the cue ball move on

bool behindLine(const rules::GameState& s) {
  return s.turn_type == rules::TurnType::kBreak || s.turn_type == rules::TurnType::kBehindLine;
}

}  // namespace

bool validPlacement(const rules::GameState& state, Vec2 cue) {
  constexpr double m = 1e-6;
  const double y_min = behindLine(state) ? physics::kHeadStringY : kBallRadius;
  // FastFiz accepts a cue ball on the head string itself (spec §10.2).
  const double y_low = behindLine(state) ? y_min : y_min + m;
  if (!(cue.x >= kBallRadius + m && cue.x <= W - kBallRadius - m && cue.y >= y_low &&
        cue.y <= L - kBallRadius - m)) {
    return false;
  }
  physics::TableState t = state.table;
  t.setBall(physics::kCueBall, physics::BallState::kStationary, cue);
  return physics::checkBallPlacement(t) == 0;
}

std::vector<Vec2> placementSpots(const rules::GameState& state, std::uint32_t targets, int count,
                                 Scratch& scratch) {
  std::vector<Vec2> spots;
  for (const physics::Ball& b : state.table) {
    if (b.id == physics::kCueBall || !physics::isInPlay(b.state)) continue;
    if ((targets & shots::ballBit(b.id)) == 0) continue;
    for (const shots::PocketMouth& m : shots::pocketMouths()) {
      const Vec2 mid = (m.first + m.second) * 0.5;
      const Vec2 d = mid - b.pos;
      const double n = norm(d);
      if (n < 1e-9) continue;
      const double to_pocket = std::atan2(d.y, d.x);
      const Vec2 ghost = b.pos - d * (2.0 * kBallRadius / n);
      for (const double cut : kCutsDeg) {
        const double back_dir = to_pocket + physics::degreesToRadians(cut) + std::numbers::pi;
        const Vec2 u{std::cos(back_dir), std::sin(back_dir)};
        for (const double back : kBacks) spots.push_back(ghost + u * back);
      }
    }
  }
  // The thesis's placement (§4.4.2): the best points of the shape zones, one zone per
  // (ball, pocket) way first so the spots offer position for different shots, the zones' best
  // point (ShapeZones::placement) among them.
  physics::TableState off = state.table;
  if (physics::Ball* c = off.find(physics::kCueBall)) c->state = physics::BallState::kNotInPlay;
  position::ShapeZones& zones = scratch.zones;
  position::ShapeZoneOptions zo;
  zo.pocketable = targets;
  zones.compute(off, zo);
  std::vector<Vec2> zone_spots;
  if (const auto best = zones.placement()) zone_spots.push_back(best->point);
  {
    std::vector<int> order(zones.zones().size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    const auto& z = zones.zones();
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      const auto& za = z[static_cast<std::size_t>(a)];
      const auto& zb = z[static_cast<std::size_t>(b)];
      return za.rating != zb.rating ? za.rating > zb.rating : za.margin_deg > zb.margin_deg;
    });
    std::array<bool, physics::kMaxBalls * 6> way_seen{};  // [6·ball + pocket]
    for (const int i : order) {
      const auto& zone = z[static_cast<std::size_t>(i)];
      const std::size_t way = 6u * zone.ball + static_cast<std::size_t>(zone.pocket);
      if (zone.ball >= physics::kMaxBalls || static_cast<int>(zone.pocket) >= 6 || way_seen[way]) {
        continue;
      }
      way_seen[way] = true;
      zone_spots.push_back(zone.centre);
    }
  }

  const double y_min = behindLine(state) ? physics::kHeadStringY : kBallRadius;
  for (int i = 1; i <= 7; ++i) {
    for (int j = 1; j <= 15; ++j) spots.push_back({W * i / 8.0, y_min + (L - y_min) * j / 16.0});
  }
  position::PixelOptions o;
  o.pocketable = targets;
  scratch.rater.reset(off, o);
  struct Scored {
    Vec2 p;
    double score;
  };
  std::vector<Scored> scored;
  // Half the spots from the shape zones in their order (when the turn type lets the cue ball
  // go there), the rest by the pixel rating's margin of the easiest shot from each spot.
  std::vector<Vec2> out;
  const int from_zones = (count + 1) / 2;
  for (const Vec2 p : zone_spots) {
    if (static_cast<int>(out.size()) >= from_zones) break;
    if (!validPlacement(state, p)) continue;
    bool near = false;
    for (const Vec2 q : out) near = near || norm(q - p) < kMinSeparation;
    if (!near) out.push_back(p);
  }
  for (const Vec2 p : spots) {
    if (!validPlacement(state, p)) continue;
    scored.push_back({p, scratch.rater.rate(p).margin_deg});
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const Scored& a, const Scored& b) { return a.score > b.score; });
  for (const Scored& s : scored) {
    if (static_cast<int>(out.size()) >= count) break;
    bool near = false;
    for (const Vec2 q : out) near = near || norm(q - s.p) < kMinSeparation;
    if (!near) out.push_back(s.p);
  }
  return out;
}

}  // namespace ghostball::agent::planner
