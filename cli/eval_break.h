// `ghostball break-search`: the offline particle-swarm break search (agent/break/break_search.h)
// with progress on stderr and the best break, its success and 95% CI on a fresh validation set,
// and the same figures for FastFiz's default break and the thesis's table 4.1 on stdout.
#pragma once

#include <cstdint>
#include <string>

#include "agent/break/break_search.h"

namespace ghostball::cli {

struct BreakSearchCliOptions {
  double noise = 1.0;  // × E_FastFiz; 0: none
  agent::BreakSearchOptions search;
  std::string ruleset = "fastfiz";
  std::string game = "eight";  // rules::gameTypeName: the rack broken
  std::string json;            // also write the results here
};

// The command line that reproduces a search, for the stored break's provenance.
std::string breakSearchCommand(const BreakSearchCliOptions& o);

int runBreakSearch(BreakSearchCliOptions o);

}  // namespace ghostball::cli
