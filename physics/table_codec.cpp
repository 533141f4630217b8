#include "physics/table_codec.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <system_error>

#include <locale.h>  // newlocale, strtod_l (glibc): strtod in the C locale whatever the global one

#include "physics/constants.h"

namespace ghostball::physics {
namespace {

constexpr std::array<std::string_view, 17> kErrorNames = {
    "ok",
    "truncated",
    "not a number",
    "not an integer",
    "out of range",
    "trailing garbage",
    "too many balls",
    "too many balls for this engine",
    "unknown ball state",
    "unknown ball id",
    "unsupported radius",
    "bad boolean",
    "unknown game type",
    "illegal turn type",
    "unknown noise type",
    "unknown enum value",
    "bad log line",
};

// C-locale isspace: what `>>` skips.
constexpr bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}
constexpr bool isDigit(char c) { return c >= '0' && c <= '9'; }

std::string quoted(std::string_view token) {
  constexpr std::size_t kMax = 24;
  std::string s = "'";
  for (std::size_t i = 0; i < token.size() && i < kMax; ++i) {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      s += static_cast<char>(c);
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      s += "\\x";
      s += kHex[c >> 4];
      s += kHex[c & 15];
    }
  }
  if (token.size() > kMax) s += "...";
  return s + "'";
}

double cLocaleStrtod(const char* s, char** end) {
  static const locale_t c_locale = newlocale(LC_ALL_MASK, "C", static_cast<locale_t>(nullptr));
  if (c_locale != static_cast<locale_t>(nullptr)) return strtod_l(s, end, c_locale);
  return std::strtod(s, end);
}

}  // namespace

std::string_view codecErrorName(CodecError e) {
  const auto i = static_cast<std::size_t>(e);
  return i < kErrorNames.size() ? kErrorNames[i] : "unknown error";
}

std::string describe(const ParseError& e) {
  std::string msg = e.message;
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
  return std::string(codecErrorName(e.code)) + " at byte " + std::to_string(e.position) + ": " +
         msg;
}

CodecError parseDoubleToken(std::string_view t, double& out) {
  // The grammar libstdc++'s num_get accumulates: [+-] digits [. digits] [(e|E) [+-] digits],
  // with at least one mantissa digit. The whole token must match.
  const std::size_t n = t.size();
  std::size_t i = 0;
  if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
  std::size_t mantissa_digits = 0;
  while (i < n && isDigit(t[i])) ++i, ++mantissa_digits;
  if (i < n && t[i] == '.') {
    ++i;
    while (i < n && isDigit(t[i])) ++i, ++mantissa_digits;
  }
  if (mantissa_digits == 0) return CodecError::kNotANumber;
  if (i < n && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
    std::size_t exponent_digits = 0;
    while (i < n && isDigit(t[i])) ++i, ++exponent_digits;
    if (exponent_digits == 0) return CodecError::kNotANumber;  // "1e": `>>` fails as well
  }
  if (i != n) return CodecError::kNotANumber;

  // strtod needs a terminated string; the token is pure ASCII number syntax by now.
  char small[64];
  std::string large;
  const char* s;
  if (n < sizeof small) {
    for (std::size_t k = 0; k < n; ++k) small[k] = t[k];
    small[n] = '\0';
    s = small;
  } else {
    large.assign(t);
    s = large.c_str();
  }
  char* end = nullptr;
  const double v = cLocaleStrtod(s, &end);
  if (end != s + n) return CodecError::kNotANumber;  // cannot happen after the grammar check
  // Like libstdc++: an overflow to ±inf fails; an underflow (0 or subnormal) is accepted.
  if (std::isinf(v) || std::isnan(v)) return CodecError::kOutOfRange;
  out = v;
  return CodecError::kNone;
}

CodecError parseIntToken(std::string_view t, int& out) {
  const std::size_t n = t.size();
  std::size_t i = 0;
  bool negative = false;
  if (i < n && (t[i] == '+' || t[i] == '-')) negative = t[i++] == '-';
  if (i == n) return CodecError::kNotAnInteger;
  long long v = 0;
  bool overflow = false;
  for (; i < n; ++i) {
    if (!isDigit(t[i])) return CodecError::kNotAnInteger;
    if (!overflow) {
      v = v * 10 + (t[i] - '0');
      if (v > 1LL + std::numeric_limits<int>::max()) overflow = true;
    }
  }
  if (negative) v = -v;
  if (overflow || v > std::numeric_limits<int>::max() || v < std::numeric_limits<int>::min()) {
    return CodecError::kOutOfRange;
  }
  out = static_cast<int>(v);
  return CodecError::kNone;
}

void appendNumber(std::string& out, double value, int precision) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, precision);
  if (r.ec != std::errc()) {  // cannot happen: %.20g of a double fits in 64 bytes
    out += "nan";
    return;
  }
  out.append(buf, r.ptr);
}

std::string formatNumber(double value, int precision) {
  std::string s;
  appendNumber(s, value, precision);
  return s;
}

// ---------------------------------------------------------------------------------------------
// TokenReader

std::string_view TokenReader::nextToken(std::size_t& start) {
  while (pos_ < text_.size() && isSpace(text_[pos_])) ++pos_;
  start = pos_;
  last_start_ = pos_;
  while (pos_ < text_.size() && !isSpace(text_[pos_])) ++pos_;
  return text_.substr(start, pos_ - start);
}

bool TokenReader::fail(CodecError code, std::size_t position, std::string message) {
  if (ok()) error_ = ParseError{code, position, std::move(message)};
  return false;
}

bool TokenReader::readToken(std::string_view& out, std::string_view field) {
  if (!ok()) return false;
  std::size_t start = 0;
  const std::string_view t = nextToken(start);
  if (t.empty()) return fail(CodecError::kTruncated, text_.size(), "missing " + std::string(field));
  out = t;
  return true;
}

bool TokenReader::readQuoted(std::string_view& out, std::string_view field) {
  if (!ok()) return false;
  while (pos_ < text_.size() && isSpace(text_[pos_])) ++pos_;
  last_start_ = pos_;
  if (pos_ == text_.size()) {
    return fail(CodecError::kTruncated, text_.size(), "missing " + std::string(field));
  }
  if (text_[pos_] != '"') {
    std::size_t start = 0;
    const std::string_view t = nextToken(start);
    return fail(CodecError::kBadLogLine, start,
                std::string(field) + ": expected a quoted name, got " + quoted(t));
  }
  const std::size_t close = text_.find('"', pos_ + 1);
  if (close == std::string_view::npos) {
    return fail(CodecError::kBadLogLine, last_start_,
                std::string(field) + ": unterminated quoted name");
  }
  out = text_.substr(pos_ + 1, close - pos_ - 1);
  pos_ = close + 1;
  return true;
}

bool TokenReader::readDouble(double& out, std::string_view field) {
  if (!ok()) return false;
  std::size_t start = 0;
  const std::string_view t = nextToken(start);
  if (t.empty()) return fail(CodecError::kTruncated, text_.size(), "missing " + std::string(field));
  switch (parseDoubleToken(t, out)) {
    case CodecError::kNone:
      return true;
    case CodecError::kOutOfRange:
      return fail(CodecError::kOutOfRange, start,
                  std::string(field) + ": " + quoted(t) + " is beyond the range of a double");
    default:
      return fail(CodecError::kNotANumber, start,
                  std::string(field) + ": expected a decimal number, got " + quoted(t));
  }
}

bool TokenReader::readInt(int& out, std::string_view field) {
  if (!ok()) return false;
  std::size_t start = 0;
  const std::string_view t = nextToken(start);
  if (t.empty()) return fail(CodecError::kTruncated, text_.size(), "missing " + std::string(field));
  switch (parseIntToken(t, out)) {
    case CodecError::kNone:
      return true;
    case CodecError::kOutOfRange:
      return fail(CodecError::kOutOfRange, start,
                  std::string(field) + ": " + quoted(t) + " is beyond the range of an int");
    default:
      return fail(CodecError::kNotAnInteger, start,
                  std::string(field) + ": expected an integer, got " + quoted(t));
  }
}

bool TokenReader::readBool(bool& out, std::string_view field) {
  int v = 0;
  if (!readInt(v, field)) return false;
  if (v != 0 && v != 1) {
    return fail(CodecError::kBadBoolean, last_start_,
                std::string(field) + ": expected 0 or 1, got " + std::to_string(v));
  }
  out = v == 1;
  return true;
}

bool TokenReader::skipSpaceAndCheckEnd() {
  while (pos_ < text_.size() && isSpace(text_[pos_])) ++pos_;
  return pos_ == text_.size();
}

bool TokenReader::finish() {
  if (!ok()) return false;
  if (skipSpaceAndCheckEnd()) return true;
  std::size_t start = 0;
  const std::string_view t = nextToken(start);
  return fail(CodecError::kTrailingGarbage, start, "unexpected " + quoted(t) + " after the end");
}

// ---------------------------------------------------------------------------------------------
// TableState

bool readTableState(TokenReader& in, TableState& out) {
  out = TableState{};
  int n = 0;
  if (!in.readInt(n, "ball count")) return false;
  const std::size_t count_pos = in.lastTokenStart();
  if (n < 0) {
    return in.fail(CodecError::kOutOfRange, count_pos,
                   "ball count: " + std::to_string(n) + " is negative");
  }
  if (n > kFastFizMaxBalls) {
    return in.fail(CodecError::kTooManyBalls, count_pos, "Too many balls on table!\n");
  }
  if (n > kMaxBalls) {
    return in.fail(CodecError::kTooManyBallsForEngine, count_pos,
                   "ball count: " + std::to_string(n) + " balls (FastFiz allows 100; this engine " +
                       "holds " + std::to_string(kMaxBalls) + ")");
  }
  for (int i = 0; i < n; ++i) {
    const std::string tag = "ball[" + std::to_string(i) + "] ";
    auto token_start = [&] { return in.lastTokenStart(); };
    double radius = 0;
    if (!in.readDouble(radius, tag + "radius")) return false;
    if (radius != kBallRadius) {
      return in.fail(CodecError::kUnsupportedRadius, token_start(),
                     tag + "radius: " + formatNumber(radius, kStickyPrecision) +
                         " (this engine plays with FastFiz's 0.028575 only)");
    }
    int state = 0;
    if (!in.readInt(state, tag + "state")) return false;
    if (state < 0 || state > static_cast<int>(BallState::kUnknown)) {
      return in.fail(CodecError::kUnknownBallState, token_start(),
                     tag + "state: " + std::to_string(state) + " is not a Ball::State (0..13)");
    }
    int id = 0;
    if (!in.readInt(id, tag + "id")) return false;
    if (id < 0 || id > 15) {
      return in.fail(CodecError::kUnknownBallId, token_start(),
                     tag + "id: " + std::to_string(id) + " is not a ball id (0..15)");
    }
    double x = 0, y = 0;
    if (!in.readDouble(x, tag + "x") || !in.readDouble(y, tag + "y")) return false;
    Ball& b = out.balls[static_cast<std::size_t>(out.count++)];
    b = Ball{};
    b.id = id;
    b.state = static_cast<BallState>(state);
    b.pos = Vec2{x, y};
  }
  return true;
}

Parsed<TableState> parseTableState(std::string_view text) {
  TokenReader in(text);
  TableState t;
  if (!readTableState(in, t) || !in.finish()) return in.error();
  return t;
}

void appendTableState(std::string& out, const TableState& table, bool& precision20) {
  out += std::to_string(table.count);
  out += ' ';
  for (const Ball& b : table) {
    appendNumber(out, kBallRadius, precision20 ? kStickyPrecision : kStreamPrecision);
    out += ' ';
    out += std::to_string(static_cast<int>(b.state));
    out += ' ';
    out += std::to_string(b.id);
    out += ' ';
    precision20 = true;
    appendNumber(out, b.pos.x, kStickyPrecision);
    out += ' ';
    appendNumber(out, b.pos.y, kStickyPrecision);
    out += ' ';
  }
}

std::string formatTableState(const TableState& table) {
  std::string s;
  s.reserve(64 + 56 * static_cast<std::size_t>(table.count));
  bool precision20 = false;
  appendTableState(s, table, precision20);
  return s;
}

void appendTableStateServer(std::string& out, const TableState& table) {
  out += std::to_string(table.count);
  out += ' ';
  for (const Ball& b : table) {
    out += " 0.028575 ";
    out += std::to_string(static_cast<int>(b.state));
    out += ' ';
    out += std::to_string(b.id);
    out += ' ';
    appendNumber(out, b.pos.x, kServerPrecision);
    out += ' ';
    appendNumber(out, b.pos.y, kServerPrecision);
  }
}

std::string formatTableStateServer(const TableState& table) {
  std::string s;
  appendTableStateServer(s, table);
  return s;
}

}  // namespace ghostball::physics
