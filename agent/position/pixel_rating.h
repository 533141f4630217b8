// Pixelwise position rating (issue 5 item 5, thesis §2.3.1, figure 2.6): for each point of a grid
// on the table where the cue ball could rest, the margin of the easiest direct shot available to
// a player from there (the maximum, as JPool does), built on agent/shots.
//
// The object balls' pocket windows do not depend on the cue ball, so they are found once per
// table; each cell then only solves the cue ball's leg to the ghost balls, against the few balls
// near its path, and skips pocketing ways whose margin cannot beat the best found so far.
#pragma once

#include <cstdint>
#include <vector>

#include "agent/position/pocket_ways.h"
#include "agent/shots/geometry.h"
#include "physics/table_state.h"

namespace ghostball::agent::position {

using physics::BallId;
using physics::Pocket;
using physics::Vec2;

struct PixelOptions {
  double cell = 0.01;                  // m, grid spacing
  std::uint32_t pocketable = 0xFFFEu;  // bit k: ball k may be pocketed (and struck first)
  double max_cut_deg = 80.0;
  double min_margin_deg = 0.01;
};

// One cell: `margin_deg` of its easiest direct shot (0: none), or kUnrated when a cue ball at its
// centre would overlap a ball.
struct PixelCell {
  float margin_deg = 0.0f;
  BallId ball = physics::kUnknownBall;  // the easiest shot's ball and pocket
  Pocket pocket = Pocket::kUnknown;
};
inline constexpr float kUnrated = -1.0f;

// Cells cover the cue ball's centre area [R, W − R] × [R, L − R]; cell (i, j) is centred at
// origin + ((i + ½)·cell, (j + ½)·cell), i along x, j along y.
struct PixelGrid {
  double cell = 0.01;
  Vec2 origin;
  int nx = 0;
  int ny = 0;
  std::vector<PixelCell> cells;  // row-major: index j·nx + i

  const PixelCell& at(int i, int j) const {
    return cells[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) +
                 static_cast<std::size_t>(i)];
  }
  Vec2 centre(int i, int j) const { return origin + Vec2{(i + 0.5) * cell, (j + 0.5) * cell}; }
  // The cell containing `p`, or false when off the grid.
  bool cellOf(Vec2 p, int& i, int& j) const;
  float maxMargin() const;
};

// A player's pocketing ways on one table, reusable for many cue ball positions.
class PixelRater {
 public:
  // The table's balls other than the cue ball stay put; the cue ball is taken off the table.
  // `known`: pocket windows of `table` already found (directPocketWays).
  void reset(const physics::TableState& table, const PixelOptions& options,
             const KnownWindows* known = nullptr);
  // The easiest direct shot with the cue ball at `cue` (not checked for overlaps).
  PixelCell rate(Vec2 cue) const;
  // Fills `grid` (reusing its storage).
  void rateGrid(PixelGrid& grid) const;

 private:
  struct Way : PocketWay {
    Vec2 ghost_first, ghost_second;  // the ghost balls at the window's edges
    Vec2 dir_first, dir_second;      // the object ball's directions there
  };
  PixelOptions options_;
  shots::Obstacles obstacles_;     // without the cue ball
  std::vector<PocketWay> direct_;  // scratch: the ways in table order
  std::vector<Way> ways_;          // widest pocket window first
  double cos_max_cut_ = 0.0;
};

// Convenience: a fresh rater and grid.
PixelGrid pixelRating(const physics::TableState& table, const PixelOptions& options);

}  // namespace ghostball::agent::position
