// The one name table (rules/names.h) and the one seed-mixing function (physics/seed_mix.h).
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "physics/seed_mix.h"
#include "rules/names.h"

using namespace ghostball;

TEST_CASE("names: every ShotResult has a records key and FastFiz's identifier, all distinct",
          "[names]") {
  std::set<std::string> seen;
  for (int v = 0; v <= 4; ++v) {
    const auto r = static_cast<rules::ShotResult>(v);
    const std::string key(rules::shotResultName(r));
    const std::string fastfiz(rules::shotResultFastFizName(r));
    CHECK(key != "?");
    CHECK(fastfiz.rfind("SR_", 0) == 0);
    CHECK(seen.insert(key).second);
    CHECK(seen.insert(fastfiz).second);
  }
  CHECK(rules::shotResultName(rules::ShotResult::kOkLostTurn) == "ok_lost_turn");
  CHECK(rules::shotResultFastFizName(rules::ShotResult::kShotImpossible) == "SR_SHOT_IMPOSSIBLE");
}

TEST_CASE("names: end reasons read back from FastFiz's integers, unknown ones are refused",
          "[names]") {
  using rules::EndReason;
  for (const EndReason r : {EndReason::kWon, EndReason::kLost, EndReason::kTime,
                            EndReason::kCrashed, EndReason::kOffBreakTest, EndReason::kConceded}) {
    const auto back = rules::endReasonFromInt(static_cast<int>(r));
    REQUIRE(back.has_value());
    CHECK(*back == r);
    CHECK(rules::endReasonName(r) != "ended");
  }
  CHECK(static_cast<int>(EndReason::kConceded) == 8);  // spec §14: the records' integer
  CHECK(static_cast<int>(EndReason::kTime) == 3);
  CHECK_FALSE(rules::endReasonFromInt(5).has_value());
  CHECK_FALSE(rules::endReasonFromInt(-1).has_value());
  CHECK(rules::endReasonName(EndReason::kConceded) == "concession");
}

TEST_CASE("names: rulesets by name", "[names]") {
  CHECK(rules::rulesetFromName("bca") == rules::Ruleset::kBca);
  CHECK(rules::rulesetFromName(rules::rulesetName(rules::Ruleset::kFastFiz)) ==
        rules::Ruleset::kFastFiz);
  CHECK_FALSE(rules::rulesetFromName("BCA").has_value());
}

TEST_CASE("seeds: splitmix64 is SplitMix64's first output and mixSeed folds the parts in order",
          "[seeds]") {
  // SplitMix64 seeded with 0 yields 0xE220A8397B1DCDAF first (Vigna's reference).
  STATIC_REQUIRE(physics::splitmix64(0) == 0xE220A8397B1DCDAFull);
  const std::uint64_t a = 3, b = 4;
  CHECK(physics::mixSeed(7, {a, b}) ==
        physics::splitmix64(physics::splitmix64(physics::splitmix64(7) ^ a) ^ b));
  CHECK(physics::mixSeed(7, {a, b}) != physics::mixSeed(7, {b, a}));
  CHECK(physics::mixSeed(7, {}) == physics::splitmix64(7));
}
