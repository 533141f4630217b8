// `ghostball analyze STATE` (issue 5 item 6): the candidate shots of a position and an SVG of
// the table with the balls, the best shots' paths, the pixelwise position rating as a heat map,
// the shape zones and, for one chosen shot, its simulated cue-ball path with the crossing zones
// on it (the models: thesis figures 2.6, 2.7 and 2.10).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "agent/position/crossing_zones.h"
#include "agent/position/cue_path.h"
#include "agent/position/pixel_rating.h"
#include "agent/position/shape_zones.h"
#include "agent/shots/step_tree.h"
#include "rules/game_state.h"

namespace ghostball::cli {

struct AnalyzeOptions {
  std::string state;   // a FastFiz GameState string, or a file holding one
  std::string svg;     // output path; empty: no SVG
  int paths = 5;       // the best shots drawn
  int list = 30;       // the shots printed (0: all)
  double cell = 0.01;  // m, the heat map's grid
  bool zones = true;   // draw the shape zones
  // The candidate (1-based, as listed) whose naive shot (thesis eq. 3.61: a = b = 0, θ = 25°)
  // is simulated at `speed` to draw its cue path and crossing zones; 0: none.
  int shot = 0;
  double speed = 4.5;  // m/s
};

// What the SVG shows beyond the table, the paths and the heat map (each optional).
struct SvgLayers {
  const agent::position::ShapeZones* zones = nullptr;
  const agent::position::CuePath* cue_path = nullptr;
  const agent::position::CrossingZones* crossings = nullptr;
  std::uint32_t exclude = 0;  // zones of these balls are not drawn (the shot moves them)
};

// The GameState of `text_or_path`: the file's contents when it names a readable file, otherwise
// the text itself. Throws std::runtime_error with the codec's message on a bad state.
rules::GameState loadGameState(const std::string& text_or_path);

// The balls the player to move may pocket and strike first (agent::legalTargets) as a mask.
std::uint32_t playerMask(const rules::GameState& state);

// The SVG document (cli/table_svg.h): the table, a <g class="ball"> per ball in play (the only
// circles), the paths of the first `paths` shots of `gen` and `grid` as a heat map (darker: an
// easier shot); the shape zones tinted by rating with a ball→pocket tag per zone group, the cue
// path and its crossing zones when `layers` has them.
std::string analyzeSvg(const rules::GameState& state, const agent::shots::ShotGenerator& gen,
                       int paths, const agent::position::PixelGrid& grid,
                       const SvgLayers& layers = {});

// The balls a candidate shot involves besides the cue ball (pocketed, struck or kissed): their
// shape zones are not aimed for (thesis §2.3.3).
std::uint32_t shotBalls(const agent::shots::ShotGenerator& gen, const agent::shots::Shot& shot);

int runAnalyze(const AnalyzeOptions& options, std::ostream& out);

}  // namespace ghostball::cli
