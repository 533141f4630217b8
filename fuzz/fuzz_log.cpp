// parseLog on arbitrary bytes: never a crash or sanitizer report. The text formatLog writes for
// parsed entries parses again and is a fixpoint (numbers before the first table print with 6
// digits, so the first round may round them; later rounds change nothing).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz/fuzz_common.h"
#include "rules/game_codec.h"

using namespace ghostball;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto parsed = rules::parseLog(text);
  if (!parsed.ok()) {
    fuzz::check(parsed.error().position <= size, "error position beyond the input");
    return 0;
  }
  const std::string t1 = rules::formatLog(parsed.value());
  const auto p1 = rules::parseLog(t1);
  fuzz::check(p1.ok(), "written log does not parse", t1);
  const std::string t2 = rules::formatLog(p1.value());
  fuzz::check(t2 == t1, "written log is not a fixpoint", t1);
  return 0;
}
