// Shape zones (issue 5 item 5, thesis §2.3.2, figures 2.7 and 2.8): a polygon approximation of
// the places the cue ball should stop at. For each pocketable ball with an open direct way into a
// pocket, a polar grid of cells spans 60 cm behind the ghost ball, ±45° about the pocket line
// extended backwards. Each cell is clipped to the cue ball's playable area and cut by every ball
// in the grid (one cut in front of it, one to each side), rated by the average of the rating at
// its corners and centre, and kept when its rating and area are large enough.
//
// Rating: a point's rating for a zone is the probability that a Gaussian aim error of
// `aim_sigma_deg` stays inside the cue ball's margin of error for that zone's own shot, aimed at
// the window's middle: erf((margin / 2) / (σ·√2)) in [0, 1]. The thesis leaves its [0, 1] scale
// unstated; this one is calibrated (rating_calibration, bench/rating_calibration.cpp):
// direct candidates played with thesis eq. 3.61's naive shot under FastFiz's noise drop as
// often as this predicts with σ = 0.14° at 2.5 m/s (0.10° at 4.5 m/s), so the rating is the
// chance of pocketing the next ball and the thesis's 0.4 threshold (§2.3.3) means 40 %. A zone
// is rated by its own ball and pocket (not the best shot from there) because the planner drops
// zones by their tag when the shot moves their ball.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "agent/position/convex_polygon.h"
#include "agent/position/pocket_ways.h"
#include "agent/shots/geometry.h"
#include "physics/constants.h"
#include "physics/table_state.h"

namespace ghostball::agent::position {

using physics::BallId;
using physics::Pocket;
using physics::Vec2;

struct ShapeZoneOptions {
  std::uint32_t pocketable = 0xFFFEu;  // bit k: ball k may be pocketed (and struck first)
  double length = 0.60;                // m, the grid's reach behind the ghost ball (§2.3.2)
  double half_angle_deg = 45.0;        // the grid's spread to each side (§2.3.2)
  // m, the grid's inner edge behind the ghost ball: a cue ball frozen to its object ball is no
  // position to aim for.
  double inner = 2.0 * physics::kBallRadius;
  int rings = 6;    // cells along the radius (~9 cm each by default)
  int sectors = 6;  // cells across (15° each by default)
  double max_cut_deg = 80.0;
  double min_window_deg = 0.01;  // the object ball's pocket window must be at least this wide
  // Aim error of the [0, 1] rating (see above; FastFiz's own σ_φ is 0.125°, thesis eq. 4.1).
  double aim_sigma_deg = 0.14;
  // Zones rated below are dropped: 0.3 is within the 30 % merging ratio of the crossing zones'
  // 0.4 threshold (§2.3.3), so nothing that could still count there is lost.
  double min_rating = 0.3;
  double min_area = 0.0005;  // m² (5 cm²), smaller pieces are dropped
};

struct ShapeZone {
  ConvexPolygon polygon;
  Vec2 lo, hi;          // its bounding box (quick rejection in contains)
  Vec2 centre;          // the polygon's centroid
  double area = 0.0;    // m²
  float rating = 0.0f;  // [0, 1], the mean of the corner and centre ratings
  // deg, the mean cue-ball margin of error at the same points: breaks ties between zones whose
  // ratings saturate near 1 (easy shots)
  float margin_deg = 0.0f;
  BallId ball = physics::kUnknownBall;  // the shot this zone gives position for
  Pocket pocket = Pocket::kUnknown;
  int ring = 0;  // the grid cell it was cut from (ring 0 nearest the ghost ball)
  int sector = 0;

  bool contains(Vec2 p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && polygon.contains(p);
  }
};

// Where to put the cue ball with ball in hand (thesis §4.4.2 builds on the zones).
struct Placement {
  Vec2 point;
  int zone = -1;            // index into ShapeZones::zones()
  float rating = 0.0f;      // the point's own rating for that zone's shot
  float margin_deg = 0.0f;  // and its cue-ball margin of error
};

// The [0, 1] rating of a cue-ball margin of error (see the file comment).
double marginRating(double margin_deg, double aim_sigma_deg);

// The cue ball's playable area: centre limits R from the cushions, minus the corner triangles
// beyond the corner pockets' mouths. A convex octagon.
const ConvexPolygon& playableArea();

class ShapeZones {
 public:
  // The zones of `table` for a player pocketing `options.pocketable`; the cue ball is ignored
  // (it is the ball that will move). Reuses its storage between calls.
  void compute(const physics::TableState& table, const ShapeZoneOptions& options);

  const std::vector<ShapeZone>& zones() const { return zones_; }
  // The best rating of the zones containing `p` whose ball is not in `exclude` (0 outside).
  double ratingAt(Vec2 p, std::uint32_t exclude = 0) const;
  bool contains(Vec2 p, std::uint32_t exclude = 0) const;
  // The highest-rated zone's (ties: the larger margin) best interior point (its centre or one of
  // the points half-way from the centre to a corner), or empty when there are no zones.
  std::optional<Placement> placement(std::uint32_t exclude = 0) const;
  // The rating of a cue ball at `cue` for pocketing `ball` in `pocket` directly: 0 when that way
  // is closed or was not considered.
  double pointRating(BallId ball, Pocket pocket, Vec2 cue) const;

 private:
  const PocketWay* findWay(BallId ball, Pocket pocket) const;
  double marginWay(const PocketWay& way, Vec2 cue) const;  // deg, 0 when closed
  double rateWay(const PocketWay& way, Vec2 cue) const;
  void addZones(const PocketWay& way);

  ShapeZoneOptions options_;
  shots::Obstacles obstacles_;  // without the cue ball
  std::vector<PocketWay> ways_;
  std::vector<ShapeZone> zones_;
  std::vector<ConvexPolygon> pieces_, next_pieces_;  // scratch
};

}  // namespace ghostball::agent::position
