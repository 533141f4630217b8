// The FastFiz fixtures are the independent check of the physics (shared/fixtures/fastfiz).
#include <catch2/catch.hpp>

#include <iostream>

#include "cli/conform.h"

using ghostball::cli::conformFile;

TEST_CASE("physics.json conforms to FastFiz 0.2 at the issue's thresholds", "[conformance]") {
  const auto report = conformFile(GHOSTBALL_FIXTURES_DIR "/physics.json");
  ghostball::cli::printReport(std::cout, report, 10);
  REQUIRE(report.total == 1800);
  int outcome_matched = 0, final_checked = 0, final_matched = 0, events_checked = 0,
      events_matched = 0;
  for (const auto& [name, c] : report.categories) {
    outcome_matched += c.outcome.matched;
    final_checked += c.final_state.checked;
    final_matched += c.final_state.matched;
    events_checked += c.events.checked;
    events_matched += c.events.matched;
  }
  CHECK(outcome_matched == report.total);
  CHECK(final_matched >= 0.995 * final_checked);
  CHECK(events_matched >= 0.98 * events_checked);
}
