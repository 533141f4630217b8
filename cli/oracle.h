// FastFiz's oracle-finals file (shared/fixtures/fastfiz/README.md, "oracle-finals.txt.gz"):
// shots with the exact final TableState FastFiz 0.2 produced, for bit-exactness at scale.
#pragma once

#include <string>
#include <vector>

#include "cli/conform.h"
#include "physics/shot_params.h"
#include "physics/table_state.h"

namespace ghostball::cli {

struct OracleCase {
  physics::TableState input;
  physics::ShotParams shot;
  std::string exception;  // FastFiz's exception type ("POOLFIZ_ERROR"), empty if it did not throw
  physics::TableState output;  // the final state when it did not throw
};

// Reads the file, gzip-compressed or plain. Throws std::runtime_error naming the line of the
// first malformed record (a truncated file fails at its last, partial line).
std::vector<OracleCase> readOracleFile(const std::string& path);

// Double for double: the same balls in the same vector order, with equal ids, states and
// positions (FastFiz's strings are exact, so parsing them gives FastFiz's doubles).
bool bitIdentical(const physics::TableState& got, const physics::TableState& want);

// Every case simulated and compared bit for bit; one category, "oracle".
ConformReport conformOracle(const std::vector<OracleCase>& cases);

}  // namespace ghostball::cli
