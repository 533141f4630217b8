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
#include <ctime>
#include <span>
#include <vector>

#include "agent/position/crossing_zones.h"
#include "agent/position/cue_path.h"
#include "agent/position/pixel_rating.h"
#include "agent/position/shape_zones.h"
#include "agent/shots/step_tree.h"
#include "physics/simulator.h"

namespace {

// Wall-clock and this thread's CPU time: on a machine shared with other jobs the CPU time is the
// figure that does not grow with the load average.
struct Stamp {
  std::chrono::steady_clock::time_point wall;
  double cpu_ms;
};
Stamp now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return {std::chrono::steady_clock::now(),
          static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6};
}

struct Times {
  std::vector<double> wall_ms, cpu_ms;
  void add(const Stamp& t0) {
    const Stamp t1 = now();
    wall_ms.push_back(std::chrono::duration<double, std::milli>(t1.wall - t0.wall).count());
    cpu_ms.push_back(t1.cpu_ms - t0.cpu_ms);
  }
  std::size_t size() const { return wall_ms.size(); }
};

void printTimes(const char* what, Times& t) {
  for (auto* v : {&t.wall_ms, &t.cpu_ms}) std::sort(v->begin(), v->end());
  const std::size_t n = t.size();
  std::printf(
      "%-12s wall median %.2f ms  p90 %.2f ms  max %.2f ms | cpu median %.2f ms  p90 %.2f "
      "ms  max %.2f ms\n",
      what, t.wall_ms[n / 2], t.wall_ms[n * 9 / 10], t.wall_ms[n - 1], t.cpu_ms[n / 2],
      t.cpu_ms[n * 9 / 10], t.cpu_ms[n - 1]);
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
  Times grid_ms, zone_ms, crossing_ms;
  double rated = 0.0;
  std::size_t zone_count = 0;
  double zone_area = 0.0;  // m²
  for (int i = 0; i < positions; ++i) {
    const auto table = shots::randomTable(static_cast<std::uint64_t>(1000 + i), 15);
    Stamp t0 = now();
    rater.reset(table, options);
    rater.rateGrid(grid);
    grid_ms.add(t0);
    t0 = now();
    zones.compute(table, zone_options);
    zone_ms.add(t0);
    int with_shot = 0;
    for (const auto& c : grid.cells) with_shot += c.margin_deg > 0.0f ? 1 : 0;
    rated += static_cast<double>(with_shot) / static_cast<double>(grid.cells.size());
    const auto& candidates = gen.generate(table, shot_options);
    if (!candidates.empty()) {
      ghostball::physics::TableState post = table;
      log.clear();
      const ghostball::physics::ShotParams naive{0.0, 0.0, 25.0, candidates[0].phi_deg, 2.5};
      if (sim.simulate(post, naive, &log).ok()) {
        t0 = now();
        position::cuePathFromLog(log, path);
        position::CrossingOptions co;
        co.exclude = shots::ballBit(candidates[0].ball) | shots::ballBit(candidates[0].first);
        const std::span<const position::Vec2> tail =
            path.first_contact < 0 ? std::span<const position::Vec2>{}
                                   : std::span<const position::Vec2>(path.points)
                                         .subspan(static_cast<std::size_t>(path.first_contact));
        crossings.compute(tail, zones.zones(), co);
        crossing_ms.add(t0);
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
  if (crossing_ms.size() > 0) printTimes("crossings", crossing_ms);
  return 0;
}
