#include "protocol/line_framing.h"

#include <cstring>

namespace ghostball::protocol {

bool isValidUtf8(std::string_view bytes) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data());
  const auto* const end = p + bytes.size();
  while (p < end) {
    // ASCII fast path, eight bytes at a time.
    while (end - p >= 8) {
      std::uint64_t w;
      std::memcpy(&w, p, 8);
      if (w & 0x8080808080808080ULL) break;
      p += 8;
    }
    if (p == end) break;
    const unsigned c = *p;
    if (c < 0x80) {
      ++p;
      continue;
    }
    std::size_t n;
    unsigned lo = 0x80;
    unsigned hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) {
      n = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 3;
      if (c == 0xE0) lo = 0xA0;  // no overlong 3-byte forms
      if (c == 0xED) hi = 0x9F;  // no UTF-16 surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 4;
      if (c == 0xF0) lo = 0x90;  // no overlong 4-byte forms
      if (c == 0xF4) hi = 0x8F;  // nothing past U+10FFFF
    } else {
      return false;  // continuation byte, overlong 2-byte lead (C0/C1) or F5..FF
    }
    if (static_cast<std::size_t>(end - p) < n) return false;
    if (p[1] < lo || p[1] > hi) return false;
    for (std::size_t i = 2; i < n; ++i) {
      if ((p[i] & 0xC0) != 0x80) return false;
    }
    p += n;
  }
  return true;
}

void LineDecoder::feed(std::string_view bytes) {
  if (overflow_ || bytes.empty()) return;
  if (start_ > 0) {
    // Drop consumed lines before growing; amortised O(1) per byte.
    buf_.erase(0, start_);
    scan_ -= start_;
    start_ = 0;
  }
  buf_.append(bytes);
}

LineDecoder::Status LineDecoder::next(std::string_view& line, Error& error) {
  for (;;) {
    if (overflow_) {
      error = {ErrorCode::kLineTooLong, "line longer than " + std::to_string(max_line_) + " bytes"};
      return Status::kError;
    }
    const char* base = buf_.data();
    const std::size_t size = buf_.size();
    const void* nl = scan_ < size ? std::memchr(base + scan_, '\n', size - scan_) : nullptr;
    if (!nl) {
      scan_ = size;
      if (size - start_ > max_line_) {
        overflow_ = true;
        buf_.clear();
        buf_.shrink_to_fit();
        start_ = scan_ = 0;
        continue;
      }
      if (start_ == size) {
        // Everything consumed: keep the capacity, drop the bytes.
        buf_.clear();
        start_ = scan_ = 0;
      }
      return Status::kNeedMore;
    }
    const auto pos = static_cast<std::size_t>(static_cast<const char*>(nl) - base);
    std::string_view l(base + start_, pos - start_);
    start_ = scan_ = pos + 1;
    if (l.size() > max_line_) {
      overflow_ = true;
      continue;
    }
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    if (l.empty()) continue;
    if (!isValidUtf8(l)) {
      error = {ErrorCode::kBadEncoding, "line is not valid UTF-8"};
      return Status::kError;
    }
    line = l;
    return Status::kLine;
  }
}

void LineDecoder::reset() {
  buf_.clear();
  start_ = scan_ = 0;
  overflow_ = false;
}

bool appendLine(std::string& out, std::string_view payload) {
  if (payload.find('\n') != std::string_view::npos) return false;
  out.reserve(out.size() + payload.size() + 1);
  out.append(payload);
  out.push_back('\n');
  return true;
}

std::string frameLine(std::string_view payload) {
  std::string out;
  appendLine(out, payload);
  return out;
}

}  // namespace ghostball::protocol
