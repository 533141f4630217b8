#include "cli/bench_planner.h"

#include <chrono>
#include <iomanip>
#include <limits>
#include <ostream>

#include "agent/planner/jpool_player.h"
#include "cli/eval.h"
#include "cli/fnv1a.h"
#include "physics/noise.h"

namespace ghostball::cli {

PlannerBenchResult runPlannerBench(const PlannerBenchOptions& o, std::ostream* verbose) {
  const auto positions = readPositionsFile(o.positions);
  agent::planner::PlannerParams params;
  if (!o.params_file.empty()) params = agent::planner::loadParams(o.params_file);
  // No deadline: the search stops at its sample budget only, whatever the machine's speed.
  params.unlimited_shot_seconds = std::numeric_limits<double>::infinity();
  agent::planner::JPoolPlanner planner(params, o.threads, o.seed);
  const physics::Noise noise =
      o.noise > 0.0 ? physics::Noise::fastfiz(o.noise) : physics::Noise::none();
  const int n = o.count > 0 ? std::min<int>(o.count, static_cast<int>(positions.size()))
                            : static_cast<int>(positions.size());
  PlannerBenchResult r;
  Fnv1a hash;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) {
    const agent::planner::Plan plan =
        planner.plan(positions[static_cast<std::size_t>(k)], noise, agent::Clock::unlimited(),
                     static_cast<std::uint64_t>(k));
    const rules::GameShot& s = plan.shot;
    hash.addValue(s.params.a);
    hash.addValue(s.params.b);
    hash.addValue(s.params.theta);
    hash.addValue(s.params.phi);
    hash.addValue(s.params.v);
    hash.addValue(static_cast<int>(s.ball));
    hash.addValue(static_cast<int>(s.pocket));
    hash.addValue(plan.place_cue);
    if (plan.place_cue) {
      hash.addValue(s.cue_x);
      hash.addValue(s.cue_y);
    }
    hash.addValue(static_cast<int>(s.decision));
    ++r.decisions;
    r.samples += plan.total_samples;
    if (verbose) {
      *verbose << std::setprecision(17) << k << " " << plan.kind << " ball " << int(s.ball)
               << " pocket " << int(s.pocket) << " a " << s.params.a << " b " << s.params.b
               << " theta " << s.params.theta << " phi " << s.params.phi << " v " << s.params.v
               << (plan.place_cue ? " cue " : "") << "\n";
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.signature = hash.h;
  return r;
}

void printPlannerBench(std::ostream& os, const PlannerBenchOptions& o,
                       const PlannerBenchResult& r) {
  os << "planner: " << r.decisions << " decisions on " << o.positions << ", noise x" << o.noise
     << ", seed " << o.seed << ", " << o.threads << " thread(s): " << std::fixed
     << std::setprecision(2) << r.seconds << " s, " << std::setprecision(0)
     << r.decisions / r.seconds * 60.0 << " decisions/min, "
     << static_cast<double>(r.samples) / r.seconds << " samples/s\n";
  os << "signature " << std::hex << r.signature << std::dec << "\n";
}

}  // namespace ghostball::cli
