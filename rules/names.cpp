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

}  // namespace

std::string_view shotResultName(ShotResult r) {
  for (const auto& n : kShotResults)
    if (n.value == r) return n.key;
  return "?";
}

std::string_view shotResultFastFizName(ShotResult r) {
  for (const auto& n : kShotResults)
    if (n.value == r) return n.fastfiz;
  return "?";
}

std::string_view endReasonName(EndReason r) {
  for (const auto& n : kEndReasons)
    if (n.value == r) return n.name;
  return "ended";
}

std::optional<EndReason> endReasonFromInt(std::int64_t value) {
  for (const auto& n : kEndReasons)
    if (static_cast<std::int64_t>(n.value) == value) return n.value;
  return std::nullopt;
}

std::string_view rulesetName(Ruleset r) {
  for (const auto& n : kRulesets)
    if (n.value == r) return n.name;
  return "fastfiz";
}

std::optional<Ruleset> rulesetFromName(std::string_view name) {
  for (const auto& n : kRulesets)
    if (n.name == name) return n.value;
  return std::nullopt;
}

}  // namespace ghostball::rules
