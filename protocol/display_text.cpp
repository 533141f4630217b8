#include "protocol/display_text.h"

#include <cstdint>
#include <cstdio>

namespace ghostball::protocol {

namespace {

// One decoded UTF-8 character: its code point and length, or length 0 for an invalid sequence
// (overlong forms, surrogates and values above U+10FFFF included).
struct Decoded {
  std::uint32_t cp = 0;
  std::size_t len = 0;
};

Decoded decodeAt(std::string_view s, std::size_t i) {
  const auto b0 = static_cast<unsigned char>(s[i]);
  if (b0 < 0x80) return {b0, 1};
  std::size_t len = 0;
  std::uint32_t cp = 0;
  if ((b0 & 0xE0) == 0xC0) {
    len = 2;
    cp = b0 & 0x1F;
  } else if ((b0 & 0xF0) == 0xE0) {
    len = 3;
    cp = b0 & 0x0F;
  } else if ((b0 & 0xF8) == 0xF0) {
    len = 4;
    cp = b0 & 0x07;
  } else {
    return {};
  }
  if (i + len > s.size()) return {};
  for (std::size_t k = 1; k < len; ++k) {
    const auto b = static_cast<unsigned char>(s[i + k]);
    if ((b & 0xC0) != 0x80) return {};
    cp = (cp << 6) | (b & 0x3F);
  }
  static constexpr std::uint32_t kMinForLength[5] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < kMinForLength[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return {};
  return {cp, len};
}

bool refused(std::uint32_t cp) {
  return cp < 0x20 || (cp >= 0x7F && cp <= 0x9F) || cp == 0x061C || cp == 0x200E || cp == 0x200F ||
         (cp >= 0x2028 && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069);
}

}  // namespace

std::optional<std::string> displayTextProblem(std::string_view s, std::string_view what,
                                              std::size_t min_bytes, std::size_t max_bytes) {
  const std::string field(what);
  if (s.size() < min_bytes || s.size() > max_bytes)
    return field + ": length " + std::to_string(s.size()) + " bytes, allowed " +
           std::to_string(min_bytes) + ".." + std::to_string(max_bytes);
  for (std::size_t i = 0; i < s.size();) {
    const Decoded d = decodeAt(s, i);
    if (d.len == 0) return field + ": not valid UTF-8";
    if (refused(d.cp)) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "U+%04X", static_cast<unsigned>(d.cp));
      return field + ": control or bidirectional character " + buf + " is not allowed";
    }
    i += d.len;
  }
  return std::nullopt;
}

std::string escapeForDisplay(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  char buf[16];
  for (std::size_t i = 0; i < s.size();) {
    const Decoded d = decodeAt(s, i);
    if (d.len == 0) {
      std::snprintf(buf, sizeof buf, "\\x%02X",
                    static_cast<unsigned>(static_cast<unsigned char>(s[i])));
      out += buf;
      ++i;
      continue;
    }
    if (d.cp == '\\') {
      out += "\\\\";
    } else if (refused(d.cp)) {
      std::snprintf(buf, sizeof buf, "\\u{%04X}", static_cast<unsigned>(d.cp));
      out += buf;
    } else {
      out.append(s.substr(i, d.len));
    }
    i += d.len;
  }
  return out;
}

}  // namespace ghostball::protocol
