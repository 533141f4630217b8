// parseGameState on arbitrary bytes: never a crash or sanitizer report. A parsed state prints to
// a string that parses back and prints identically; it differs from the parsed state only in the
// times, which print with 6 significant digits. The server encoding is a fixpoint too.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz/fuzz_common.h"
#include "physics/table_codec.h"
#include "rules/game_codec.h"

using namespace ghostball;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto parsed = rules::parseGameState(text);
  if (!parsed.ok()) {
    fuzz::check(parsed.error().position <= size, "error position beyond the input");
    return 0;
  }
  const rules::GameState& g = parsed.value();
  const std::string s1 = rules::formatGameState(g);
  const auto again = rules::parseGameState(s1);
  fuzz::check(again.ok(), "canonical string does not parse", s1);
  rules::GameState expected = g;
  physics::parseDoubleToken(physics::formatNumber(g.time_left, 6), expected.time_left);
  physics::parseDoubleToken(physics::formatNumber(g.time_left_opp, 6), expected.time_left_opp);
  fuzz::check(again.value() == expected, "canonical string parses to another state", s1);
  fuzz::check(rules::formatGameState(again.value()) == s1, "canonical is not a fixpoint", s1);

  const std::string server = rules::formatGameStateServer(g);
  const auto from_server = rules::parseGameState(server);
  fuzz::check(from_server.ok(), "server string does not parse", server);
  fuzz::check(rules::formatGameStateServer(from_server.value()) == server,
              "server string is not a fixpoint", server);
  return 0;
}
