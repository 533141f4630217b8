#include "protocol/json_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "protocol/display_text.h"
#include "protocol/envelope.h"

namespace ghostball::protocol::detail {

using nlohmann::json;

namespace {

std::string formatNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::string_view jsonTypeName(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "integer";
    case json::value_t::number_float:
      return "number";
    case json::value_t::string:
      return "string";
    case json::value_t::array:
      return "array";
    case json::value_t::object:
      return "object";
    default:
      return "binary";
  }
}

JsonReader::JsonReader(const json& obj, std::string path) : obj_(obj), path_(std::move(path)) {
  seen_.reserve(16);
}

void JsonReader::fail(ErrorCode code, std::string message) {
  if (!error_) error_ = Error{code, std::move(message)};
}

std::string JsonReader::fieldPath(std::string_view key) const {
  std::string s = path_;
  s += '.';
  s += key;
  return s;
}

bool JsonReader::has(std::string_view key) const {
  return obj_.contains(key);
}

const json* JsonReader::find(std::string_view key, bool required) {
  if (error_) return nullptr;
  const auto it = obj_.find(key);
  if (it == obj_.end()) {
    if (required)
      fail(ErrorCode::kBadRequest, path_ + ": missing field '" + std::string(key) + "'");
    return nullptr;
  }
  seen_.push_back(key);
  return &*it;
}

void JsonReader::skip(std::string_view key) {
  if (obj_.contains(key)) seen_.push_back(key);
}

std::optional<std::int64_t> JsonReader::optionalInteger(std::string_view key, std::int64_t lo,
                                                        std::int64_t hi) {
  const json* v = find(key, false);
  if (!v) return std::nullopt;
  const std::string range = " (allowed " + std::to_string(lo) + ".." + std::to_string(hi) + ")";
  if (v->is_number_unsigned()) {
    const auto u = v->get<std::uint64_t>();
    if (hi < 0 || u > static_cast<std::uint64_t>(hi)) {
      fail(ErrorCode::kOutOfRange,
           fieldPath(key) + ": " + std::to_string(u) + " is out of range" + range);
      return std::nullopt;
    }
    return static_cast<std::int64_t>(u);
  }
  if (v->is_number_integer()) {
    const auto i = v->get<std::int64_t>();
    if (i < lo || i > hi) {
      fail(ErrorCode::kOutOfRange,
           fieldPath(key) + ": " + std::to_string(i) + " is out of range" + range);
      return std::nullopt;
    }
    return i;
  }
  if (v->is_number_float()) {
    // A literal too big for 64 bits arrives as a double: refuse it as a range error, which is
    // what it is; a small fraction (1.5) is a type error.
    const double d = v->get<double>();
    if (!std::isfinite(d) || d < static_cast<double>(lo) || d > static_cast<double>(hi)) {
      fail(ErrorCode::kOutOfRange,
           fieldPath(key) + ": " + formatNumber(d) + " is out of range" + range);
    } else {
      fail(ErrorCode::kBadRequest,
           fieldPath(key) + ": expected an integer, got the number " + formatNumber(d));
    }
    return std::nullopt;
  }
  fail(ErrorCode::kBadRequest,
       fieldPath(key) + ": expected an integer, got " + std::string(jsonTypeName(*v)));
  return std::nullopt;
}

std::int64_t JsonReader::integer(std::string_view key, std::int64_t lo, std::int64_t hi) {
  if (error_) return 0;
  if (!obj_.contains(key)) {
    find(key, true);
    return 0;
  }
  return optionalInteger(key, lo, hi).value_or(0);
}

std::uint64_t JsonReader::requestId(std::string_view key) {
  return static_cast<std::uint64_t>(integer(key, 0, static_cast<std::int64_t>(kMaxRequestId)));
}

double JsonReader::number(std::string_view key, double lo, double hi) {
  const json* v = find(key, true);
  if (!v) return 0.0;
  if (!v->is_number()) {
    fail(ErrorCode::kBadRequest,
         fieldPath(key) + ": expected a number, got " + std::string(jsonTypeName(*v)));
    return 0.0;
  }
  const double d = v->get<double>();
  if (!std::isfinite(d)) {
    // Only a programmatically built json can hold these (JSON text cannot).
    fail(ErrorCode::kOutOfRange, fieldPath(key) + ": not a finite number");
    return 0.0;
  }
  if (d < lo || d > hi) {
    fail(ErrorCode::kOutOfRange, fieldPath(key) + ": " + formatNumber(d) +
                                     " is out of range (allowed " + formatNumber(lo) + ".." +
                                     formatNumber(hi) + ")");
    return 0.0;
  }
  return d;
}

bool JsonReader::boolean(std::string_view key) {
  const json* v = find(key, true);
  if (!v) return false;
  if (!v->is_boolean()) {
    fail(ErrorCode::kBadRequest,
         fieldPath(key) + ": expected a boolean, got " + std::string(jsonTypeName(*v)));
    return false;
  }
  return v->get<bool>();
}

std::string JsonReader::checkString(const json& v, std::string_view key, std::size_t min_bytes,
                                    std::size_t max_bytes, bool no_control) {
  if (!v.is_string()) {
    fail(ErrorCode::kBadRequest,
         fieldPath(key) + ": expected a string, got " + std::string(jsonTypeName(v)));
    return {};
  }
  const auto& s = v.get_ref<const std::string&>();
  if (s.size() < min_bytes || s.size() > max_bytes) {
    fail(ErrorCode::kBadRequest, fieldPath(key) + ": length " + std::to_string(s.size()) +
                                     " bytes, allowed " + std::to_string(min_bytes) + ".." +
                                     std::to_string(max_bytes));
    return {};
  }
  if (no_control) {
    if (auto problem = displayTextProblem(s, fieldPath(key), min_bytes, max_bytes)) {
      fail(ErrorCode::kBadRequest, *problem);
      return {};
    }
  }
  return s;
}

std::string JsonReader::string(std::string_view key, std::size_t min_bytes, std::size_t max_bytes,
                               bool no_control) {
  const json* v = find(key, true);
  if (!v) return {};
  return checkString(*v, key, min_bytes, max_bytes, no_control);
}

std::optional<std::string> JsonReader::optionalString(std::string_view key, std::size_t min_bytes,
                                                      std::size_t max_bytes, bool no_control) {
  const json* v = find(key, false);
  if (!v) return std::nullopt;
  std::string s = checkString(*v, key, min_bytes, max_bytes, no_control);
  if (error_) return std::nullopt;
  return s;
}

const json* JsonReader::object(std::string_view key) {
  const json* v = find(key, true);
  if (!v) return nullptr;
  if (!v->is_object()) {
    fail(ErrorCode::kBadRequest,
         fieldPath(key) + ": expected an object, got " + std::string(jsonTypeName(*v)));
    return nullptr;
  }
  return v;
}

const json* JsonReader::array(std::string_view key) {
  const json* v = find(key, true);
  if (!v) return nullptr;
  if (!v->is_array()) {
    fail(ErrorCode::kBadRequest,
         fieldPath(key) + ": expected an array, got " + std::string(jsonTypeName(*v)));
    return nullptr;
  }
  return v;
}

const json* JsonReader::any(std::string_view key) {
  return find(key, true);
}

const std::optional<Error>& JsonReader::finish() {
  if (error_ || seen_.size() >= obj_.size()) return error_;
  for (const auto& [k, v] : obj_.items()) {
    if (std::find(seen_.begin(), seen_.end(), std::string_view(k)) == seen_.end()) {
      fail(ErrorCode::kBadRequest, path_ + ": unknown field '" + truncateUtf8(k, 64) + "'");
      break;
    }
  }
  return error_;
}

}  // namespace ghostball::protocol::detail
