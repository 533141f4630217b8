// `ghostball match`: the one-command local match. Starts `ghostball-server serve` on a free
// loopback port with a temporary (or given) database, two `ghostball-agent` processes, creates
// the match through the server's protocol admin interface (create_match), shows a live line per
// game, prints the results table (the server's `results`), each player's decision times (median
// and total, from the agents' submitted events), the replay URLs and where the records are.
#pragma once

#include <cstdint>
#include <string>

namespace ghostball::cli {

struct MatchOptions {
  int games = 2;
  std::string p1 = "jpool";    // the main job shows the strong player (issue 19) ...
  std::string p2 = "greedy";   // ... against the baseline
  std::string db;              // empty: a temporary directory's match.db
  double clock = 600.0;        // s per player per game (0: no limit)
  double noise = 1.0;          // FastFiz Gaussian factor (0: none)
  std::string game = "eight";  // eight | nine
  std::string ruleset = "fastfiz";
  std::uint64_t seed = 1;
  double timeout = 0.0;    // s for the whole match (0: games × 2 × clock + 60, or 1 h)
  bool fast_kdf = true;    // the server's --fast-kdf: a local match needs no costly hashing
  std::string server_bin;  // default: next to this executable's build tree, then PATH
  std::string agent_bin;
  std::string log_level = "warn";
  bool view = false;  // keep the server and its replay viewer up after the match, until Ctrl-C
};

// 0 when every game finished; 1 on failure (a process died, timeout), with a message on stderr.
int runMatch(const MatchOptions& o);

}  // namespace ghostball::cli
