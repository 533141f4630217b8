// Position analysis time (issue 5 bar: the pixelwise rating of a 1 cm grid < 50 ms) over seeded
// random positions (cue ball and 15 object balls, as shots_bench) for a solids player (balls
// 1..7): the pixel grid, the shape zones (thesis §2.3.2) of the same tables, and the crossing
// zones (§2.3.3) of the easiest candidate's cue path (its naive shot, eq. 3.61, at 2.5 m/s; the
// simulation itself is not timed).
//
// Usage: position_bench [positions] [cell_m]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <vector>

#include "agent/position/crossing_zones.h"
#include "agent/position/cue_path.h"
#include "agent/position/pixel_rating.h"
#include "agent/position/shape_zones.h"
#include "agent/shots/step_tree.h"
#include "physics/simulator.h"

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
  shots::ShotGenerator gen;
  shots::ShotOptions shot_options;
  shot_options.pocketable = shot_options.first_hit = options.pocketable;
  ghostball::physics::Simulator sim;
  ghostball::physics::EventLog log;
  position::CuePath path;
  position::CrossingZones crossings;
  std::size_t crossing_count = 0;
  std::vector<double> grid_ms, zone_ms, crossing_ms;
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
    const auto& candidates = gen.generate(table, shot_options);
    if (!candidates.empty()) {
      ghostball::physics::TableState post = table;
      log.clear();
      const ghostball::physics::ShotParams naive{0.0, 0.0, 25.0, candidates[0].phi_deg, 2.5};
      if (sim.simulate(post, naive, &log).ok()) {
        t0 = std::chrono::steady_clock::now();
        position::cuePathFromLog(log, path);
        position::CrossingOptions co;
        co.exclude = shots::ballBit(candidates[0].ball) | shots::ballBit(candidates[0].first);
        const std::span<const position::Vec2> tail =
            path.first_contact < 0 ? std::span<const position::Vec2>{}
                                   : std::span<const position::Vec2>(path.points)
                                         .subspan(static_cast<std::size_t>(path.first_contact));
        crossings.compute(tail, zones.zones(), co);
        crossing_ms.push_back(since(t0));
        crossing_count += crossings.zones().size();
      }
    }
    zone_count += zones.zones().size();
    for (const auto& z : zones.zones()) zone_area += z.area;
  }
  std::printf("positions %d  grid %dx%d (%.3f m)  cells with a shot %.1f%%\n", positions, grid.nx,
              grid.ny, options.cell, 100.0 * rated / positions);
  printTimes("pixel grid", grid_ms);
  std::printf("shape zones  %.1f zones, %.3f m² (summed) per position\n",
              static_cast<double>(zone_count) / positions, zone_area / positions);
  printTimes("shape zones", zone_ms);
  std::printf("crossings    %.2f zones above 0.4 per shot, %zu shots\n",
              static_cast<double>(crossing_count) /
                  static_cast<double>(std::max<std::size_t>(1, crossing_ms.size())),
              crossing_ms.size());
  if (!crossing_ms.empty()) printTimes("crossings", crossing_ms);
  return 0;
}
