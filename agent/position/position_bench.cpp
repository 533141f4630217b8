// Pixelwise rating time (issue 5 bar: a 1 cm grid < 50 ms): the median over seeded random
// positions (cue ball and 15 object balls, as shots_bench) for a solids player (balls 1..7).
//
// Usage: position_bench [positions] [cell_m]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "agent/position/pixel_rating.h"
#include "agent/shots/step_tree.h"

int main(int argc, char** argv) {
  using namespace ghostball::agent;
  const int positions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 100;
  position::PixelOptions options;
  options.pocketable = 0xFEu;
  if (argc > 2) options.cell = std::max(0.001, std::atof(argv[2]));
  position::PixelRater rater;
  position::PixelGrid grid;
  std::vector<double> millis;
  double rated = 0.0;
  for (int i = 0; i < positions; ++i) {
    const auto table = shots::randomTable(static_cast<std::uint64_t>(1000 + i), 15);
    const auto t0 = std::chrono::steady_clock::now();
    rater.reset(table, options);
    rater.rateGrid(grid);
    const auto t1 = std::chrono::steady_clock::now();
    millis.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    int with_shot = 0;
    for (const auto& c : grid.cells) with_shot += c.margin_deg > 0.0f ? 1 : 0;
    rated += static_cast<double>(with_shot) / static_cast<double>(grid.cells.size());
  }
  std::sort(millis.begin(), millis.end());
  const std::size_t n = millis.size();
  std::printf(
      "positions %d  grid %dx%d (%.3f m)  median %.2f ms  p90 %.2f ms  max %.2f ms  "
      "cells with a shot %.1f%%\n",
      positions, grid.nx, grid.ny, options.cell, millis[n / 2], millis[n * 9 / 10], millis[n - 1],
      100.0 * rated / positions);
  return 0;
}
