// Position analysis time (issue 5 bar: the pixelwise rating of a 1 cm grid < 50 ms) over seeded
// random positions (cue ball and 15 object balls, as shots_bench) for a solids player (balls
// 1..7): the pixel grid, and the shape zones (thesis §2.3.2) of the same tables.
//
// Usage: position_bench [positions] [cell_m]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "agent/position/pixel_rating.h"
#include "agent/position/shape_zones.h"
#include "agent/shots/step_tree.h"

namespace {

void printTimes(const char* what, std::vector<double>& millis) {
  std::sort(millis.begin(), millis.end());
  const std::size_t n = millis.size();
  std::printf("%-12s median %.2f ms  p90 %.2f ms  max %.2f ms\n", what, millis[n / 2],
              millis[n * 9 / 10], millis[n - 1]);
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ghostball::agent;
  const int positions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 100;
  position::PixelOptions options;
  options.pocketable = 0xFEu;
  if (argc > 2) options.cell = std::max(0.001, std::atof(argv[2]));
  position::ShapeZoneOptions zone_options;
  zone_options.pocketable = options.pocketable;
  position::PixelRater rater;
  position::PixelGrid grid;
  position::ShapeZones zones;
  std::vector<double> grid_ms, zone_ms;
  double rated = 0.0;
  std::size_t zone_count = 0;
  double zone_area = 0.0;  // m²
  for (int i = 0; i < positions; ++i) {
    const auto table = shots::randomTable(static_cast<std::uint64_t>(1000 + i), 15);
    auto t0 = std::chrono::steady_clock::now();
    rater.reset(table, options);
    rater.rateGrid(grid);
    grid_ms.push_back(since(t0));
    t0 = std::chrono::steady_clock::now();
    zones.compute(table, zone_options);
    zone_ms.push_back(since(t0));
    int with_shot = 0;
    for (const auto& c : grid.cells) with_shot += c.margin_deg > 0.0f ? 1 : 0;
    rated += static_cast<double>(with_shot) / static_cast<double>(grid.cells.size());
    zone_count += zones.zones().size();
    for (const auto& z : zones.zones()) zone_area += z.area;
  }
  std::printf("positions %d  grid %dx%d (%.3f m)  cells with a shot %.1f%%\n", positions, grid.nx,
              grid.ny, options.cell, 100.0 * rated / positions);
  printTimes("pixel grid", grid_ms);
  std::printf("shape zones  %.1f zones, %.3f m² (summed) per position\n",
              static_cast<double>(zone_count) / positions, zone_area / positions);
  printTimes("shape zones", zone_ms);
  return 0;
}
