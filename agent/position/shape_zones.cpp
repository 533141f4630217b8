#include "agent/position/shape_zones.h"

#include <algorithm>
#include <cmath>

namespace ghostball::agent::position {
namespace {

using shots::ballBit;

constexpr double R = physics::kBallRadius;
constexpr double W = physics::kTableWidth;
constexpr double L = physics::kTableLength;
constexpr double kSliverArea = 1e-8;  // m² (0.1 mm²): cut leftovers below this are dropped

// The inside of edge a → b of a counter-clockwise polygon as dot(normal, p) ≤ offset.
struct HalfPlane {
  Vec2 normal;
  double offset = 0.0;
};
HalfPlane leftOf(Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const Vec2 n{e.y, -e.x};
  return {n, dot(n, a)};
}

// A ball's cut (§2.3.2: "one in front, one to the left and one to the right of the ball"): the
// region a cue ball cannot use because it would overlap the ball or hit it on the way to the
// ghost ball at `ghost`. That region lies inside the wedge from the ghost ball tangent to the
// ball's 2R disc, beyond the disc's nearest point: front, left and right half-planes.
// Each half-plane is the side that is kept: in front of the disc, or outside the wedge.
struct BallCut {
  HalfPlane front;  // nearer the ghost ball than the disc's nearest point
  HalfPlane left;   // left of the left tangent line (seen from the ghost ball)
  HalfPlane right;  // right of the right tangent line
};
BallCut ballCut(Vec2 ghost, Vec2 ball) {
  const Vec2 to = ball - ghost;
  const double d = norm(to);
  const Vec2 u = to / d;
  const double sin_a = 2.0 * R / d;
  const double cos_a = std::sqrt(std::max(0.0, 1.0 - sin_a * sin_a));
  const Vec2 dl{u.x * cos_a - u.y * sin_a, u.x * sin_a + u.y * cos_a};   // u turned by +α
  const Vec2 dr{u.x * cos_a + u.y * sin_a, -u.x * sin_a + u.y * cos_a};  // u turned by −α
  BallCut c;
  // In front of the ball: dot(u, p) ≤ dot(u, ghost) + d − 2R.
  c.front = {u, dot(u, ghost) + d - 2.0 * R};
  // Left of the left tangent line (cross(dl, p − ghost) ≥ 0) and right of the right one
  // (cross(dr, p − ghost) ≤ 0), each written as dot(normal, p) ≤ offset.
  c.left = {Vec2{dl.y, -dl.x}, dot(Vec2{dl.y, -dl.x}, ghost)};
  c.right = {Vec2{-dr.y, dr.x}, dot(Vec2{-dr.y, dr.x}, ghost)};
  return c;
}

bool allInside(const ConvexPolygon& p, const HalfPlane& h) {
  for (int i = 0; i < p.count; ++i) {
    if (dot(h.normal, p[i]) > h.offset) return false;
  }
  return true;
}

// Appends `poly` ∩ h to `out` unless it is empty, a sliver or too many vertices.
void keepClipped(const ConvexPolygon& poly, const HalfPlane& h, std::vector<ConvexPolygon>& out) {
  ConvexPolygon piece;
  if (!clipHalfPlane(poly, h.normal, h.offset, piece)) return;
  if (piece.count >= 3 && piece.area() > kSliverArea) out.push_back(piece);
}

HalfPlane complement(const HalfPlane& h) {
  return {h.normal * -1.0, -h.offset};
}

// `poly` minus the cut region, as up to three convex pieces: in front of the ball, beside it to
// the left, beside it to the right.
void subtract(const ConvexPolygon& poly, const BallCut& c, std::vector<ConvexPolygon>& out) {
  if (allInside(poly, c.front) || allInside(poly, c.left) || allInside(poly, c.right)) {
    out.push_back(poly);
    return;
  }
  keepClipped(poly, c.front, out);
  ConvexPolygon behind, inside_left;
  if (!clipHalfPlane(poly, c.front.normal * -1.0, -c.front.offset, behind)) return;
  if (behind.count < 3) return;
  keepClipped(behind, c.left, out);
  const HalfPlane not_left = complement(c.left);
  if (!clipHalfPlane(behind, not_left.normal, not_left.offset, inside_left)) return;
  if (inside_left.count < 3) return;
  keepClipped(inside_left, c.right, out);
}

}  // namespace

double marginRating(double margin_deg, double aim_sigma_deg) {
  if (margin_deg <= 0.0) return 0.0;
  if (aim_sigma_deg <= 0.0) return 1.0;
  return std::erf(0.5 * margin_deg / (aim_sigma_deg * std::sqrt(2.0)));
}

const ConvexPolygon& playableArea() {
  static const ConvexPolygon kArea = [] {
    ConvexPolygon rect;
    rect.push({R, R});
    rect.push({W - R, R});
    rect.push({W - R, L - R});
    rect.push({R, L - R});
    ConvexPolygon area = rect;
    const Vec2 middle{0.5 * W, 0.5 * L};
    for (const shots::PocketMouth& m : shots::pocketMouths()) {
      if (m.pocket == Pocket::kW || m.pocket == Pocket::kE) continue;  // on the cushion lines
      // The table side of the corner mouth's diagonal.
      HalfPlane h = leftOf(m.first, m.second);
      if (dot(h.normal, middle) > h.offset) h = complement(h);
      ConvexPolygon next;
      clipHalfPlane(area, h.normal, h.offset, next);
      area = next;
    }
    return area;
  }();
  return kArea;
}

void ShapeZones::compute(const physics::TableState& table, const ShapeZoneOptions& options) {
  options_ = options;
  obstacles_ = objectBalls(table);
  zones_.clear();
  directPocketWays(obstacles_, options.pocketable,
                   physics::degreesToRadians(options.min_window_deg), ways_);
  for (const PocketWay& way : ways_) addZones(way);
}

void ShapeZones::addZones(const PocketWay& way) {
  const Vec2 dir = shots::unitVector(way.window.aim());  // the object ball's, to the pocket
  const Vec2 ghost = way.pos - dir * (2.0 * R);
  const double back = shots::angleOf(dir * -1.0);
  const double reach = options_.length;

  std::array<BallCut, physics::kMaxBalls> cuts{};
  int n_cuts = 0;
  for (int i = 0; i < obstacles_.count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (obstacles_.id[k] == way.ball) continue;
    const double d = norm(obstacles_.pos[k] - ghost);
    // A ball on the ghost ball: the shot along the window's middle is impossible.
    if (d <= 2.0 * R) return;
    // Beyond the grid's reach its cut region (which starts at d − 2R) cannot meet the grid.
    if (d - 2.0 * R >= reach) continue;
    cuts[static_cast<std::size_t>(n_cuts++)] = ballCut(ghost, obstacles_.pos[k]);
  }

  const ConvexPolygon& area = playableArea();
  const double half = physics::degreesToRadians(options_.half_angle_deg);
  const int rings = std::max(1, options_.rings);
  const int sectors = std::max(1, options_.sectors);
  const double dr = (reach - options_.inner) / rings;
  const double da = 2.0 * half / sectors;
  const auto at = [&](double r, double a) { return ghost + shots::unitVector(back + a) * r; };
  for (int ring = 0; ring < rings; ++ring) {
    const double r0 = options_.inner + ring * dr;
    const double r1 = r0 + dr;
    for (int sector = 0; sector < sectors; ++sector) {
      const double a0 = -half + sector * da;
      const double a1 = a0 + da;
      ConvexPolygon cell;
      cell.push(at(r0, a0));
      cell.push(at(r1, a0));
      cell.push(at(r1, a1));
      cell.push(at(r0, a1));
      // Clipped to the playable area, one edge of the octagon at a time.
      bool ok = true;
      for (int e = 0; e < area.count && ok && cell.count > 0; ++e) {
        const HalfPlane h = leftOf(area[e], area[(e + 1) % area.count]);
        if (allInside(cell, h)) continue;
        ConvexPolygon next;
        ok = clipHalfPlane(cell, h.normal, h.offset, next);
        cell = next;
      }
      if (!ok || cell.count < 3 || cell.area() < kSliverArea) continue;
      pieces_.assign(1, cell);
      for (int c = 0; c < n_cuts && !pieces_.empty(); ++c) {
        next_pieces_.clear();
        for (const ConvexPolygon& p : pieces_) {
          subtract(p, cuts[static_cast<std::size_t>(c)], next_pieces_);
        }
        pieces_.swap(next_pieces_);
      }
      for (const ConvexPolygon& p : pieces_) {
        const double a = p.area();
        if (a < options_.min_area) continue;
        // "rated by the average position rating of all its corner points and its center
        // point" (§2.3.2).
        const Vec2 centre = p.centroid();
        double sum_margin = marginWay(way, centre);
        double sum = marginRating(sum_margin, options_.aim_sigma_deg);
        for (int v = 0; v < p.count; ++v) {
          const double m = marginWay(way, p[v]);
          sum_margin += m;
          sum += marginRating(m, options_.aim_sigma_deg);
        }
        const double rating = sum / (p.count + 1);
        if (rating < options_.min_rating) continue;
        ShapeZone z;
        z.polygon = p;
        z.lo = z.hi = p[0];
        for (int v = 1; v < p.count; ++v) {
          z.lo = {std::min(z.lo.x, p[v].x), std::min(z.lo.y, p[v].y)};
          z.hi = {std::max(z.hi.x, p[v].x), std::max(z.hi.y, p[v].y)};
        }
        z.centre = centre;
        z.area = a;
        z.rating = static_cast<float>(rating);
        z.margin_deg = static_cast<float>(sum_margin / (p.count + 1));
        z.ball = way.ball;
        z.pocket = way.pocket;
        z.ring = ring;
        z.sector = sector;
        zones_.push_back(z);
      }
    }
  }
}

double ShapeZones::marginWay(const PocketWay& way, Vec2 cue) const {
  const auto s = shots::strikeWindow(cue, way.pos, way.window, obstacles_, ballBit(way.ball),
                                     physics::degreesToRadians(options_.max_cut_deg));
  return s ? s->cue.marginDegrees() : 0.0;
}

double ShapeZones::rateWay(const PocketWay& way, Vec2 cue) const {
  return marginRating(marginWay(way, cue), options_.aim_sigma_deg);
}

const PocketWay* ShapeZones::findWay(BallId ball, Pocket pocket) const {
  for (const PocketWay& w : ways_) {
    if (w.ball == ball && w.pocket == pocket) return &w;
  }
  return nullptr;
}

double ShapeZones::pointRating(BallId ball, Pocket pocket, Vec2 cue) const {
  const PocketWay* w = findWay(ball, pocket);
  return w ? rateWay(*w, cue) : 0.0;
}

double ShapeZones::ratingAt(Vec2 p, std::uint32_t exclude) const {
  double best = 0.0;
  for (const ShapeZone& z : zones_) {
    if ((exclude & ballBit(z.ball)) != 0 || z.rating <= best) continue;
    if (z.contains(p)) best = z.rating;
  }
  return best;
}

bool ShapeZones::contains(Vec2 p, std::uint32_t exclude) const {
  for (const ShapeZone& z : zones_) {
    if ((exclude & ballBit(z.ball)) == 0 && z.contains(p)) return true;
  }
  return false;
}

std::optional<Placement> ShapeZones::placement(std::uint32_t exclude) const {
  int best = -1;
  for (int i = 0; i < static_cast<int>(zones_.size()); ++i) {
    const ShapeZone& z = zones_[static_cast<std::size_t>(i)];
    if ((exclude & ballBit(z.ball)) != 0) continue;
    if (best >= 0) {
      const ShapeZone& b = zones_[static_cast<std::size_t>(best)];
      if (z.rating < b.rating || (z.rating == b.rating && z.margin_deg <= b.margin_deg)) continue;
    }
    best = i;
  }
  if (best < 0) return std::nullopt;
  const ShapeZone& z = zones_[static_cast<std::size_t>(best)];
  const PocketWay* way = findWay(z.ball, z.pocket);
  if (way == nullptr) return std::nullopt;  // every zone comes from a way
  // Half-way to a corner is strictly inside the (convex) zone: a real ball can be put there.
  // Compared by margin, which keeps growing where the rating has saturated.
  Vec2 at = z.centre;
  double margin = marginWay(*way, at);
  for (int v = 0; v < z.polygon.count; ++v) {
    const Vec2 q = (z.centre + z.polygon[v]) * 0.5;
    const double m = marginWay(*way, q);
    if (m > margin) {
      at = q;
      margin = m;
    }
  }
  return Placement{at, best, static_cast<float>(marginRating(margin, options_.aim_sigma_deg)),
                   static_cast<float>(margin)};
}

}  // namespace ghostball::agent::position
