// `ghostball render`: a picture of a position or of a recorded shot, as SVG (cli/table_svg.h).
//
//   ghostball render STATE [--params "a b theta phi v" [--cue "x y"]] [--heat] -o out.svg
//   ghostball render --game eight|nine [--seed N] -o rack.svg
//   ghostball render --db games.db --game-id ID --shot K [--heat] -o out.svg
//
// STATE is a FastFiz GameState string or a file holding one; --params simulates that shot from
// it. Without STATE, --game draws the game's racked state (the dither seeded by --seed); with
// it, --game must name STATE's game. A 9-ball picture rings the lowest ball and captions it
// with the fouls in a row. With --db, shot K (1-based, submission order, as the viewer numbers
// them) is simulated again from its recorded state and executed parameters. Either way the picture
// shows the balls before the strike, every moving ball's trajectory and where it came to rest.
// --heat adds the pixelwise position rating (agent/position/pixel_rating.h) for the player to move;
// --zones their shape zones (agent/position/shape_zones.h).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/table_svg.h"
#include "rules/game_state.h"
#include "rules/shot_replay.h"

namespace ghostball::cli {

struct RenderOptions {
  std::string state;       // GameState string or file; used when db is empty
  std::string params;      // "a b theta phi v" to simulate from `state`; empty: the position only
  std::string cue;         // "x y" (m): the cue placement when the state requires one; default:
                           // where the state has the cue ball
  std::string game;        // "eight" | "nine"; empty: STATE's own (a rack needs it)
  std::uint64_t seed = 1;  // the rack's dither
  std::string db;
  std::int64_t game_id = 0;
  std::int64_t shot = 0;
  bool heat = false;
  bool zones = false;
  double cell = 0.01;       // m, the heat map's grid
  double px_per_m = 300.0;  // picture scale
  std::string out;          // file, or "-" for stdout
};

// Samples of every ball's path during `replay` (s between samples, plus every event time):
// one polyline per ball that moved, then its resting place, drawn on `svg`.
void drawTrajectories(TableSvg& svg, const rules::ShotReplay& replay, double step_s = 1.0 / 200.0);

// Registers the `render` subcommand on `app`, filling `options` (main.cpp dispatches on it).
CLI::App* addRenderCommand(CLI::App& app, RenderOptions& options);

// Returns 0 on success; 1 with a message on `err` for bad input (unreadable state or database,
// no such game or shot, an unwritable output).
int runRender(const RenderOptions& options, std::ostream& out, std::ostream& err);

}  // namespace ghostball::cli
