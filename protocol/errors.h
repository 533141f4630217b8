// The protocol's single error vocabulary: every error any layer reports (framing, decoding,
// the server's refusals, the client's local failures) is an ErrorCode with a stable snake_case
// name and a human message. On the wire an error is {"code": "<name>", "message": "..."}.
//
// Codes are part of the protocol: a name never changes meaning and is never reused. New codes
// come with a protocol version bump (see kProtocolVersion in protocol/messages.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace ghostball::protocol {

enum class ErrorCode : std::uint8_t {
  // --- Framing and decoding (any peer, any request) ----------------------------------------
  kBadEncoding,  // bad_encoding: the line is not valid UTF-8
  kLineTooLong,  // line_too_long: a line exceeded the receiver's cap; the connection closes
  kBadJson,      // bad_json: not JSON, not an object, or nested too deeply
  kBadRequest,   // bad_request: missing, mistyped or unknown field; bad id; bad string
  kOutOfRange,   // out_of_range: a number outside its field's range (huge numbers included)
  kUnknownType,  // unknown_type: "type" names no message of this protocol version
  // --- Session (server) ----------------------------------------------------------------------
  kVersionMismatch,  // version_mismatch: hello with another protocol name or version
  kHelloRequired,    // hello_required: a request before a successful hello
  kNotRegistered,    // not_registered: get_shot/submit_shot before register_agent
  kBadPassword,      // bad_password: existing agent, wrong password (FastFiz "Bad password")
  kBusy,             // busy: a request that conflicts with one in progress (a second long poll)
  kOverloaded,       // overloaded: the server refuses work (too many connections, queue full)
  kShuttingDown,     // shutting_down: the server is stopping; reconnect later
  kForbidden,        // forbidden: an admin request from a session without admin rights
  kUnknownCommand,   // unknown_command: an admin command the server does not know
  kNotFound,         // not_found: an admin request naming a missing match, game or agent
  kInternalError,    // internal_error: the server failed; the request may be retried
  // --- Shots (server, spec §14) ------------------------------------------------------------
  kNoSuchShot,     // no_such_shot: no such game (FastFiz "No such shot!")
  kNotYourGame,    // not_your_game: the game exists but the pending state is not this agent's
  kStaleState,     // stale_state: state_id is not the game's pending state (already played)
  kTerminalState,  // terminal_state: the state is terminal (FastFiz "Shot submitted for
                   // terminal state!")
  kBadShotParams,  // bad_shot_params: the rules refused the shot, SR_BAD_PARAMS (FastFiz "Bad
                   // shot information received!"); the state stays pending
  // --- Local to a connection (reported by this library, also sent before a close) -----------
  kTimeout,           // timeout: a deadline expired (read, write, request or connect)
  kConnectionClosed,  // connection_closed: the connection ended while the request was pending
  kConnectFailed,     // connect_failed: could not resolve or connect
  kBadResponse,       // bad_response: the peer answered with something this version can't use
  kCancelled,         // cancelled: the request was abandoned locally (close, reconnect)
};

inline constexpr int kErrorCodeCount = static_cast<int>(ErrorCode::kCancelled) + 1;

// Error messages on the wire are at most this long (errorEnvelope truncates).
inline constexpr std::size_t kMaxErrorMessageBytes = 4096;

// The stable wire name ("bad_request").
std::string_view errorCodeName(ErrorCode code);
// The inverse; nullopt for a name this version does not define.
std::optional<ErrorCode> errorCodeFromName(std::string_view name);

struct Error {
  ErrorCode code = ErrorCode::kInternalError;
  std::string message;

  bool operator==(const Error&) const = default;
};

// "code: message", for logs.
std::string describe(const Error& e);

// `s` cut to at most `max_bytes` at a UTF-8 character boundary, with "..." appended when cut
// (for echoing peer-supplied names in messages).
std::string truncateUtf8(std::string_view s, std::size_t max_bytes);

// A value or an Error (std::expected is C++23).
template <class T>
class Result {
 public:
  Result(T value) : v_(std::in_place_index<0>, std::move(value)) {}      // NOLINT: implicit
  Result(Error error) : v_(std::in_place_index<1>, std::move(error)) {}  // NOLINT: implicit

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T* operator->() { return &std::get<0>(v_); }
  const T* operator->() const { return &std::get<0>(v_); }

  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

}  // namespace ghostball::protocol
