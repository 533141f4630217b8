// parseTableState on arbitrary bytes: never a crash or sanitizer report; a parsed table prints
// (FastFiz's toString) to a string that parses back to the same table and prints identically;
// the server encoding is a fixpoint after one round. Every token our number reader accepts is
// read identically by C++ `>>` (the FastFiz semantics the reader claims), and every token `>>`
// rejects is rejected by ours too.
#include <cstddef>
#include <cstdint>
#include <cmath>
#include <locale>
#include <sstream>
#include <string>
#include <string_view>

#include "fuzz/fuzz_common.h"
#include "physics/table_codec.h"

using namespace ghostball;

namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

void checkNumberToken(std::string_view token) {
  if (token.size() > 64) return;
  const std::string t(token);
  double ours = 0;
  const physics::CodecError e = physics::parseDoubleToken(token, ours);
  std::istringstream is(t);
  is.imbue(std::locale::classic());
  double theirs = 0;
  is >> theirs;
  const bool stream_ok = !is.fail();
  const bool stream_whole = stream_ok && is.peek() == std::char_traits<char>::eof();
  if (e == physics::CodecError::kNone) {
    fuzz::check(stream_whole, "a number we accept is not one whole `>>` number", t);
    fuzz::check(ours == theirs && std::signbit(ours) == std::signbit(theirs),
                "a number reads differently from `>>`", t);
  } else if (stream_whole) {
    // `>>` reads the whole token: ours may reject it only as out of range (`>>` then fails).
    fuzz::fail("`>>` reads a whole token that we reject", t);
  }
  int ours_i = 0;
  const physics::CodecError ei = physics::parseIntToken(token, ours_i);
  std::istringstream is_i(t);
  is_i.imbue(std::locale::classic());
  int theirs_i = 0;
  is_i >> theirs_i;
  const bool int_whole = !is_i.fail() && is_i.peek() == std::char_traits<char>::eof();
  fuzz::check((ei == physics::CodecError::kNone) == int_whole,
              "integer acceptance differs from `>>`", t);
  if (int_whole) fuzz::check(ours_i == theirs_i, "an integer reads differently from `>>`", t);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);

  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && isSpace(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !isSpace(text[i])) ++i;
    if (i > start) checkNumberToken(text.substr(start, i - start));
  }

  const auto parsed = physics::parseTableState(text);
  if (!parsed.ok()) {
    fuzz::check(parsed.error().position <= size, "error position beyond the input");
    return 0;
  }
  const physics::TableState& t = parsed.value();
  const std::string s1 = physics::formatTableState(t);
  const auto again = physics::parseTableState(s1);
  fuzz::check(again.ok(), "canonical string does not parse", s1);
  fuzz::check(again.value() == t, "canonical string parses to another table", s1);
  fuzz::check(physics::formatTableState(again.value()) == s1, "canonical is not a fixpoint", s1);

  const std::string server = physics::formatTableStateServer(t);
  const auto from_server = physics::parseTableState(server);
  fuzz::check(from_server.ok(), "server string does not parse", server);
  fuzz::check(physics::formatTableStateServer(from_server.value()) == server,
              "server string is not a fixpoint", server);
  return 0;
}
