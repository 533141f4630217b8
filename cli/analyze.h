// `ghostball analyze STATE` (issue 5 item 6): the candidate shots of a position and an SVG of
// the table with the balls, the best shots' paths and the pixelwise position rating as a heat
// map (the model: thesis figures 2.6 and 2.10).
#pragma once

#include <iosfwd>
#include <string>

#include "agent/position/pixel_rating.h"
#include "agent/shots/step_tree.h"
#include "rules/game_state.h"

namespace ghostball::cli {

struct AnalyzeOptions {
  std::string state;   // a FastFiz GameState string, or a file holding one
  std::string svg;     // output path; empty: no SVG
  int paths = 5;       // the best shots drawn
  int list = 30;       // the shots printed (0: all)
  double cell = 0.01;  // m, the heat map's grid
};

// The GameState of `text_or_path`: the file's contents when it names a readable file, otherwise
// the text itself. Throws std::runtime_error with the codec's message on a bad state.
rules::GameState loadGameState(const std::string& text_or_path);

// The balls the player to move may pocket and strike first (agent::legalTargets) as a mask.
std::uint32_t playerMask(const rules::GameState& state);

// The SVG document: the table, a circle per ball in play (and no other circles), the paths of
// the first `paths` shots of `gen` and `grid` as a heat map (darker: an easier shot).
std::string analyzeSvg(const rules::GameState& state, const agent::shots::ShotGenerator& gen,
                       int paths, const agent::position::PixelGrid& grid);

int runAnalyze(const AnalyzeOptions& options, std::ostream& out);

}  // namespace ghostball::cli
