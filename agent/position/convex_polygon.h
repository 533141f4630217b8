// Small convex polygons in the table plane (m), the shape of shape zones and crossing zones
// (thesis §2.3.2–2.3.3): half-plane clipping (Sutherland–Hodgman with one edge), segment
// clipping (Cyrus–Beck) and an overlap test by separating axes. Fixed capacity, no allocation.
#pragma once

#include <array>
#include <optional>

#include "physics/vec.h"

namespace ghostball::agent::position {

using physics::Vec2;

inline double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}

// Counter-clockwise vertices. Capacity: a shape-zone cell's 4 corners, the playable octagon's 8
// sides and 3 cuts for each nearby ball each add at most one vertex; a clip that would overflow
// reports it and the caller drops the piece (a zone may shrink, never grow).
inline constexpr int kPolygonMaxVertices = 24;

struct ConvexPolygon {
  std::array<Vec2, kPolygonMaxVertices> v{};
  int count = 0;

  const Vec2& operator[](int i) const { return v[static_cast<std::size_t>(i)]; }
  bool push(Vec2 p);    // false when full
  double area() const;  // m², ≥ 0 for counter-clockwise vertices
  Vec2 centroid() const;
  bool contains(Vec2 p, double tolerance = 1e-12) const;  // boundary included
};

// The part of `poly` where dot(normal, p) ≤ offset. False when the result would exceed the
// capacity (`out` is then unspecified). An empty result has count 0.
bool clipHalfPlane(const ConvexPolygon& poly, Vec2 normal, double offset, ConvexPolygon& out);

// The parameter range [t0, t1] ⊆ [0, 1] of the segment a → b inside `poly`, or empty.
struct SegmentRange {
  double t0 = 0.0;
  double t1 = 0.0;
};
std::optional<SegmentRange> clipSegment(const ConvexPolygon& poly, Vec2 a, Vec2 b);

// The area (m²) of the intersection of two counter-clockwise convex polygons.
double intersectionArea(const ConvexPolygon& a, const ConvexPolygon& b);

// True when the polygons intersect by more than `tolerance` (m) along every separating axis; a
// negative tolerance also counts polygons that touch or are less than −tolerance apart.
bool overlaps(const ConvexPolygon& a, const ConvexPolygon& b, double tolerance = 1e-9);

}  // namespace ghostball::agent::position
