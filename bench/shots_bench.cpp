// Candidate generation time (issue 5 bar: median < 2 ms per position for one player): 500
// seeded random positions with the cue ball and 15 object balls, default options (depth 2,
// cushions on), ball 1..7 pocketable and first-hit (a solids player).
//
// Usage: shots_bench [positions]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "agent/shots/step_tree.h"

int main(int argc, char** argv) {
  using namespace ghostball::agent::shots;
  const int positions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 500;
  ShotGenerator gen;
  ShotOptions options;
  options.pocketable = 0xFEu;  // balls 1..7
  options.first_hit = 0xFEu;
  std::vector<double> micros;
  std::size_t total_shots = 0;
  for (int i = 0; i < positions; ++i) {
    const auto table = randomTable(static_cast<std::uint64_t>(1000 + i), 15);
    const auto t0 = std::chrono::steady_clock::now();
    total_shots += gen.generate(table, options).size();
    const auto t1 = std::chrono::steady_clock::now();
    micros.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
  }
  std::sort(micros.begin(), micros.end());
  const std::size_t n = micros.size();
  std::printf("positions %d  median %.1f us  p90 %.1f us  max %.1f us  mean shots %.1f\n",
              positions, micros[n / 2], micros[n * 9 / 10], micros[n - 1],
              static_cast<double>(total_shots) / static_cast<double>(positions));
  return 0;
}
