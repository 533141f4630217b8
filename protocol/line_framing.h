// Newline-delimited framing: one UTF-8 line per message, '\n' terminated, with a hard cap on
// the line length. Pure byte handling, no sockets and no JSON, so any transport (the Asio
// session here, a pipe, a fuzzer, an HTTP body) can use it.
//
// Rules (docs/protocol.md §Framing):
//  * a line is the bytes before a '\n'; one trailing '\r' is dropped (CRLF peers work);
//  * the cap counts every byte before the '\n' (a '\r' included); a line longer than the cap
//    is line_too_long, reported as soon as the cap is passed (the decoder does not buffer
//    unbounded input waiting for a newline) and sticky: the stream cannot be resynchronised,
//    so the connection must close;
//  * a line that is not well-formed UTF-8 (overlong forms, surrogates and code points past
//    U+10FFFF included) is bad_encoding; the line is dropped and decoding goes on;
//  * empty lines (and lines of only "\r") are skipped: peers may use them as keep-alives.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "protocol/errors.h"

namespace ghostball::protocol {

inline constexpr std::size_t kDefaultMaxLineBytes = 64 * 1024;

// True if `bytes` is well-formed UTF-8 (RFC 3629).
bool isValidUtf8(std::string_view bytes);

class LineDecoder {
 public:
  enum class Status {
    kLine,      // a complete line is in `line`
    kNeedMore,  // no complete line buffered: feed more bytes
    kError,     // a framing error is in `error` (sticky if it is line_too_long)
  };

  explicit LineDecoder(std::size_t max_line_bytes = kDefaultMaxLineBytes)
      : max_line_(max_line_bytes) {}

  // Appends received bytes. Invalidates the string_view of the last line returned by next().
  // Ignored after line_too_long.
  void feed(std::string_view bytes);

  // The next event. A line (without its '\n' and '\r') stays valid until the next feed() or
  // next() call. Scans each byte once however the input is split.
  Status next(std::string_view& line, Error& error);

  // Bytes of an unterminated line held back (for "peer closed mid-line" reports).
  std::size_t pendingBytes() const { return buf_.size() - start_; }
  bool failed() const { return overflow_; }
  std::size_t maxLineBytes() const { return max_line_; }
  void reset();

 private:
  std::size_t max_line_;
  std::string buf_;
  std::size_t start_ = 0;  // first byte of the current (unterminated) line
  std::size_t scan_ = 0;   // bytes from start_ up to scan_ hold no '\n'
  bool overflow_ = false;
};

// Appends `payload` and '\n' to `out`. The payload must not contain '\n' (compact JSON never
// does: newlines in strings are escaped); returns false and appends nothing if it does.
bool appendLine(std::string& out, std::string_view payload);
// The framed line, or "" for a payload containing '\n'.
std::string frameLine(std::string_view payload);

}  // namespace ghostball::protocol
