// `ghostball selfplay`: games between two players in process (no network, no server), with the
// server's noise model. For measuring players offline.
#pragma once

#include <cstdint>
#include <string>

namespace ghostball::cli {

struct SelfplayOptions {
  std::string p1 = "greedy";
  std::string p2 = "random";
  int games = 50;
  double noise = 1.0;  // FastFiz Gaussian factor; 0: no noise
  std::uint64_t seed = 1;
  bool verbose = false;
  std::string params_file;     // planner parameters (jpool); "" = defaults
  int threads = 1;             // planning threads per player
  std::string game = "eight";  // rules::gameTypeName
  bool p1_breaks_all = false;  // p1 breaks every game (off-break tests against the conceder)
};

int runSelfplay(const SelfplayOptions& o);

}  // namespace ghostball::cli
