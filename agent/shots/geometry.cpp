#include "agent/shots/geometry.h"

#include <algorithm>
#include <cmath>

#include "physics/constants.h"

namespace ghostball::agent::shots {
namespace {

using physics::kBallRadius;
using physics::kPi;

constexpr double R = kBallRadius;
constexpr double W = physics::kTableWidth;
constexpr double L = physics::kTableLength;
constexpr double D = physics::kCornerPocketInset;
constexpr double S = physics::kSidePocketHalfWidth;
constexpr double kRailRatio = physics::kRailParallelFactor / -physics::kRailPerpendicularFactor;

double segmentDistanceSquared(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = normSquared(ab);
  double t = len2 > 0.0 ? dot(p - a, ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return normSquared(p - (a + ab * t));
}

}  // namespace

bool segmentClear(Vec2 a, Vec2 b, const Obstacles& obstacles, std::uint32_t ignore,
                  double clearance) {
  const double clear2 = clearance * clearance;
  for (int i = 0; i < obstacles.count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if ((ignore & ballBit(obstacles.id[k])) != 0) continue;
    if (segmentDistanceSquared(obstacles.pos[k], a, b) < clear2) return false;
  }
  return true;
}

namespace {

// Local rail frame: `along` is the coordinate along the cushion line, `height` the distance
// from it towards the table.
struct RailFrame {
  double along;
  double height;
};
RailFrame toRail(Vec2 p, Cushion c) {
  switch (c) {
    case Cushion::kSouth:
      return {p.x, p.y - R};
    case Cushion::kNorth:
      return {p.x, L - R - p.y};
    case Cushion::kWest:
      return {p.y, p.x - R};
    case Cushion::kEast:
    case Cushion::kNone:
      break;
  }
  return {p.y, W - R - p.x};
}
Vec2 fromRail(double along, Cushion c) {
  switch (c) {
    case Cushion::kSouth:
      return {along, R};
    case Cushion::kNorth:
      return {along, L - R};
    case Cushion::kWest:
      return {R, along};
    case Cushion::kEast:
    case Cushion::kNone:
      break;
  }
  return {W - R, along};
}

// Is a contact at `along` on a real cushion (not in a pocket mouth, spec §1)?
bool onCushion(double along, Cushion c, double margin) {
  if (c == Cushion::kSouth || c == Cushion::kNorth) {
    return along > D + margin && along < W - D - margin;
  }
  const bool low = along > D + margin && along < 0.5 * L - S - margin;
  const bool high = along > 0.5 * L + S + margin && along < L - D - margin;
  return low || high;
}

struct LegSample {
  bool ok = false;
  Vec2 target, via;
  double object_angle = 0.0;
};

// cos_max_cut: cos(q.max_cut), hoisted out of the sampling loop.
LegSample evalLeg(const LegQuery& q, const Obstacles& obstacles, double s, double cos_max_cut) {
  LegSample r;
  Vec2 object_dir;
  if (q.ghost_target) {
    r.object_angle = q.object_window.right + s * q.object_window.width;
    object_dir = unitVector(r.object_angle);
    r.target = q.object - object_dir * (2.0 * R);
  } else {
    r.target = q.segment_first + (q.segment_second - q.segment_first) * s;
  }
  if (q.kiss) {
    const std::optional<Vec2> c = kissContact(r.target, q.kissed, q.kiss_side);
    if (!c) return r;
    r.via = *c;
    const Vec2 in = r.via - q.start;
    // It must reach the contact head-on enough to touch there first, moving towards the target.
    if (dot(in, q.kissed - r.via) <= 0.0 || dot(in, r.target - r.via) <= 0.0) return r;
  } else if (q.cushion == Cushion::kNone) {
    r.via = r.target;
  } else {
    const std::optional<Vec2> c = railContact(q.start, r.target, q.cushion);
    if (!c) return r;
    r.via = *c;
  }
  const Vec2 first_leg = r.via - q.start;
  if (normSquared(first_leg) < 1e-12) return r;
  if (q.ghost_target) {
    const bool straight = q.cushion == Cushion::kNone && !q.kiss;
    const Vec2 approach = straight ? first_leg : r.target - r.via;
    // cut angle ≤ max_cut, without the acos (object_dir is a unit vector).
    if (dot(approach, object_dir) < cos_max_cut * norm(approach)) return r;
  }
  if (!segmentClear(q.start, r.via, obstacles, q.ignore)) return r;
  if ((q.cushion != Cushion::kNone || q.kiss) &&
      !segmentClear(r.via, r.target, obstacles, q.ignore)) {
    return r;
  }
  r.ok = true;
  return r;
}

// The window between two directions (the smaller arc).
AngleWindow windowBetween(double a, double b) {
  const double d = wrapAngle(b - a);
  if (d >= 0.0) return {a, d};
  return {b, -d};
}

// Does the ray o + t·d (t > 0) cross the segment [a, b]?
bool rayHitsSegment(Vec2 o, Vec2 d, Vec2 a, Vec2 b) {
  const Vec2 e = b - a;
  const double den = d.x * e.y - d.y * e.x;
  if (std::abs(den) < 1e-15) return false;
  const Vec2 w = a - o;
  const double t = (w.x * e.y - w.y * e.x) / den;
  const double u = (w.x * d.y - w.y * d.x) / den;
  return t > 0.0 && u >= 0.0 && u <= 1.0;
}

// The cushion a corner mouth's end lies on, and the sign of the along coordinate away from the
// corner (rail frames as in toRail).
struct MouthEnd {
  Cushion cushion;
  double away;
};
MouthEnd mouthEnd(Pocket p, bool first) {
  switch (p) {
    case Pocket::kSW:
      return first ? MouthEnd{Cushion::kWest, 1.0} : MouthEnd{Cushion::kSouth, 1.0};
    case Pocket::kNW:
      return first ? MouthEnd{Cushion::kWest, -1.0} : MouthEnd{Cushion::kNorth, 1.0};
    case Pocket::kNE:
      return first ? MouthEnd{Cushion::kEast, -1.0} : MouthEnd{Cushion::kNorth, -1.0};
    case Pocket::kSE:
      return first ? MouthEnd{Cushion::kEast, 1.0} : MouthEnd{Cushion::kSouth, -1.0};
    default:
      break;
  }
  return {Cushion::kNone, 0.0};
}

// The farthest point along the mouth end's cushion, away from the corner, from which the rail
// law still sends a ball coming from `ball` across the mouth; the end itself if none.
Vec2 assistedEnd(Vec2 ball, const PocketMouth& m, bool first) {
  const Vec2 end = first ? m.first : m.second;
  const MouthEnd me = mouthEnd(m.pocket, first);
  if (me.cushion == Cushion::kNone) return end;
  const double along0 = toRail(end, me.cushion).along;
  const double reach = (me.cushion == Cushion::kSouth || me.cushion == Cushion::kNorth)
                           ? W - 2.0 * D
                           : 0.5 * L - S - D;
  auto drops = [&](double u) {
    const Vec2 c = fromRail(along0 + me.away * u, me.cushion);
    if (toRail(ball, me.cushion).height <= 1e-9) return false;
    return rayHitsSegment(c, railRebound(c - ball, me.cushion), m.first, m.second);
  };
  double good = 1e-7;
  if (!drops(good)) return end;
  double bad = reach;
  if (drops(bad)) return fromRail(along0 + me.away * bad, me.cushion);
  for (int it = 0; it < 20; ++it) {
    const double mid = 0.5 * (good + bad);
    (drops(mid) ? good : bad) = mid;
  }
  return fromRail(along0 + me.away * good, me.cushion);
}

}  // namespace

double AngleWindow::marginDegrees() const {
  return physics::radiansToDegrees(width);
}

double angleOf(Vec2 v) {
  return std::atan2(v.y, v.x);
}

double wrapAngle(double a) {
  while (a > kPi) a -= 2.0 * kPi;
  while (a <= -kPi) a += 2.0 * kPi;
  return a;
}

Vec2 unitVector(double angle) {
  return {std::cos(angle), std::sin(angle)};
}

const std::array<PocketMouth, 6>& pocketMouths() {
  static const std::array<PocketMouth, 6> kMouths = {{
      {Pocket::kSW, {R, D}, {D, R}},
      {Pocket::kW, {R, 0.5 * L - S}, {R, 0.5 * L + S}},
      {Pocket::kNW, {R, L - D}, {D, L - R}},
      {Pocket::kNE, {W - R, L - D}, {W - D, L - R}},
      {Pocket::kE, {W - R, 0.5 * L - S}, {W - R, 0.5 * L + S}},
      {Pocket::kSE, {W - R, D}, {W - D, R}},
  }};
  return kMouths;
}

Obstacles obstaclesOf(const physics::TableState& table) {
  Obstacles o;
  for (const physics::Ball& b : table) {
    if (!physics::isInPlay(b.state)) continue;
    const auto k = static_cast<std::size_t>(o.count);
    o.pos[k] = b.pos;
    o.id[k] = b.id;
    ++o.count;
  }
  return o;
}

std::optional<PocketWedge> pocketWedge(Vec2 ball, Pocket pocket, bool cushion_assist) {
  const PocketMouth& m = pocketMouths()[static_cast<std::size_t>(pocket)];
  Vec2 to1 = m.first - ball;
  Vec2 to2 = m.second - ball;
  // The ball must be on the table side of the mouth: the mouth seen under less than π.
  const double cross = to1.x * to2.y - to1.y * to2.x;
  if (std::abs(cross) < 1e-12) return std::nullopt;
  if (cushion_assist) {
    to1 = assistedEnd(ball, m, true) - ball;
    to2 = assistedEnd(ball, m, false) - ball;
  }
  const double a1 = angleOf(to1);
  const double a2 = angleOf(to2);
  PocketWedge w{windowBetween(a1, a2), std::max(norm(to1), norm(to2))};
  const Vec2 u1 = to1 / norm(to1);
  const Vec2 u2 = to2 / norm(to2);
  const bool first_is_right = w.full.right == a1;  // windowBetween starts from the right edge
  w.right_edge = first_is_right ? u1 : u2;
  w.left_edge = first_is_right ? u2 : u1;
  return w;
}

std::optional<BlockedPart> blockedPart(const PocketWedge& wedge, Vec2 ball, Vec2 obstacle) {
  const Vec2 rel = obstacle - ball;
  // Wholly on the far side of either edge of the wedge (by 2R and a margin far above rounding):
  // none of the directions that touch the obstacle lie in the window, and no angle is needed.
  // The wedge is at most π wide, so it is the intersection of the two sides.
  constexpr double kClear = 2.0 * R + 1e-9;  // m
  const double right_side = wedge.right_edge.x * rel.y - wedge.right_edge.y * rel.x;
  const double left_side = rel.x * wedge.left_edge.y - rel.y * wedge.left_edge.x;
  if (right_side < -kClear || left_side < -kClear) return std::nullopt;
  const double dist = norm(rel);
  if (dist - 2.0 * R > wedge.reach) return std::nullopt;
  const double half = dist <= 2.0 * R ? 0.5 * kPi : std::asin(2.0 * R / dist);
  const double x = wrapAngle(angleOf(rel) - wedge.full.right);
  const double lo = std::max(0.0, x - half);
  const double hi = std::min(wedge.full.width, x + half);
  if (!(lo < hi)) return std::nullopt;
  return BlockedPart{lo, hi};
}

std::optional<AngleWindow> pocketWindow(Vec2 ball, Pocket pocket, const Obstacles& obstacles,
                                        std::uint32_t ignore, double min_width,
                                        bool cushion_assist) {
  const std::optional<PocketWedge> wedge = pocketWedge(ball, pocket, cushion_assist);
  if (!wedge) return std::nullopt;
  const AngleWindow& full = wedge->full;
  // Blocked sub-intervals, relative to full.right, clipped to [0, width].
  std::array<std::pair<double, double>, physics::kMaxBalls> blocked{};
  std::size_t n = 0;
  for (int i = 0; i < obstacles.count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if ((ignore & ballBit(obstacles.id[k])) != 0) continue;
    const std::optional<BlockedPart> part = blockedPart(*wedge, ball, obstacles.pos[k]);
    if (part) blocked[n++] = {part->lo, part->hi};
  }
  std::sort(blocked.begin(), blocked.begin() + static_cast<std::ptrdiff_t>(n));
  double best_lo = 0.0;
  double best_w = -1.0;
  double cursor = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (blocked[i].first - cursor > best_w) {
      best_w = blocked[i].first - cursor;
      best_lo = cursor;
    }
    cursor = std::max(cursor, blocked[i].second);
  }
  if (full.width - cursor > best_w) {
    best_w = full.width - cursor;
    best_lo = cursor;
  }
  if (best_w < min_width) return std::nullopt;
  return AngleWindow{wrapAngle(full.right + best_lo), best_w};
}

Vec2 ghostBall(Vec2 object, Vec2 direction) {
  return object - direction * (2.0 * R / norm(direction));
}

Vec2 ghostBallAlong(Vec2 object, Vec2 unit_direction) {
  return object - unit_direction * (2.0 * R);
}

double cutAngle(Vec2 approach, Vec2 object_direction) {
  const double c = dot(approach, object_direction) / (norm(approach) * norm(object_direction));
  return std::acos(std::clamp(c, -1.0, 1.0));
}

Vec2 kissDeflection(Vec2 incoming, Vec2 mover_at_contact, Vec2 kissed) {
  const Vec2 n = (kissed - mover_at_contact) / norm(kissed - mover_at_contact);
  // The normal component goes to the kissed ball; the tangential one stays.
  return incoming - n * dot(incoming, n);
}

Vec2 railRebound(Vec2 v, Cushion cushion) {
  constexpr double kAlong = physics::kRailParallelFactor;
  constexpr double kInto = physics::kRailPerpendicularFactor;
  if (cushion == Cushion::kSouth || cushion == Cushion::kNorth) return {kAlong * v.x, kInto * v.y};
  if (cushion == Cushion::kNone) return v;
  return {kInto * v.x, kAlong * v.y};
}

std::optional<Vec2> railContact(Vec2 from, Vec2 to, Cushion cushion, double margin) {
  if (cushion == Cushion::kNone) return std::nullopt;
  const RailFrame f = toRail(from, cushion);
  const RailFrame t = toRail(to, cushion);
  if (f.height <= 1e-9 || t.height <= 1e-9) return std::nullopt;
  const double along =
      (t.along * f.height + kRailRatio * t.height * f.along) / (f.height + kRailRatio * t.height);
  if (!onCushion(along, cushion, margin)) return std::nullopt;
  return fromRail(along, cushion);
}

std::optional<Vec2> kissContact(Vec2 to, Vec2 kissed, int side) {
  const Vec2 v = to - kissed;
  const double dist = norm(v);
  if (dist <= 2.0 * R) return std::nullopt;
  const double alpha = std::acos(2.0 * R / dist);
  return kissed + unitVector(angleOf(v) + (side >= 0 ? alpha : -alpha)) * (2.0 * R);
}

std::optional<Leg> solveLeg(const LegQuery& q, const Obstacles& obstacles, double min_width) {
  constexpr int kSamples = 9;
  constexpr int kBisections = 6;
  std::array<LegSample, kSamples> samples{};
  const double cos_max_cut = std::cos(q.max_cut);
  if (q.quick_reject && !evalLeg(q, obstacles, 0.5, cos_max_cut).ok) return std::nullopt;
  int best_first = -1;
  int best_len = 0;
  int run_first = 0;
  for (int i = 0; i < kSamples; ++i) {
    const auto k = static_cast<std::size_t>(i);
    samples[k] = evalLeg(q, obstacles, static_cast<double>(i) / (kSamples - 1), cos_max_cut);
    if (!samples[k].ok) {
      run_first = i + 1;
      continue;
    }
    if (i - run_first + 1 > best_len) {
      best_len = i - run_first + 1;
      best_first = run_first;
    }
  }
  if (best_len == 0) return std::nullopt;
  const int best_last = best_first + best_len - 1;
  // Refine both edges by bisection between the last valid and the first invalid sample.
  auto refine = [&](int valid, int invalid) {
    double good = static_cast<double>(valid) / (kSamples - 1);
    double bad = static_cast<double>(invalid) / (kSamples - 1);
    LegSample good_sample = samples[static_cast<std::size_t>(valid)];
    for (int it = 0; it < kBisections; ++it) {
      const double mid = 0.5 * (good + bad);
      const LegSample m = evalLeg(q, obstacles, mid, cos_max_cut);
      if (m.ok) {
        good = mid;
        good_sample = m;
      } else {
        bad = mid;
      }
    }
    return std::pair{good, good_sample};
  };
  auto [s0, a] = best_first > 0 ? refine(best_first, best_first - 1) : std::pair{0.0, samples[0]};
  auto [s1, b] = best_last < kSamples - 1
                     ? refine(best_last, best_last + 1)
                     : std::pair{1.0, samples[static_cast<std::size_t>(kSamples - 1)]};
  Leg leg;
  leg.window = windowBetween(angleOf(a.via - q.start), angleOf(b.via - q.start));
  if (leg.window.width < min_width) return std::nullopt;
  leg.s_first = s0;
  leg.s_second = s1;
  leg.target_first = a.target;
  leg.target_second = b.target;
  leg.via_first = a.via;
  leg.via_second = b.via;
  if (q.ghost_target) {
    leg.object_window = {a.object_angle, b.object_angle - a.object_angle};
  }
  return leg;
}

std::optional<StrikeWindow> strikeWindow(Vec2 cue, Vec2 object, AngleWindow object_window,
                                         const Obstacles& obstacles, std::uint32_t ignore,
                                         double max_cut) {
  LegQuery q;
  q.start = cue;
  q.ghost_target = true;
  q.object = object;
  q.object_window = object_window;
  q.max_cut = max_cut;
  q.ignore = ignore;
  const std::optional<Leg> leg = solveLeg(q, obstacles);
  if (!leg) return std::nullopt;
  return StrikeWindow{leg->window, leg->object_window, leg->target_first, leg->target_second};
}

}  // namespace ghostball::agent::shots
