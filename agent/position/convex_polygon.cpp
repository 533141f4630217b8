#include "agent/position/convex_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ghostball::agent::position {

bool ConvexPolygon::push(Vec2 p) {
  if (count >= kPolygonMaxVertices) return false;
  v[static_cast<std::size_t>(count++)] = p;
  return true;
}

double ConvexPolygon::area() const {
  double twice = 0.0;
  for (int i = 0; i < count; ++i) twice += cross((*this)[i], (*this)[(i + 1) % count]);
  return 0.5 * twice;
}

Vec2 ConvexPolygon::centroid() const {
  if (count == 0) return {};
  // The area-weighted centroid of the fan of triangles about the first vertex; the vertex mean
  // for degenerate (zero-area) polygons.
  const Vec2 o = v[0];
  double twice = 0.0;
  Vec2 sum;
  for (int i = 1; i + 1 < count; ++i) {
    const Vec2 a = (*this)[i] - o;
    const Vec2 b = (*this)[i + 1] - o;
    const double w = cross(a, b);
    twice += w;
    sum += (a + b) * (w / 3.0);
  }
  if (std::abs(twice) < 1e-18) {
    Vec2 mean;
    for (int i = 0; i < count; ++i) mean += (*this)[i];
    return mean / count;
  }
  return o + sum / twice;
}

bool ConvexPolygon::contains(Vec2 p, double tolerance) const {
  if (count < 3) return false;
  for (int i = 0; i < count; ++i) {
    const Vec2 a = (*this)[i];
    const Vec2 e = (*this)[(i + 1) % count] - a;
    const double len = norm(e);
    if (len == 0.0) continue;
    if (cross(e, p - a) < -tolerance * len) return false;
  }
  return true;
}

bool clipHalfPlane(const ConvexPolygon& poly, Vec2 normal, double offset, ConvexPolygon& out) {
  out.count = 0;
  for (int i = 0; i < poly.count; ++i) {
    const Vec2 a = poly[i];
    const Vec2 b = poly[(i + 1) % poly.count];
    const double da = dot(normal, a) - offset;
    const double db = dot(normal, b) - offset;
    if (da <= 0.0 && !out.push(a)) return false;
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
      if (!out.push(a + (b - a) * (da / (da - db)))) return false;
    }
  }
  if (out.count < 3) out.count = 0;
  return true;
}

std::optional<SegmentRange> clipSegment(const ConvexPolygon& poly, Vec2 a, Vec2 b) {
  if (poly.count < 3) return std::nullopt;
  double t0 = 0.0;
  double t1 = 1.0;
  const Vec2 d = b - a;
  for (int i = 0; i < poly.count; ++i) {
    const Vec2 p = poly[i];
    const Vec2 e = poly[(i + 1) % poly.count] - p;
    // Inside: cross(e, x − p) ≥ 0 along the segment, f(t) = f0 + t·fd.
    const double f0 = cross(e, a - p);
    const double fd = cross(e, d);
    if (fd == 0.0) {
      if (f0 < 0.0) return std::nullopt;
      continue;
    }
    const double t = -f0 / fd;
    if (fd > 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return std::nullopt;
  }
  return SegmentRange{t0, t1};
}

double intersectionArea(const ConvexPolygon& a, const ConvexPolygon& b) {
  ConvexPolygon cur = a;
  ConvexPolygon next;
  for (int i = 0; i < b.count && cur.count >= 3; ++i) {
    const Vec2 p = b[i];
    const Vec2 e = b[(i + 1) % b.count] - p;
    const Vec2 n{e.y, -e.x};  // inside: cross(e, x − p) ≥ 0, i.e. dot(n, x) ≤ dot(n, p)
    // A convex clip of a convex polygon adds at most one vertex; beyond the capacity the area
    // cannot be computed exactly, so fall back to the smaller polygon's (an upper bound).
    if (!clipHalfPlane(cur, n, dot(n, p), next)) return std::min(a.area(), b.area());
    cur = next;
  }
  return cur.count >= 3 ? cur.area() : 0.0;
}

namespace {

// True when some edge of `a` separates the polygons (with `tolerance` of overlap allowed).
bool separatedByEdgeOf(const ConvexPolygon& a, const ConvexPolygon& b, double tolerance) {
  for (int i = 0; i < a.count; ++i) {
    const Vec2 p = a[i];
    const Vec2 e = a[(i + 1) % a.count] - p;
    const double len = norm(e);
    if (len == 0.0) continue;
    // `a` lies where cross(e, x − p) ≥ 0: `b` is separated when no vertex of it reaches more
    // than `tolerance` into that side.
    double deepest = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < b.count; ++k) deepest = std::max(deepest, cross(e, b[k] - p) / len);
    if (deepest <= tolerance) return true;
  }
  return false;
}

}  // namespace

bool overlaps(const ConvexPolygon& a, const ConvexPolygon& b, double tolerance) {
  if (a.count < 3 || b.count < 3) return false;
  return !separatedByEdgeOf(a, b, tolerance) && !separatedByEdgeOf(b, a, tolerance);
}

}  // namespace ghostball::agent::position
