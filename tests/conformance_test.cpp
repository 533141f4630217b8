// The FastFiz fixtures are the independent check of the physics (shared/fixtures/fastfiz).
#include <catch2/catch.hpp>

#include <iostream>

#include "cli/conform.h"
#include "cli/oracle.h"

using ghostball::cli::conformFile;

TEST_CASE("physics.json conforms to FastFiz 0.2 to the last bit", "[conformance]") {
  const auto report = conformFile(GHOSTBALL_FIXTURES_DIR "/physics.json");
  ghostball::cli::printReport(std::cout, report, 10);
  REQUIRE(report.total == 1800);
  CHECK(report.matched == report.total);
  int non_throwing = 0;
  for (const auto& [name, c] : report.categories) {
    INFO(name);
    CHECK(c.outcome.matched == c.outcome.checked);
    CHECK(c.final_state.matched == c.final_state.checked);
    CHECK(c.sensitive.matched == c.sensitive.checked);
    // Strict event sequences (times within 1e-9 s, data within 1e-6 relative) in every
    // category, breaks included; the README's loose fallback where FastFiz's own order is
    // chaotic at 1e-12°.
    CHECK(c.events.matched == c.events.checked);
    CHECK(c.events_loose.matched == c.events_loose.checked);
    non_throwing += c.final_state.checked + c.sensitive.checked;
  }
  // Every case that did not throw ends with FastFiz's doubles (its strings are exact).
  CHECK(report.bit_identical.checked == non_throwing);
  CHECK(report.bit_identical.checked == 1708);
  CHECK(report.bit_identical.matched == report.bit_identical.checked);
  // Being exact, the whole event log matches strictly in every non-throwing case, even where
  // the README falls back to the loose comparison.
  CHECK(report.events_strict_all.checked == 1708);
  CHECK(report.events_strict_all.matched == report.events_strict_all.checked);
}

TEST_CASE("oracle-finals: 10000 FastFiz shots end with FastFiz's doubles", "[conformance]") {
  const auto cases = ghostball::cli::readOracleFile(GHOSTBALL_FIXTURES_DIR "/oracle-finals.txt.gz");
  REQUIRE(cases.size() == 10000);
  const auto report = ghostball::cli::conformOracle(cases);
  ghostball::cli::printReport(std::cout, report, 10);
  CHECK(report.categories.at("oracle").outcome.matched == 10000);
  CHECK(report.bit_identical.matched == report.bit_identical.checked);
  CHECK(report.matched == 10000);
}
