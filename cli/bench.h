// `ghostball bench physics`: a fixed, seeded mix of shots timed on one thread, with a signature
// (a hash of every final state) that changes only when the physics does.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "physics/shot_params.h"
#include "physics/table_state.h"

namespace ghostball::cli {

struct BenchCase {
  physics::TableState state;
  physics::ShotParams shot;
};

struct Workload {
  std::string name;
  std::vector<BenchCase> cases;
};

// (b) breaks from dithered racks, v 4–10 m/s, theta 5–15°.
Workload breakWorkload(int count, std::uint64_t seed);
// (c) 3–8 object balls placed at random, v 1–3 m/s.
Workload typicalWorkload(int count, std::uint64_t seed);
// (a) every case of a physics fixture file.
Workload fixtureWorkload(const std::string& path);
// FastFiz's oracle-finals file: 10,000 shots on 2–16-ball tables and breaks.
Workload oracleWorkload(const std::string& path);

struct BenchResult {
  std::string name;
  int shots = 0;
  double seconds = 0.0;  // best repeat
  long events = 0;
  double simulated_seconds = 0.0;
  std::uint64_t signature = 0;
};

BenchResult runWorkload(const Workload& w, int repeats);
std::uint64_t combineSignatures(const std::vector<BenchResult>& results);
void printBench(std::ostream& os, const std::vector<BenchResult>& results);

}  // namespace ghostball::cli
