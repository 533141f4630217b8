// The one name table of the game layer's enumerations: what the records, the protocol, the
// tools and the viewer print for a ShotResult, an EndReason, a Ruleset or a GameType, and how a
// name is read back. Two spellings exist on purpose and only here: the records' and protocol's
// lower-case keys ("ok_lost_turn") and FastFiz's identifiers ("SR_OK_LOST_TURN") that the tools
// print.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "rules/game_state.h"

namespace ghostball::rules {

// Why a game ended: FastFiz's games.end_reason (spec §14), the integers on the wire and in the
// records. The values are FastFiz's; 5 and 6 are not used by its 8-ball server.
enum class EndReason : std::uint8_t {
  kNone = 0,          // not ended
  kWon = 1,           // the shooter's SR_OK reached a won state
  kLost = 2,          // the shooter's SR_OK_LOST_TURN reached a terminal state (it lost)
  kTime = 3,          // the shooter overran its clock (SR_TIMEOUT or the deadline timer)
  kCrashed = 4,       // nobody collected the pending state within clock + grace
  kOffBreakTest = 7,  // win-off-break match: a lost turn ends the game, no winner
  kConceded = 8,      // DEC_CONCEDE
};

std::string_view shotResultName(ShotResult r);         // "ok", "ok_lost_turn", ...
std::string_view shotResultFastFizName(ShotResult r);  // "SR_OK", "SR_OK_LOST_TURN", ...
std::string_view endReasonName(EndReason r);           // "won", "time", "concession", ...
// The reason for a recorded or received integer; nullopt for one FastFiz never writes.
std::optional<EndReason> endReasonFromInt(std::int64_t value);
std::string_view rulesetName(Ruleset r);  // "fastfiz", "bca"
std::optional<Ruleset> rulesetFromName(std::string_view name);
// The game's name in the records, the protocol and on every --game flag: "eight", "nine".
std::string_view gameTypeName(GameType g);
std::optional<GameType> gameTypeFromName(std::string_view name);

}  // namespace ghostball::rules
