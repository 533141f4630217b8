// An SVG picture of the table (north, y = L, at the top): cloth, rails, the six pockets, numbered
// balls in their standard colours, and optional layers — ball trajectories as polylines, a
// heat map from agent/position/pixel_rating.h, where balls come to rest. Each ball is one
// <g class="ball" data-id="k"> element, so tools (and tests) can count and find them.
#pragma once

#include <string>
#include <vector>

#include "agent/position/pixel_rating.h"
#include "agent/position/shape_zones.h"
#include "physics/table.h"
#include "physics/table_state.h"

namespace ghostball::cli {

class TableSvg {
 public:
  explicit TableSvg(double px_per_m = 300.0);

  // Layers, drawn in this order whatever order they are added in: heat map, shape zones,
  // trajectories, resting places, balls, caption.
  void heatMap(const agent::position::PixelGrid& grid);
  // Each zone a polygon in its ball's colour, more opaque the better rated (thesis figure 2.7),
  // with data-ball / data-pocket / data-rating attributes.
  void shapeZones(const agent::position::ShapeZones& zones);
  void trajectory(physics::BallId ball, const std::vector<physics::Vec2>& points_m);
  void restingPlace(physics::BallId ball, physics::Vec2 pos_m);  // a dashed outline
  // The in-play balls of `table` (pocketed and off-table balls are not drawn). `called` gets a
  // ring; `called_pocket` is highlighted.
  void balls(const physics::TableState& table, physics::BallId called = physics::kUnknownBall,
             physics::Pocket called_pocket = physics::Pocket::kUnknown);
  void caption(const std::string& text);  // a line under the table

  std::string str() const;

 private:
  double px(double x_m) const;
  double py(double y_m) const;

  double scale_;  // px/m
  double width_ = 0.0, height_ = 0.0;
  std::string heat_, zones_, paths_, rests_, balls_, caption_;
  physics::Pocket called_pocket_ = physics::Pocket::kUnknown;
  int caption_lines_ = 0;
};

// "#rrggbb" of a ball: the cue ball white, 1–8 the solid colours, 9–15 the same as 1–7.
const char* ballColour(physics::BallId id);

}  // namespace ghostball::cli
