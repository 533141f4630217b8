// What every message shares, independent of the message catalogue: a JSON object with a "type"
// string and, for requests and their responses, an "id" the response echoes. Errors travel as
//   {"type":"error","id":<the request's id, or null>,"error":{"code":"...","message":"..."}}
// This layer turns a framed line into a JSON object (with the protocol's limits) and builds the
// error envelope, so a session can answer a line it cannot parse without knowing any message.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "protocol/errors.h"

namespace ghostball::protocol {

// Request ids are integers 0..2^53-1 (exact in every JSON implementation).
using RequestId = std::uint64_t;
inline constexpr RequestId kMaxRequestId = (RequestId{1} << 53) - 1;

// Objects and arrays nested deeper than this are bad_json (our messages use depth 4).
inline constexpr int kMaxJsonDepth = 16;

// Parses one line into a JSON object: bad_json for malformed text, a non-object or nesting past
// kMaxJsonDepth; out_of_range for a number no double can hold (1e400). Duplicate keys are
// bad_json (RFC 8259 leaves them undefined; we refuse to guess).
Result<nlohmann::json> parseJsonLine(std::string_view line);

// Compact serialisation (no '\n' in the output). Invalid UTF-8 in strings is replaced by
// U+FFFD instead of throwing, so a bad string from storage cannot take down an I/O thread.
std::string dumpJson(const nlohmann::json& j);

// The request id of a message object if it has a valid one ("id" is a non-negative integer
// ≤ kMaxRequestId), for echoing in an error about that message.
std::optional<RequestId> requestIdOf(const nlohmann::json& message);

nlohmann::json errorEnvelope(std::optional<RequestId> id, const Error& error);
std::string errorLine(std::optional<RequestId> id, const Error& error);  // dumped, no '\n'

}  // namespace ghostball::protocol
