// FastFiz's text form of a table (spec §12): parse and print, byte-identical to
// TableState::toString and to the server's database encoding, with typed errors.
//
// Reading follows C++ `>>` (FastFiz reads every format with it): tokens are separated by any
// C-locale whitespace, and a number may be spelled any way `>>` accepts — "+5", "5.", ".5",
// "007", "1E3", "-0", and an exponent that underflows (read as 0 or a subnormal, as strtod
// does). Where FastFiz would read garbage silently, this reader stops with an error instead:
//
// * every field must be a whole whitespace-separated token. `>>` would read "0.5-1.5" as two
//   numbers and "0x10" as 0 followed by garbage; here both are errors (kNotANumber), as are
//   "1e", "nan", "inf", and, for an integer field, "1.5";
// * a number beyond ±DBL_MAX (which `>>` also fails on) is kOutOfRange;
// * a missing field is kTruncated (FastFiz would keep zeros), and anything but whitespace after
//   the last field is kTrailingGarbage (FastFiz ignores it);
// * counts: more than 100 balls is FastFiz's own error, kTooManyBalls, with its message
//   "Too many balls on table!\n". 17 to 100 balls are accepted by FastFiz but not by this
//   engine, whose TableState holds 16: kTooManyBallsForEngine. A negative count (FastFiz reads
//   an empty table) is kOutOfRange;
// * values FastFiz would store without a check: a ball state outside Ball::State (0..13) is
//   kUnknownBallState, an id outside 0..15 is kUnknownBallId, and a radius other than
//   0.028575 (Ball keeps no radius here) is kUnsupportedRadius.
//
// FastFiz's fromString appends to the balls already in the table; parseTableState returns a
// new table (the game codecs always start from an empty one, as FastFiz's Factory does).
// Duplicate ids are kept, in order, as FastFiz keeps them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include "physics/table_state.h"

namespace ghostball::physics {

enum class CodecError : std::uint8_t {
  kNone = 0,
  kTruncated,              // the input ended before a required field
  kNotANumber,             // a field is not a decimal number in `>>` syntax (nan, inf, 0x.. too)
  kNotAnInteger,           // an integer field is not [+-]digits
  kOutOfRange,             // overflow, or a value outside its field's domain
  kTrailingGarbage,        // non-whitespace after the last field
  kTooManyBalls,           // more than 100 balls (FastFiz: "Too many balls on table!\n")
  kTooManyBallsForEngine,  // 17..100 balls: valid for FastFiz, more than this engine holds
  kUnknownBallState,       // not a Ball::State value (0..13)
  kUnknownBallId,          // not a ball id 0..15
  kUnsupportedRadius,      // a radius other than 0.028575
  kBadBoolean,             // a 0/1 field holds another integer
  kUnknownGameType,        // FastFiz: "Unidentified gameType"
  kIllegalTurnType,        // FastFiz: "Illegal turn type in input!\n"
  kUnknownNoiseType,       // FastFiz's Noise::Factory returns NULL (types other than 1 and 2)
  kUnknownEnumValue,       // a pocket or decision int that names no enumerator
  kBadLogLine,             // a log line with an unknown tag or a malformed quoted name
};

std::string_view codecErrorName(CodecError e);  // "kTruncated" → "truncated", etc.

struct ParseError {
  CodecError code = CodecError::kNone;
  std::size_t position = 0;  // byte offset of the offending token (input size when truncated)
  // FastFiz's own message for the errors FastFiz raises (kTooManyBalls, kUnknownGameType,
  // kIllegalTurnType, trailing newline included); otherwise a description naming the field.
  std::string message;
};

// "<name> at byte <position>: <message without trailing newline>".
std::string describe(const ParseError& e);

// A parsed value or the first error. Never throws; value() of a failed parse is the default.
template <class T>
class Parsed {
 public:
  Parsed(T value) : value_(std::move(value)) {}           // NOLINT: implicit by design
  Parsed(ParseError error) : error_(std::move(error)) {}  // NOLINT
  bool ok() const { return error_.code == CodecError::kNone; }
  explicit operator bool() const { return ok(); }
  const T& value() const { return value_; }
  T& value() { return value_; }
  const ParseError& error() const { return error_; }

 private:
  T value_{};
  ParseError error_{};
};

// The reader the codecs share: whitespace-separated tokens with `>>`-compatible numbers.
// After the first error every read fails and error() keeps that first error.
class TokenReader {
 public:
  explicit TokenReader(std::string_view text) : text_(text) {}

  bool readDouble(double& out, std::string_view field);
  bool readInt(int& out, std::string_view field);
  bool readBool(bool& out, std::string_view field);  // 0 or 1 (any `>>` spelling: "+1", "00")
  // The next raw token (for tags); kTruncated at the end of input.
  bool readToken(std::string_view& out, std::string_view field);
  // A double-quoted string without escapes ("AgentA"), as FastFiz's log writes agent names.
  bool readQuoted(std::string_view& out, std::string_view field);
  bool skipSpaceAndCheckEnd();  // true if only whitespace remains
  bool finish();                // kTrailingGarbage unless only whitespace remains

  bool fail(CodecError code, std::size_t position, std::string message);
  bool ok() const { return error_.code == CodecError::kNone; }
  const ParseError& error() const { return error_; }
  std::size_t position() const { return pos_; }
  std::size_t lastTokenStart() const { return last_start_; }  // of the last token read
  std::string_view text() const { return text_; }

 private:
  std::string_view nextToken(std::size_t& start);

  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t last_start_ = 0;
  ParseError error_{};
};

// Whether `token` is a whole number in `>>` syntax, and its value (correctly rounded, as
// strtod). Returns kNone, kNotANumber or kOutOfRange (beyond ±DBL_MAX).
CodecError parseDoubleToken(std::string_view token, double& out);
CodecError parseIntToken(std::string_view token, int& out);

// printf("%.<precision>g"), i.e. an ostream with that precision and default float format.
void appendNumber(std::string& out, double value, int precision);
std::string formatNumber(double value, int precision);

inline constexpr int kFastFizMaxBalls = 100;
inline constexpr int kStreamPrecision = 6;   // iostream default
inline constexpr int kStickyPrecision = 20;  // FastFiz's setprecision(20)
inline constexpr int kServerPrecision = 15;  // PostgreSQL float8 text

// Reads "N ball_1 … ball_N" (each ball "radius state id x y") from `in` into `out` (replaced).
bool readTableState(TokenReader& in, TableState& out);
Parsed<TableState> parseTableState(std::string_view text);

// TableState::toString, byte-identical: "N " then "radius state id x y " per ball, x and y with
// 20 significant digits; the first radius prints as 0.028575 and the later ones with 20 digits,
// because FastFiz's setprecision(20) sticks to the stream.
std::string formatTableState(const TableState& table);
// The same, written into a stream whose precision state is `precision20` (false: the default
// 6). Sets it once a ball has been written, as FastFiz's stream does (log files, §12).
void appendTableState(std::string& out, const TableState& table, bool& precision20);

// The server's encoding (the encoded_gamestates view): "N" then " 0.028575 state id x y" per
// ball with 15 significant digits — two spaces after N, no trailing space. (The server stores
// all 16 balls in id order; this prints the vector order it is given.)
std::string formatTableStateServer(const TableState& table);
void appendTableStateServer(std::string& out, const TableState& table);

}  // namespace ghostball::physics
