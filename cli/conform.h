// `ghostball conform`: runs fixture files of the shared FastFiz schema and compares the results
// with the README's recommended comparison (shared/fixtures/fastfiz/README.md).
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ghostball::cli {

struct CheckCount {
  int checked = 0;
  int matched = 0;
  void add(bool ok) {
    ++checked;
    matched += ok ? 1 : 0;
  }
};

struct CategoryReport {
  int cases = 0;
  CheckCount full;          // every applicable check of the case passed
  CheckCount outcome;       // precondition bits and outcome/exception, every case
  CheckCount final_state;   // non-sensitive ok cases: states exact, positions within tol
  CheckCount events;        // event sequence, where comparable (events_differ at 1e-12 false)
  CheckCount events_loose;  // otherwise: pocketed multiset and each ball's first event
  CheckCount sensitive;     // sensitive cases: cue strike data and first collision
};

struct ConformReport {
  std::string kind;  // "physics", "rules" or "codec"
  std::map<std::string, CategoryReport> categories;
  std::vector<std::string> mismatches;  // one line per failed check, in case order
  // Physics and oracle: non-throwing cases whose final table equals FastFiz's double for double.
  CheckCount bit_identical;
  // Physics: non-throwing cases whose whole event log matches strictly (1e-9 s, 1e-6 relative).
  CheckCount events_strict_all;
  int matched = 0;
  int total = 0;
};

// Throws std::runtime_error for a file that is not in a known fixture schema.
ConformReport conformPhysics(const nlohmann::json& fixture);  // conform.cpp
ConformReport conformRules(const nlohmann::json& fixture);    // conform_rules.cpp
ConformReport conformCodec(const nlohmann::json& fixture);    // conform_codec.cpp
// A physics/rules/codec JSON fixture, or an oracle-finals text file (.txt or .txt.gz).
ConformReport conformFile(const std::string& path);

// Per-category table, the first `max_mismatches` mismatches, for physics and oracle files the
// line "conform: <kind> bit_identical=<B> of <F>" (F: cases that did not throw), and the last
// line "conform: <kind> matched=<M> total=<N>".
void printReport(std::ostream& os, const ConformReport& report, int max_mismatches);

}  // namespace ghostball::cli
