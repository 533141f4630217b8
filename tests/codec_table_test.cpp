// The TableState codec (physics/table_codec.h): FastFiz's exact output, the server encoding,
// C++ `>>` number syntax, and one malformed input per error kind.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <locale>
#include <random>
#include <sstream>
#include <string>

#include "physics/table_codec.h"

using namespace ghostball::physics;

namespace {

CodecError errorOf(const std::string& text) {
  return parseTableState(text).error().code;
}

TableState twoBalls() {
  TableState t;
  t.setBall(0, BallState::kStationary, {0.5, 1.5});
  t.setBall(1, BallState::kPocketedSW, {0.038890872965260115, 0.038890872965260115});
  return t;
}

}  // namespace

TEST_CASE("TableState prints as FastFiz's toString, sticky precision and trailing spaces",
          "[codec]") {
  CHECK(formatTableState(TableState{}) == "0 ");
  CHECK(formatTableState(twoBalls()) ==
        "2 0.028575 1 0 0.5 1.5 0.028574999999999999706 5 1 0.038890872965260114835 "
        "0.038890872965260114835 ");
  // In a stream that already carries precision 20 (a log file), even the first radius is long.
  std::string s;
  bool precision20 = true;
  appendTableState(s, twoBalls(), precision20);
  CHECK(s.rfind("2 0.028574999999999999706 1 0 ", 0) == 0);
  // An empty table sets no precision.
  precision20 = false;
  appendTableState(s, TableState{}, precision20);
  CHECK_FALSE(precision20);
}

TEST_CASE("TableState server encoding: two spaces after N, 15 digits, no trailing space",
          "[codec]") {
  CHECK(formatTableStateServer(twoBalls()) ==
        "2  0.028575 1 0 0.5 1.5 0.028575 5 1 0.0388908729652601 0.0388908729652601");
  const auto p = parseTableState(formatTableStateServer(twoBalls()));
  REQUIRE(p.ok());
  CHECK(p.value().count == 2);
  CHECK(p.value().balls[1].pos.x == 0.0388908729652601);
}

TEST_CASE("TableState parses back exactly and keeps duplicates in order", "[codec]") {
  const auto p = parseTableState(formatTableState(twoBalls()));
  REQUIRE(p.ok());
  CHECK(p.value() == twoBalls());
  const auto d = parseTableState("2 0.028575 1 3 0.1 0.2 0.028575 1 3 0.3 0.4");
  REQUIRE(d.ok());
  CHECK(d.value().count == 2);
  CHECK(d.value().find(3)->pos.x == 0.1);
  CHECK(d.value().balls[0].vel == Vec2{});
}

TEST_CASE("numbers are read with C++ >> spelling rules", "[codec]") {
  // Any whitespace, any spelling `>>` accepts.
  const auto p = parseTableState("\t2\n+0.028575 01 0 .5 1.5e0\r\n0.028575e0 1 +1 5. -0 \v\f");
  REQUIRE(p.ok());
  CHECK(p.value().balls[0].pos == Vec2{0.5, 1.5});
  CHECK(p.value().balls[1].pos.x == 5.0);
  CHECK(std::signbit(p.value().balls[1].pos.y));
  // Each accepted token reads as `>>` reads it; each token `>>` cannot read whole is rejected.
  for (const char* token :
       {"+5",    "5.",  ".5",     "007",  "1E3",   "-0",      "1e-400", "4.9e-324",
        "1e308", "0.1", "-.5e-3", "5.e3", "1e309", "-1e309",  "1e",     "1e+",
        "0x10",  "nan", "inf",    "NAN",  "1.5.3", ".",       "+",      "-",
        "e5",    ".e5", "1,5",    "1..2", "--1",   "0.5-1.5", "1e5e",   "\x01"}) {
    double ours = 0;
    const CodecError e = parseDoubleToken(token, ours);
    std::istringstream is(token);
    is.imbue(std::locale::classic());
    double theirs = 0;
    is >> theirs;
    const bool whole = !is.fail() && is.peek() == std::char_traits<char>::eof();
    INFO(token);
    CHECK((e == CodecError::kNone) == whole);
    if (whole) CHECK(ours == theirs);
  }
  double v = 1;
  CHECK(parseDoubleToken("1e-400", v) == CodecError::kNone);  // underflow reads as 0, as >>
  CHECK(v == 0.0);
  CHECK(parseDoubleToken("1e309", v) == CodecError::kOutOfRange);
  CHECK(parseDoubleToken("0x10", v) == CodecError::kNotANumber);
  int i = 0;
  CHECK(parseIntToken("+7", i) == CodecError::kNone);
  CHECK(i == 7);
  CHECK(parseIntToken("-2147483648", i) == CodecError::kNone);
  CHECK(parseIntToken("2147483648", i) == CodecError::kOutOfRange);
  CHECK(parseIntToken("99999999999999999999999", i) == CodecError::kOutOfRange);
  CHECK(parseIntToken("1.0", i) == CodecError::kNotAnInteger);
  CHECK(parseIntToken("0x1", i) == CodecError::kNotAnInteger);
}

TEST_CASE("appendNumber is printf %.*g", "[codec]") {
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> mantissa(-10, 10);
  std::uniform_int_distribution<int> exponent(-320, 300);
  for (int k = 0; k < 3000; ++k) {
    const double v = mantissa(gen) * std::pow(10.0, exponent(gen));
    for (int precision : {6, 15, 20}) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*g", precision, v);
      REQUIRE(formatNumber(v, precision) == buf);
    }
  }
  CHECK(formatNumber(0.028575, 20) == "0.028574999999999999706");
  CHECK(formatNumber(177.356101348964, 6) == "177.356");
  CHECK(formatNumber(1e6, 6) == "1e+06");
  CHECK(formatNumber(-0.0, 6) == "-0");
}

TEST_CASE("malformed tables give typed errors with positions", "[codec][errors]") {
  const std::string ball = " 0.028575 1 0 0.5 1.5";
  CHECK(errorOf("") == CodecError::kTruncated);
  CHECK(errorOf("2" + ball) == CodecError::kTruncated);
  CHECK(errorOf("1 0.028575 1 0 0.5") == CodecError::kTruncated);
  CHECK(errorOf("1 0.028575 1 0 abc 1.5") == CodecError::kNotANumber);
  CHECK(errorOf("1 0.028575 1 0 nan 1.5") == CodecError::kNotANumber);
  CHECK(errorOf("1 0.028575 1 0 inf 1.5") == CodecError::kNotANumber);
  CHECK(errorOf("1 0.028575 1 0 0.5 1e999") == CodecError::kOutOfRange);
  CHECK(errorOf("1 0.028575 1 0 0x10 1.5") == CodecError::kNotANumber);
  CHECK(errorOf("1 0.028575 1 0 0.5-1.5") == CodecError::kNotANumber);
  CHECK(errorOf("1.5" + ball) == CodecError::kNotAnInteger);
  CHECK(errorOf("1 0.028575 1.0 0 0.5 1.5") == CodecError::kNotAnInteger);
  CHECK(errorOf("-1") == CodecError::kOutOfRange);
  CHECK(errorOf("1 0.028575 14 0 0.5 1.5") == CodecError::kUnknownBallState);
  CHECK(errorOf("1 0.028575 -1 0 0.5 1.5") == CodecError::kUnknownBallState);
  CHECK(errorOf("1 0.028575 1 16 0.5 1.5") == CodecError::kUnknownBallId);
  CHECK(errorOf("1 0.028575 1 -1 0.5 1.5") == CodecError::kUnknownBallId);
  CHECK(errorOf("1 0.03 1 0 0.5 1.5") == CodecError::kUnsupportedRadius);
  CHECK(errorOf("1" + ball + " x") == CodecError::kTrailingGarbage);
  CHECK(errorOf("1" + ball + " 7") == CodecError::kTrailingGarbage);
  CHECK(errorOf("0 0") == CodecError::kTrailingGarbage);
  CHECK(errorOf(std::string("0 \0", 3)) == CodecError::kTrailingGarbage);
  // Counts: FastFiz's own limit with its message, and this engine's.
  const auto many = parseTableState("101" + ball);
  CHECK(many.error().code == CodecError::kTooManyBalls);
  CHECK(many.error().message == "Too many balls on table!\n");
  CHECK(errorOf("100" + ball) == CodecError::kTooManyBallsForEngine);
  CHECK(errorOf("17" + ball) == CodecError::kTooManyBallsForEngine);
  CHECK(errorOf("2147483648") == CodecError::kOutOfRange);
  // Positions point at the offending token; truncation points at the end.
  const auto bad = parseTableState("1 0.028575 1 0 0.5 zz");
  CHECK(bad.error().position == 19);
  CHECK(describe(bad.error()).find("ball[0] y") != std::string::npos);
  CHECK(parseTableState("1 0.028575 1").error().position == 12);
  CHECK(parseTableState("1 0.028575 1 0 0.5 1.5 junk").error().position == 23);
}

TEST_CASE("sixteen balls fit, a full FastFiz rack string round-trips", "[codec]") {
  std::string s = "16";
  for (int id = 0; id < 16; ++id) s += " 0.028575 1 " + std::to_string(id) + " 0.5 0.5";
  const auto p = parseTableState(s);
  REQUIRE(p.ok());
  CHECK(p.value().count == 16);
  const std::string canonical = formatTableState(p.value());
  const auto again = parseTableState(canonical);
  REQUIRE(again.ok());
  CHECK(formatTableState(again.value()) == canonical);
}
