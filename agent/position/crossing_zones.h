// Crossing zones (issue 5 item 5, thesis §2.3.3, figures 2.9 and 2.10): where a cue-ball path
// passes through shape zones, the areas it could come to rest in there. Each crossing of the
// path with a shape zone gives a rhombus: its long diagonal from the entry to the exit point, its
// short one across the path at the crossing's middle, as wide as the sideways tolerance there
// ("the noise window of the cue ball is equally distributed to both sides"). Rhombi that overlap
// (or touch) and whose ratings differ by at most 30 % are merged; merged zones rated above 0.4 are
// kept. The planner (issue 8) aims to stop the cue ball at a zone's centre along the path.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "agent/position/convex_polygon.h"
#include "agent/position/shape_zones.h"

namespace ghostball::agent::position {

struct CrossingOptions {
  // Shape zones of these balls are ignored: the shot moves or pockets them (§2.3.3, "the shape
  // zones for ball 3 are ignored since they will no longer be present").
  std::uint32_t exclude = 0;
  // The sideways half-width of a rhombus at distance s along the path: min_half_width +
  // s·tan(spread_deg). The thesis gives no figure. Measured (crossing_calibration, naive shots
  // under FastFiz noise): the median sideways offset of the noisy halting points from the path
  // grows from 3.0 cm near the contact to 5.0 cm at s = 1.3 m at 2.5 m/s (1.4 → 2.4 cm at
  // 1.5 m/s; 7–9 cm at 4.5 m/s), i.e. about R + s·tan 1°: the rhombus's width holds half the
  // halting points at position-play speeds. Pass wider values for strong shots.
  double min_half_width = physics::kBallRadius;  // m
  double spread_deg = 1.0;
  double merge_ratio = 0.30;  // merged when |a − b| ≤ ratio·max(a, b) (§2.3.3)
  double min_rating = 0.40;   // kept when rated above this (§2.3.3)
  double min_area = 0.0;      // m², kept when at least this large
};

struct Rhombus {
  ConvexPolygon polygon;  // entry, right corner, exit, left corner (counter-clockwise)
  Vec2 entry, exit;
  Vec2 centre;           // the path's point half-way (along it) from entry to exit
  double s_entry = 0.0;  // m along the path
  double s_exit = 0.0;
  double half_width = 0.0;  // m
  double area = 0.0;        // m²
  double rating = 0.0;      // the crossed shape zone's
  int zone = -1;            // index into the shape zones given to compute()
  BallId ball = physics::kUnknownBall;
  Pocket pocket = Pocket::kUnknown;
};

struct CrossingZone {
  int first = 0;  // its rhombi: CrossingZones::rhombi()[first, first + count)
  int count = 0;
  double s_begin = 0.0;   // m along the path: the first entry …
  double s_end = 0.0;     // … the last exit
  double s_centre = 0.0;  // their middle: where to aim the cue ball's stop
  Vec2 centre;            // the path's point at s_centre
  // "rated by its area and the average rating of the shape zones it crosses" (§2.3.3): `rating`
  // is that average; `area` is filtered by min_area.
  double rating = 0.0;
  double area = 0.0;  // m², the union's (pairwise inclusion–exclusion, ≥ largest rhombus)
  std::uint32_t balls = 0;  // bit k: a zone of ball k is crossed
};

class CrossingZones {
 public:
  // `path`: the cue ball's positions (m) from where it can first stop (after its first contact)
  // on; `zones`: the shape zones. Reuses its storage between calls.
  void compute(std::span<const Vec2> path, std::span<const ShapeZone> zones,
               const CrossingOptions& options);

  const std::vector<CrossingZone>& zones() const { return zones_; }  // by s_centre
  const std::vector<Rhombus>& rhombi() const { return kept_; }
  // Every crossing before merging and filtering (for drawing and tests).
  const std::vector<Rhombus>& allRhombi() const { return rhombi_; }
  bool contains(const CrossingZone& z, Vec2 p) const;
  // The best-rated zone containing `p`, or −1.
  int zoneAt(Vec2 p) const;
  // The path's point at arc length s (m), clamped to its ends.
  Vec2 pointAt(double s) const;

 private:
  void addCrossing(double s0, double s1, int zone, const ShapeZone& z);

  CrossingOptions options_;
  std::vector<Vec2> path_;
  std::vector<double> arc_;  // m, the arc length at each path point
  std::vector<Rhombus> rhombi_;
  std::vector<Rhombus> kept_;
  std::vector<CrossingZone> zones_;
  std::vector<int> parent_;  // union–find over rhombi_
  std::vector<double> sum_;  // rating sums and counts of each root's group
  std::vector<int> size_;
};

}  // namespace ghostball::agent::position
