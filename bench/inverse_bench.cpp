// inverse_bench: per inverse of agent/inverse, seeded round trips against the forward
// simulator (see round_trip.h): cases, solved, the fraction whose re-simulation ends within
// 1 mm of the target, the worst miss, and the median µs per inverse call (for the two chain
// rows, of the reach call only). Timings are wall-clock on a shared machine: note the load.
//
//   inverse_bench [--cases N] [--seed S]
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/support/round_trip.h"

int main(int argc, char** argv) {
  using namespace ghostball::agent::inverse;
  int cases = 2000;
  std::uint64_t seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if ((arg == "--cases" || arg == "--seed") && i + 1 < argc) {
      char* end = nullptr;
      const unsigned long long value = std::strtoull(argv[++i], &end, 10);
      if (*end != '\0' || (arg == "--cases" && (value == 0 || value > 1000000))) {
        std::fprintf(stderr, "inverse_bench: bad value for %s: %s\n", arg.c_str(), argv[i]);
        return 2;
      }
      if (arg == "--cases")
        cases = static_cast<int>(value);
      else
        seed = value;
    } else {
      std::fprintf(stderr, "usage: inverse_bench [--cases N] [--seed S]\n");
      return 2;
    }
  }
  std::printf("%-36s %6s %6s %9s %11s %9s\n", "inverse", "cases", "solved", "<=1mm", "worst (m)",
              "median us");
  for (int k = 0; k < kRoundTripCount; ++k) {
    const RoundTripStats s = runRoundTrip(static_cast<RoundTrip>(k), cases, seed);
    std::printf("%-36.*s %6d %6d %8.2f%% %11.3g %9.3f", static_cast<int>(s.name.size()),
                s.name.data(), s.cases, s.solved, 100.0 * s.fractionWithin(), s.worst_m,
                s.medianMicroseconds());
    if (static_cast<RoundTrip>(k) == RoundTrip::kShot)
      std::printf("  (two b roots: %d)", s.two_roots);
    if (static_cast<RoundTrip>(k) == RoundTrip::kSpeedToArrive)
      std::printf("  (unsolved, no V0 on a scan either: %d)", s.confirmed_unsolvable);
    std::printf("\n");
  }
  return 0;
}
