// `ghostball bench planner`: jpool's decisions on a positions file at a fixed seed and noise,
// with a fixed sample budget and no deadline, so its signature (a hash of every decision) is
// the same on any machine and at any thread count. The pinned-decisions test asserts it.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

namespace ghostball::cli {

struct PlannerBenchOptions {
  std::string positions = "tests/data/runout_positions.txt";
  std::string params_file;  // planner parameters (default: the built-in defaults)
  double noise = 1.0;       // FastFiz noise factor the planner plans against
  std::uint64_t seed = 1;
  int threads = 1;
  int count = 0;  // positions to plan (0: all)
};

struct PlannerBenchResult {
  int decisions = 0;
  long samples = 0;  // Monte-Carlo samples in all
  double seconds = 0.0;
  std::uint64_t signature = 0;
};

// Plans every position (decision index = its number) and hashes each plan's shot parameters,
// called ball and pocket, cue placement and decision. Prints one line per decision when
// `verbose` is set.
PlannerBenchResult runPlannerBench(const PlannerBenchOptions& o, std::ostream* verbose);
void printPlannerBench(std::ostream& os, const PlannerBenchOptions& o, const PlannerBenchResult& r);

}  // namespace ghostball::cli
