#include "agent/position/crossing_zones.h"

#include <algorithm>
#include <cmath>

namespace ghostball::agent::position {
namespace {

using shots::ballBit;

constexpr double kJoin = 1e-9;         // m: inside stretches closer than this along the path join
constexpr double kMinCrossing = 1e-6;  // m: shorter crossings only graze a corner
// m: rhombi this close count as overlapping, so that the crossings of neighbouring cells of one
// shape-zone grid, which meet at a point of the path, merge.
constexpr double kTouch = 1e-6;

struct Box {
  double x0, y0, x1, y1;
};
Box boxOf(const ConvexPolygon& p) {
  Box b{p[0].x, p[0].y, p[0].x, p[0].y};
  for (int i = 1; i < p.count; ++i) {
    b.x0 = std::min(b.x0, p[i].x);
    b.y0 = std::min(b.y0, p[i].y);
    b.x1 = std::max(b.x1, p[i].x);
    b.y1 = std::max(b.y1, p[i].y);
  }
  return b;
}
bool segmentMisses(const Box& b, Vec2 p, Vec2 q) {
  return std::max(p.x, q.x) < b.x0 || std::min(p.x, q.x) > b.x1 || std::max(p.y, q.y) < b.y0 ||
         std::min(p.y, q.y) > b.y1;
}

bool similar(double a, double b, double ratio) {
  return std::abs(a - b) <= ratio * std::max(a, b);
}

}  // namespace

Vec2 CrossingZones::pointAt(double s) const {
  if (path_.empty()) return {};
  if (s <= 0.0) return path_.front();
  if (s >= arc_.back()) return path_.back();
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), s);
  const auto k = static_cast<std::size_t>(it - arc_.begin());  // arc_[k − 1] ≤ s < arc_[k]
  const double len = arc_[k] - arc_[k - 1];
  const double t = len > 0.0 ? (s - arc_[k - 1]) / len : 0.0;
  return path_[k - 1] + (path_[k] - path_[k - 1]) * t;
}

void CrossingZones::addCrossing(double s0, double s1, int zone, const ShapeZone& z) {
  if (s1 - s0 < kMinCrossing) return;
  Rhombus r;
  r.s_entry = s0;
  r.s_exit = s1;
  r.entry = pointAt(s0);
  r.exit = pointAt(s1);
  const double mid = 0.5 * (s0 + s1);
  r.centre = pointAt(mid);
  r.half_width =
      options_.min_half_width + mid * std::tan(physics::degreesToRadians(options_.spread_deg));
  // The short diagonal crosses the chord entry → exit at its middle, so the rhombus stays one
  // even where the path curves inside the zone.
  const Vec2 chord = r.exit - r.entry;
  const double len = norm(chord);
  if (len < kMinCrossing) return;
  const Vec2 left = Vec2{-chord.y, chord.x} * (r.half_width / len);
  const Vec2 middle = (r.entry + r.exit) * 0.5;
  r.polygon.push(r.entry);
  r.polygon.push(middle - left);
  r.polygon.push(r.exit);
  r.polygon.push(middle + left);
  r.area = len * r.half_width;  // half the product of the diagonals
  r.rating = z.rating;
  r.zone = zone;
  r.ball = z.ball;
  r.pocket = z.pocket;
  rhombi_.push_back(r);
}

void CrossingZones::compute(std::span<const Vec2> path, std::span<const ShapeZone> zones,
                            const CrossingOptions& options) {
  options_ = options;
  path_.assign(path.begin(), path.end());
  arc_.assign(path_.size(), 0.0);
  for (std::size_t k = 1; k < path_.size(); ++k) {
    arc_[k] = arc_[k - 1] + norm(path_[k] - path_[k - 1]);
  }
  rhombi_.clear();
  kept_.clear();
  zones_.clear();
  if (path_.size() < 2) return;

  // "a simple line-polygon overlap detection" (§2.3.3), per path segment; consecutive inside
  // stretches form one crossing, so a path that leaves and re-enters a zone crosses it twice.
  for (std::size_t zi = 0; zi < zones.size(); ++zi) {
    const ShapeZone& z = zones[zi];
    if ((options.exclude & ballBit(z.ball)) != 0 || z.polygon.count < 3) continue;
    const Box box = boxOf(z.polygon);
    bool open = false;
    double s0 = 0.0, s1 = 0.0;
    for (std::size_t k = 0; k + 1 < path_.size(); ++k) {
      std::optional<SegmentRange> in;
      if (!segmentMisses(box, path_[k], path_[k + 1])) {
        in = clipSegment(z.polygon, path_[k], path_[k + 1]);
      }
      if (!in) {
        if (open) addCrossing(s0, s1, static_cast<int>(zi), z);
        open = false;
        continue;
      }
      const double len = arc_[k + 1] - arc_[k];
      const double a = arc_[k] + in->t0 * len;
      const double b = arc_[k] + in->t1 * len;
      if (open && a <= s1 + kJoin) {
        s1 = b;
      } else {
        if (open) addCrossing(s0, s1, static_cast<int>(zi), z);
        open = true;
        s0 = a;
        s1 = b;
      }
    }
    if (open) addCrossing(s0, s1, static_cast<int>(zi), z);
  }
  std::stable_sort(rhombi_.begin(), rhombi_.end(),
                   [](const Rhombus& a, const Rhombus& b) { return a.s_entry < b.s_entry; });

  // Merging (§2.3.3): groups join when one's rhombus overlaps the other's and the groups'
  // mean ratings differ by at most merge_ratio. Deterministic: rhombi in path order.
  const int n = static_cast<int>(rhombi_.size());
  parent_.resize(static_cast<std::size_t>(n));
  sum_.resize(static_cast<std::size_t>(n));
  size_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    parent_[k] = i;
    sum_[k] = rhombi_[k].rating;
    size_[k] = 1;
  }
  const auto find = [this](int i) {
    while (parent_[static_cast<std::size_t>(i)] != i) {
      auto& p = parent_[static_cast<std::size_t>(i)];
      p = parent_[static_cast<std::size_t>(p)];
      i = p;
    }
    return i;
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < i; ++j) {
      const int ri = find(i);
      const int rj = find(j);
      if (ri == rj) continue;
      const auto ki = static_cast<std::size_t>(ri);
      const auto kj = static_cast<std::size_t>(rj);
      if (!similar(sum_[ki] / size_[ki], sum_[kj] / size_[kj], options.merge_ratio)) continue;
      if (!overlaps(rhombi_[static_cast<std::size_t>(i)].polygon,
                    rhombi_[static_cast<std::size_t>(j)].polygon, -kTouch)) {
        continue;
      }
      // The earlier group's root stays the root, so groups keep their path order.
      const int root = std::min(ri, rj);
      const int other = std::max(ri, rj);
      parent_[static_cast<std::size_t>(other)] = root;
      sum_[static_cast<std::size_t>(root)] += sum_[static_cast<std::size_t>(other)];
      size_[static_cast<std::size_t>(root)] += size_[static_cast<std::size_t>(other)];
    }
  }

  for (int root = 0; root < n; ++root) {
    if (find(root) != root) continue;
    CrossingZone cz;
    cz.first = static_cast<int>(kept_.size());
    cz.s_begin = rhombi_[static_cast<std::size_t>(root)].s_entry;
    double largest = 0.0;
    double sum = 0.0;
    for (int i = root; i < n; ++i) {
      if (find(i) != root) continue;
      const Rhombus& r = rhombi_[static_cast<std::size_t>(i)];
      for (int k = cz.first; k < cz.first + cz.count; ++k) {
        cz.area -= intersectionArea(kept_[static_cast<std::size_t>(k)].polygon, r.polygon);
      }
      cz.area += r.area;
      largest = std::max(largest, r.area);
      sum += r.rating;
      cz.s_begin = std::min(cz.s_begin, r.s_entry);
      cz.s_end = std::max(cz.s_end, r.s_exit);
      cz.balls |= ballBit(r.ball);
      kept_.push_back(r);
      ++cz.count;
    }
    cz.area = std::max(cz.area, largest);
    cz.rating = sum / cz.count;
    cz.s_centre = 0.5 * (cz.s_begin + cz.s_end);
    cz.centre = pointAt(cz.s_centre);
    if (cz.rating > options.min_rating && cz.area >= options.min_area) {
      zones_.push_back(cz);
    } else {
      kept_.resize(static_cast<std::size_t>(cz.first));
    }
  }
  std::stable_sort(zones_.begin(), zones_.end(), [](const CrossingZone& a, const CrossingZone& b) {
    return a.s_centre < b.s_centre;
  });
}

bool CrossingZones::contains(const CrossingZone& z, Vec2 p) const {
  for (int k = z.first; k < z.first + z.count; ++k) {
    if (kept_[static_cast<std::size_t>(k)].polygon.contains(p)) return true;
  }
  return false;
}

int CrossingZones::zoneAt(Vec2 p) const {
  int best = -1;
  for (int i = 0; i < static_cast<int>(zones_.size()); ++i) {
    const CrossingZone& z = zones_[static_cast<std::size_t>(i)];
    if (best >= 0 && z.rating <= zones_[static_cast<std::size_t>(best)].rating) continue;
    if (contains(z, p)) best = i;
  }
  return best;
}

}  // namespace ghostball::agent::position
