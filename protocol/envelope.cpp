#include "protocol/envelope.h"

#include <algorithm>
#include <vector>

namespace ghostball::protocol {

using nlohmann::json;

Result<json> parseJsonLine(std::string_view line) {
  // Depth and duplicate keys are checked from the parser callback: one key list per open
  // object (objects are small, so a linear search beats hashing).
  std::vector<std::vector<std::string>> keys;
  int depth = 0;
  const char* problem = nullptr;
  std::string duplicate;
  json::parser_callback_t cb = [&](int, json::parse_event_t event, json& parsed) {
    if (problem) return false;
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        if (++depth > kMaxJsonDepth) {
          problem = "nesting deeper than the limit";
          return false;
        }
        if (event == json::parse_event_t::object_start) keys.emplace_back();
        return true;
      case json::parse_event_t::object_end:
        if (!keys.empty()) keys.pop_back();
        --depth;
        return true;
      case json::parse_event_t::array_end:
        --depth;
        return true;
      case json::parse_event_t::key: {
        if (keys.empty()) return true;
        auto& k = keys.back();
        const auto& name = parsed.get_ref<const std::string&>();
        if (std::find(k.begin(), k.end(), name) != k.end()) {
          problem = "duplicate key";
          duplicate = name;
          return false;
        }
        k.push_back(name);
        return true;
      }
      case json::parse_event_t::value:
        return true;
    }
    return true;
  };
  json j;
  try {
    j = json::parse(line.begin(), line.end(), cb, /*allow_exceptions=*/true,
                    /*ignore_comments=*/false);
  } catch (const json::out_of_range& e) {
    // 406: a number literal no double can hold.
    return Error{ErrorCode::kOutOfRange, std::string("number too large: ") + e.what()};
  } catch (const json::exception& e) {
    return Error{ErrorCode::kBadJson, e.what()};
  }
  if (problem) {
    std::string msg = problem;
    if (!duplicate.empty()) msg += " '" + truncateUtf8(duplicate, 64) + "'";
    return Error{ErrorCode::kBadJson, std::move(msg)};
  }
  if (!j.is_object()) {
    return Error{ErrorCode::kBadJson,
                 std::string("a message must be a JSON object, got ") + j.type_name()};
  }
  return j;
}

std::string dumpJson(const json& j) {
  return j.dump(-1, ' ', /*ensure_ascii=*/false, json::error_handler_t::replace);
}

std::optional<RequestId> requestIdOf(const json& message) {
  if (!message.is_object()) return std::nullopt;
  const auto it = message.find("id");
  if (it == message.end()) return std::nullopt;
  if (it->is_number_unsigned()) {
    const auto v = it->get<std::uint64_t>();
    if (v <= kMaxRequestId) return v;
  } else if (it->is_number_integer()) {
    const auto v = it->get<std::int64_t>();
    if (v >= 0 && static_cast<std::uint64_t>(v) <= kMaxRequestId) {
      return static_cast<RequestId>(v);
    }
  }
  return std::nullopt;
}

json errorEnvelope(std::optional<RequestId> id, const Error& error) {
  json j = json::object();
  j["type"] = "error";
  j["id"] = id ? json(*id) : json(nullptr);
  j["error"] = {{"code", std::string(errorCodeName(error.code))},
                {"message", truncateUtf8(error.message, kMaxErrorMessageBytes)}};
  return j;
}

std::string errorLine(std::optional<RequestId> id, const Error& error) {
  return dumpJson(errorEnvelope(id, error));
}

}  // namespace ghostball::protocol
