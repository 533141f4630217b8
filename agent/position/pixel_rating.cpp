#include "agent/position/pixel_rating.h"

#include <algorithm>
#include <cmath>

#include "physics/constants.h"

namespace ghostball::agent::position {
namespace {

using physics::kBallRadius;
using shots::ballBit;

constexpr double R = kBallRadius;
constexpr double W = physics::kTableWidth;
constexpr double L = physics::kTableLength;

double segmentDistanceSquared(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = normSquared(ab);
  double t = len2 > 0.0 ? dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return normSquared(p - (a + ab * t));
}

// The cut is reachable: the approach and the object direction at most max_cut apart.
bool reachable(Vec2 approach, Vec2 object_dir, double cos_max_cut) {
  return dot(approach, object_dir) >= cos_max_cut * norm(approach);
}

}  // namespace

bool PixelGrid::cellOf(Vec2 p, int& i, int& j) const {
  const double fx = std::floor((p.x - origin.x) / cell);
  const double fy = std::floor((p.y - origin.y) / cell);
  if (fx < 0.0 || fy < 0.0 || fx >= nx || fy >= ny) return false;
  i = static_cast<int>(fx);
  j = static_cast<int>(fy);
  return true;
}

float PixelGrid::maxMargin() const {
  float m = 0.0f;
  for (const PixelCell& c : cells) m = std::max(m, c.margin_deg);
  return m;
}

void PixelRater::reset(const physics::TableState& table, const PixelOptions& options,
                       const KnownWindows* known) {
  options_ = options;
  cos_max_cut_ = std::cos(physics::degreesToRadians(options.max_cut_deg));
  obstacles_ = objectBalls(table);
  directPocketWays(obstacles_, options.pocketable,
                   physics::degreesToRadians(options.min_margin_deg), direct_, known);
  ways_.clear();
  for (const PocketWay& d : direct_) {
    Way way{d, {}, {}, shots::unitVector(d.window.right), shots::unitVector(d.window.left())};
    way.ghost_first = d.pos - way.dir_first * (2.0 * R);
    way.ghost_second = d.pos - way.dir_second * (2.0 * R);
    ways_.push_back(way);
  }
  // std::sort with a full tie-break rather than std::stable_sort, which allocates a buffer on
  // every call: reset() runs once per Monte-Carlo sample in the planner.
  std::sort(ways_.begin(), ways_.end(), [](const Way& a, const Way& b) {
    if (a.window.width != b.window.width) return a.window.width > b.window.width;
    if (a.ball != b.ball) return a.ball < b.ball;
    return a.pocket < b.pocket;
  });
}

PixelCell PixelRater::rate(Vec2 cue) const {
  PixelCell best;
  double best_width = physics::degreesToRadians(options_.min_margin_deg);
  bool found = false;
  shots::Obstacles near;
  for (const Way& way : ways_) {
    const double d = norm(way.pos - cue);
    // The ghost balls lie on an arc of length 2R·width, never nearer than d − 2R to the cue ball:
    // the cue ball's window is at most the arc's length over that distance.
    if (d > 2.0 * R && 2.0 * R * way.window.width < best_width * (d - 2.0 * R)) continue;
    // Only balls within 4R of the segment cue → object can come within 2R of a segment
    // cue → ghost ball (a ghost ball is 2R from the object ball).
    near.count = 0;
    for (int i = 0; i < obstacles_.count; ++i) {
      const auto k = static_cast<std::size_t>(i);
      if (obstacles_.id[k] == way.ball) continue;
      if (segmentDistanceSquared(obstacles_.pos[k], cue, way.pos) < 16.0 * R * R) {
        const auto n = static_cast<std::size_t>(near.count++);
        near.pos[n] = obstacles_.pos[k];
        near.id[n] = obstacles_.id[k];
      }
    }
    double width = 0.0;
    if (near.count == 0 && reachable(way.ghost_first - cue, way.dir_first, cos_max_cut_) &&
        reachable(way.ghost_second - cue, way.dir_second, cos_max_cut_)) {
      // Nothing in the way and both edges reachable: solveLeg's answer without sampling.
      const double a = shots::angleOf(way.ghost_first - cue);
      width = std::abs(shots::wrapAngle(shots::angleOf(way.ghost_second - cue) - a));
    } else {
      shots::LegQuery q;
      q.start = cue;
      q.ghost_target = true;
      q.object = way.pos;
      q.object_window = way.window;
      q.max_cut = physics::degreesToRadians(options_.max_cut_deg);
      q.ignore = ballBit(way.ball);
      const auto leg = shots::solveLeg(q, near, best_width);
      if (!leg) continue;
      width = leg->window.width;
    }
    if (width >= best_width) {
      best_width = width;
      found = true;
      best.ball = way.ball;
      best.pocket = way.pocket;
    }
  }
  best.margin_deg = found ? static_cast<float>(physics::radiansToDegrees(best_width)) : 0.0f;
  return best;
}

void PixelRater::rateGrid(PixelGrid& grid) const {
  grid.cell = options_.cell;
  grid.origin = {R, R};
  grid.nx = static_cast<int>(std::floor((W - 2.0 * R) / options_.cell));
  grid.ny = static_cast<int>(std::floor((L - 2.0 * R) / options_.cell));
  grid.cells.assign(static_cast<std::size_t>(grid.nx) * static_cast<std::size_t>(grid.ny), {});
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const Vec2 c = grid.centre(i, j);
      PixelCell& cell = grid.cells[static_cast<std::size_t>(j) * static_cast<std::size_t>(grid.nx) +
                                   static_cast<std::size_t>(i)];
      bool overlaps = false;
      for (int k = 0; k < obstacles_.count && !overlaps; ++k) {
        overlaps = normSquared(obstacles_.pos[static_cast<std::size_t>(k)] - c) < 4.0 * R * R;
      }
      if (overlaps) {
        cell.margin_deg = kUnrated;
        continue;
      }
      cell = rate(c);
    }
  }
}

PixelGrid pixelRating(const physics::TableState& table, const PixelOptions& options) {
  PixelRater rater;
  rater.reset(table, options);
  PixelGrid grid;
  rater.rateGrid(grid);
  return grid;
}

}  // namespace ghostball::agent::position
