// Internal to protocol/: a strict reader for one JSON object's fields. Each getter checks the
// field's presence, JSON type and range; the first failure is kept (with the field's path, e.g.
// "submit_shot.phi") and later getters return defaults. finish() reports fields nobody read.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "protocol/errors.h"

namespace ghostball::protocol::detail {

class JsonReader {
 public:
  // `obj` must outlive the reader; `path` names it in messages ("get_shot", "state.balls[3]").
  JsonReader(const nlohmann::json& obj, std::string path);

  bool failed() const { return error_.has_value(); }
  const std::optional<Error>& error() const { return error_; }
  void fail(ErrorCode code, std::string message);

  bool has(std::string_view key) const;

  // Integers must be JSON integers in [lo, hi]; a non-integral or huge number is out_of_range
  // when its magnitude is beyond the range, bad_request (type) otherwise.
  std::int64_t integer(std::string_view key, std::int64_t lo, std::int64_t hi);
  std::optional<std::int64_t> optionalInteger(std::string_view key, std::int64_t lo,
                                              std::int64_t hi);
  std::uint64_t requestId(std::string_view key);  // 0..kMaxRequestId
  // Finite numbers (integers too) in [lo, hi].
  double number(std::string_view key, double lo, double hi);
  bool boolean(std::string_view key);
  // UTF-8 (already checked by the framing/parser) of [min, max] bytes; `no_control` applies
  // the display-text rule (protocol/display_text.h: no C0/C1 controls, no bidi overrides).
  std::string string(std::string_view key, std::size_t min_bytes, std::size_t max_bytes,
                     bool no_control = false);
  std::optional<std::string> optionalString(std::string_view key, std::size_t min_bytes,
                                            std::size_t max_bytes, bool no_control = false);
  // The field itself, checked to be an object / an array / anything; nullptr on failure.
  const nlohmann::json* object(std::string_view key);
  const nlohmann::json* array(std::string_view key);
  const nlohmann::json* any(std::string_view key);
  // Marks a key as read without looking at it (e.g. "type").
  void skip(std::string_view key);

  // Reports the first field nobody read as bad_request ("unknown field"). Returns error().
  const std::optional<Error>& finish();

  std::string fieldPath(std::string_view key) const;

 private:
  const nlohmann::json* find(std::string_view key, bool required);
  std::string checkString(const nlohmann::json& v, std::string_view key, std::size_t min_bytes,
                          std::size_t max_bytes, bool no_control);

  const nlohmann::json& obj_;
  std::string path_;
  std::vector<std::string_view> seen_;  // keys read (the callers' literals)
  std::optional<Error> error_;
};

// A JSON value's type for messages ("string", "number", ...).
std::string_view jsonTypeName(const nlohmann::json& v);

}  // namespace ghostball::protocol::detail
