// Newline framing (protocol/line_framing.h): lines however the bytes are split, the length cap,
// UTF-8 validation, keep-alive blank lines and CRLF.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "protocol/line_framing.h"

using namespace ghostball::protocol;

namespace {

struct Drained {
  std::vector<std::string> lines;
  std::vector<ErrorCode> errors;
  LineDecoder::Status last = LineDecoder::Status::kNeedMore;
};

// Pulls every event out of the decoder, stopping at a sticky error.
void drain(LineDecoder& d, Drained& out) {
  std::string_view line;
  Error e;
  for (;;) {
    out.last = d.next(line, e);
    if (out.last == LineDecoder::Status::kNeedMore) return;
    if (out.last == LineDecoder::Status::kLine) {
      out.lines.emplace_back(line);
      continue;
    }
    out.errors.push_back(e.code);
    if (e.code == ErrorCode::kLineTooLong) return;
  }
}

Drained decodeAll(const std::string& bytes, std::size_t chunk, std::size_t cap = 64) {
  LineDecoder d(cap);
  Drained out;
  for (std::size_t i = 0; i < bytes.size(); i += chunk) {
    d.feed(std::string_view(bytes).substr(i, chunk));
    drain(d, out);
    if (d.failed()) break;
  }
  return out;
}

}  // namespace

TEST_CASE("protocol framing: lines come out whole however the input is split",
          "[protocol][framing]") {
  const std::string input = "{\"a\":1}\n{\"b\":\"é\"}\r\n\n\r\n{\"c\":[1,2,3]}\n{\"partial\"";
  for (std::size_t chunk : {1, 2, 3, 5, 7, 64, 1000}) {
    INFO("chunk " << chunk);
    const Drained out = decodeAll(input, chunk);
    REQUIRE(out.lines.size() == 3);
    CHECK(out.lines[0] == "{\"a\":1}");
    CHECK(out.lines[1] == "{\"b\":\"é\"}");  // CRLF: the '\r' is dropped
    CHECK(out.lines[2] == "{\"c\":[1,2,3]}");
    CHECK(out.errors.empty());
  }
  LineDecoder d;
  d.feed("{\"x\":1}\n{\"y\"");
  Drained out;
  drain(d, out);
  CHECK(d.pendingBytes() == 4);  // the unterminated {"y"
}

TEST_CASE("protocol framing: the cap is exact and line_too_long is sticky", "[protocol][framing]") {
  const std::size_t cap = 32;
  SECTION("a line of exactly the cap passes") {
    const Drained out = decodeAll(std::string(cap, 'x') + "\n", 4, cap);
    REQUIRE(out.lines.size() == 1);
    CHECK(out.lines[0].size() == cap);
  }
  SECTION("one byte more fails, terminated or not") {
    for (const std::string tail : {"\n", ""}) {
      const Drained out = decodeAll(std::string(cap + 1, 'x') + tail, 4, cap);
      CHECK(out.lines.empty());
      REQUIRE(out.errors.size() == 1);
      CHECK(out.errors[0] == ErrorCode::kLineTooLong);
    }
  }
  SECTION("reported as soon as the cap is passed, without waiting for a newline") {
    LineDecoder d(cap);
    d.feed(std::string(cap, 'x'));
    Drained out;
    drain(d, out);
    CHECK(out.errors.empty());
    d.feed("y");
    drain(d, out);
    REQUIRE(out.errors.size() == 1);
    CHECK(out.errors[0] == ErrorCode::kLineTooLong);
    CHECK(d.failed());
    // Sticky: later input is ignored and the error repeats.
    d.feed("{\"ok\":1}\n");
    std::string_view line;
    Error e;
    CHECK(d.next(line, e) == LineDecoder::Status::kError);
    CHECK(e.code == ErrorCode::kLineTooLong);
    CHECK_THAT(e.message, Catch::Matchers::Contains("32 bytes"));
  }
  SECTION("good lines before the long one are delivered") {
    const Drained out = decodeAll("ok\n" + std::string(100, 'x') + "\n", 16, cap);
    REQUIRE(out.lines.size() == 1);
    CHECK(out.lines[0] == "ok");
    REQUIRE(out.errors.size() == 1);
    CHECK(out.errors[0] == ErrorCode::kLineTooLong);
  }
}

TEST_CASE("protocol framing: UTF-8 is validated strictly", "[protocol][framing]") {
  // Valid: ASCII, 2-, 3- and 4-byte forms, the extremes of the code space.
  for (const std::string& ok : std::vector<std::string>{
           "plain", "\xc3\xa9", "\xe2\x82\xac", "\xf0\x9f\x8e\xb1", "\xed\x9f\xbf", "\xee\x80\x80",
           "\xf4\x8f\xbf\xbf", std::string("long ascii run then multibyte ") + "\xc3\xa9"}) {
    CHECK(isValidUtf8(ok));
  }
  for (const std::string bad : {
           "\x80",              // lone continuation
           "\xc0\x80",          // overlong NUL
           "\xc1\xbf",          // overlong
           "\xe0\x80\x80",      // overlong 3-byte
           "\xed\xa0\x80",      // UTF-16 surrogate U+D800
           "\xf0\x80\x80\x80",  // overlong 4-byte
           "\xf4\x90\x80\x80",  // past U+10FFFF
           "\xf5\x80\x80\x80",  // invalid lead
           "\xff",              // invalid byte
           "\xc3",              // truncated
           "\xe2\x82",          // truncated
           "\xe2\x28\xa1",      // bad continuation
           "abcdefgh\xc3",      // truncated after the ASCII fast path
       }) {
    INFO("bad sequence");
    CHECK_FALSE(isValidUtf8(bad));
  }
}

TEST_CASE("protocol framing: a bad_encoding line is dropped and decoding goes on",
          "[protocol][framing]") {
  const Drained out = decodeAll("one\n\xc0\x80\ntwo\n", 1);
  REQUIRE(out.lines.size() == 2);
  CHECK(out.lines[0] == "one");
  CHECK(out.lines[1] == "two");
  REQUIRE(out.errors.size() == 1);
  CHECK(out.errors[0] == ErrorCode::kBadEncoding);
}

TEST_CASE("protocol framing: framing a payload", "[protocol][framing]") {
  CHECK(frameLine("{\"a\":1}") == "{\"a\":1}\n");
  CHECK(frameLine("a\nb").empty());
  std::string out = "x\n";
  CHECK(appendLine(out, "y"));
  CHECK(out == "x\ny\n");
  CHECK_FALSE(appendLine(out, "bad\n"));
  CHECK(out == "x\ny\n");
  LineDecoder d;
  CHECK(d.maxLineBytes() == kDefaultMaxLineBytes);
  d.feed("abc");
  d.reset();
  CHECK(d.pendingBytes() == 0);
}

TEST_CASE("protocol framing: a large stream is scanned linearly", "[protocol][framing]") {
  // 20 000 lines fed in odd-sized chunks: every line arrives, in order.
  std::string input;
  for (int i = 0; i < 20000; ++i) input += "{\"n\":" + std::to_string(i) + "}\n";
  const Drained out = decodeAll(input, 4093, 1024);
  REQUIRE(out.lines.size() == 20000);
  CHECK(out.lines[12345] == "{\"n\":12345}");
}
