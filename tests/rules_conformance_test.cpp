// rules.json (shared/fixtures/fastfiz): every case must match both ways, rules-only (the
// fixture's events and post-physics table fed to judgeShot) and full (our physics).
#include <catch2/catch.hpp>

#include <iostream>

#include "cli/conform.h"

TEST_CASE("rules.json conforms to FastFiz 0.2, rules-only and with the physics",
          "[rules][conformance]") {
  const auto report = ghostball::cli::conformFile(GHOSTBALL_FIXTURES_DIR "/rules.json");
  ghostball::cli::printReport(std::cout, report, 20);
  REQUIRE(report.total == 492);
  for (const auto& [name, c] : report.categories) {
    INFO("category " << name);
    CHECK(c.outcome.matched == c.cases);      // way (a), rules only
    CHECK(c.final_state.matched == c.cases);  // way (b), full
  }
  CHECK(report.matched == report.total);
}
