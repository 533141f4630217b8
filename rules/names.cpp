#include "rules/names.h"

#include <array>

namespace ghostball::rules {
namespace {

struct ShotResultNames {
  ShotResult value;
  std::string_view key;
  std::string_view fastfiz;
};
constexpr std::array<ShotResultNames, 5> kShotResults{{
    {ShotResult::kOk, "ok", "SR_OK"},
    {ShotResult::kOkLostTurn, "ok_lost_turn", "SR_OK_LOST_TURN"},
    {ShotResult::kBadParams, "bad_params", "SR_BAD_PARAMS"},
    {ShotResult::kShotImpossible, "shot_impossible", "SR_SHOT_IMPOSSIBLE"},
    {ShotResult::kTimeout, "timeout", "SR_TIMEOUT"},
}};

struct EndReasonNames {
  EndReason value;
  std::string_view name;
};
constexpr std::array<EndReasonNames, 7> kEndReasons{{
    {EndReason::kNone, "ended"},
    {EndReason::kWon, "won"},
    {EndReason::kLost, "the loser's shot ended it"},
    {EndReason::kTime, "time"},
    {EndReason::kCrashed, "crashed"},
    {EndReason::kOffBreakTest, "off-break test"},
    {EndReason::kConceded, "concession"},
}};

struct RulesetNames {
  Ruleset value;
  std::string_view name;
};
constexpr std::array<RulesetNames, 2> kRulesets{{
    {Ruleset::kFastFiz, "fastfiz"},
    {Ruleset::kBca, "bca"},
}};

struct GameTypeNames {
  GameType value;
  std::string_view name;
};
constexpr std::array<GameTypeNames, 2> kGameTypes{{
    {GameType::kEightBall, "eight"},
    {GameType::kNineBall, "nine"},
}};

// The field of the row whose key field equals `key`, or `fallback`.
template <class Row, std::size_t N, class Key, class Field, class Result>
Result lookup(const std::array<Row, N>& table, Key Row::*key_field, const Key& key,
              Field Row::*field, Result fallback) {
  for (const Row& row : table)
    if (row.*key_field == key) return Result(row.*field);
  return fallback;
}

}  // namespace

std::string_view shotResultName(ShotResult r) {
  return lookup(kShotResults, &ShotResultNames::value, r, &ShotResultNames::key,
                std::string_view("?"));
}

std::string_view shotResultFastFizName(ShotResult r) {
  return lookup(kShotResults, &ShotResultNames::value, r, &ShotResultNames::fastfiz,
                std::string_view("?"));
}

std::string_view endReasonName(EndReason r) {
  return lookup(kEndReasons, &EndReasonNames::value, r, &EndReasonNames::name,
                std::string_view("ended"));
}

std::optional<EndReason> endReasonFromInt(std::int64_t value) {
  for (const auto& n : kEndReasons)
    if (static_cast<std::int64_t>(n.value) == value) return n.value;
  return std::nullopt;
}

std::string_view rulesetName(Ruleset r) {
  return lookup(kRulesets, &RulesetNames::value, r, &RulesetNames::name,
                std::string_view("fastfiz"));
}

std::optional<Ruleset> rulesetFromName(std::string_view name) {
  return lookup(kRulesets, &RulesetNames::name, name, &RulesetNames::value,
                std::optional<Ruleset>());
}

std::string_view gameTypeName(GameType g) {
  return lookup(kGameTypes, &GameTypeNames::value, g, &GameTypeNames::name,
                std::string_view("eight"));
}

std::optional<GameType> gameTypeFromName(std::string_view name) {
  return lookup(kGameTypes, &GameTypeNames::name, name, &GameTypeNames::value,
                std::optional<GameType>());
}

}  // namespace ghostball::rules
