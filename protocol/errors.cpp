#include "protocol/errors.h"

#include <algorithm>
#include <array>

namespace ghostball::protocol {

namespace {

constexpr std::array<std::string_view, kErrorCodeCount> kNames = {
    "bad_encoding",   "line_too_long",    "bad_json",       "bad_request",       "out_of_range",
    "unknown_type",   "version_mismatch", "hello_required", "not_registered",    "bad_password",
    "busy",           "overloaded",       "shutting_down",  "forbidden",         "unknown_command",
    "not_found",      "internal_error",   "no_such_shot",   "not_your_game",     "stale_state",
    "terminal_state", "bad_shot_params",  "timeout",        "connection_closed", "connect_failed",
    "bad_response",   "cancelled",
};

}  // namespace

std::string_view errorCodeName(ErrorCode code) {
  const auto i = static_cast<std::size_t>(code);
  return i < kNames.size() ? kNames[i] : std::string_view("internal_error");
}

std::optional<ErrorCode> errorCodeFromName(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<ErrorCode>(i);
  }
  return std::nullopt;
}

std::string describe(const Error& e) {
  std::string s(errorCodeName(e.code));
  if (!e.message.empty()) {
    s += ": ";
    s += e.message;
  }
  return s;
}

std::string truncateUtf8(std::string_view s, std::size_t max_bytes) {
  if (s.size() <= max_bytes) return std::string(s);
  std::size_t n = max_bytes >= 3 ? max_bytes - 3 : 0;
  while (n > 0 && (static_cast<unsigned char>(s[n]) & 0xC0) == 0x80) --n;  // not mid-character
  std::string out(s.substr(0, n));
  out.append("...", std::min<std::size_t>(3, max_bytes));
  return out;
}

}  // namespace ghostball::protocol
