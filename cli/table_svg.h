// An SVG picture of the table (north, y = L, at the top): cloth, rails, the six pockets, numbered
// balls in their standard colours, and optional layers — ball trajectories as polylines, a
// heat map from agent/position/pixel_rating.h, where balls come to rest, and the position
// models of agent/position (shape zones, a cue path's crossing zones) with the candidate shots
// of agent/shots. Each ball is one <g class="ball" data-id="k"> element, so tools (and tests)
// can count and find them; the other layers draw no circles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "agent/position/crossing_zones.h"
#include "agent/position/pixel_rating.h"
#include "agent/position/shape_zones.h"
#include "agent/shots/step_tree.h"
#include "physics/table.h"
#include "physics/table_state.h"

namespace ghostball::cli {

// Which shape zones TableSvg::shapeZones draws, and whether it labels them.
struct ZoneStyle {
  std::uint32_t exclude = 0;  // bit k: ball k's zones are left out (a shot moves the ball)
  // A tooltip per zone and, in <g id="zone-tags">, one "ball→pocket" tag at the best-rated zone
  // of each ball and pocket.
  bool labels = false;
};

class TableSvg {
 public:
  explicit TableSvg(double px_per_m = 300.0);

  // Layers, drawn in this order whatever order they are added in: heat map, shape zones,
  // (pockets,) centre limits, candidate shots, trajectories, cue path, crossing zones, resting
  // places, balls, caption.
  void heatMap(const agent::position::PixelGrid& grid);
  // Each zone a polygon in its ball's colour, more opaque the better rated (thesis figure 2.7),
  // with data-ball / data-pocket / data-rating attributes.
  void shapeZones(const agent::position::ShapeZones& zones, const ZoneStyle& style = {});
  // A dashed outline R inside the cushions: how far a ball's centre reaches.
  void centreLimits();
  // The first `count` shots of `gen`, each leg a line from its start to the middle of its
  // target (in <g id="paths">): the best red, the others grey and fainter down the list, each
  // with a tooltip of its type, ball, pocket and margin.
  void candidateShots(const agent::shots::ShotGenerator& gen, int count);
  void trajectory(physics::BallId ball, const std::vector<physics::Vec2>& points_m);
  // A simulated cue-ball path (agent/position/cue_path.h), dashed white, in <g id="cue-path">.
  void cuePath(const std::vector<physics::Vec2>& points_m);
  // Crossing zones on a cue path (thesis figures 2.9, 2.10), in <g id="crossings">: every rhombus
  // outlined, the merged zones filled by rating, a cross at each zone's aiming point.
  void crossings(const agent::position::CrossingZones& crossings);
  void restingPlace(physics::BallId ball, physics::Vec2 pos_m);  // a dashed outline
  // The in-play balls of `table` (pocketed and off-table balls are not drawn). `called` gets a
  // ring; `called_pocket` is highlighted.
  void balls(const physics::TableState& table, physics::BallId called = physics::kUnknownBall,
             physics::Pocket called_pocket = physics::Pocket::kUnknown);
  // 9-ball: the ball to hit first gets a dashed white ring and data-lowest="1" (call before
  // balls()).
  void markLowest(physics::BallId ball) { lowest_ = ball; }
  void caption(const std::string& text);  // a line under the table

  std::string str() const;

 private:
  double px(double x_m) const;
  double py(double y_m) const;
  std::string points(const agent::position::ConvexPolygon& polygon) const;  // "x,y x,y …" px

  double scale_;  // px/m
  double width_ = 0.0, height_ = 0.0;
  std::string heat_, zones_, limits_, candidates_, paths_, cue_path_, crossings_, rests_, balls_,
      caption_;
  physics::Pocket called_pocket_ = physics::Pocket::kUnknown;
  physics::BallId lowest_ = physics::kUnknownBall;
  int caption_lines_ = 0;
};

// "#rrggbb" of a ball: the cue ball white, 1–8 the solid colours, 9–15 the same as 1–7.
const char* ballColour(physics::BallId id);

}  // namespace ghostball::cli
