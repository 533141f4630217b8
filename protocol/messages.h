// The message catalogue: FastFiz's agent API (spec §14) as typed values, and their strict JSON
// codec. Transport-free: a message becomes a JSON object (toJson) or a line (encodeLine), and a
// JSON object or line becomes a message or an Error (fromJson, decodeLine). docs/protocol.md
// shows an example of every message.
//
//   client → server           server → client
//   hello                     hello_result          | error version_mismatch
//   register_agent            register_agent_result | error bad_password
//   get_shot (long poll)      get_shot_result
//   submit_shot               submit_shot_result    | error no_such_shot, stale_state, ...
//   ping                      ping_result
//   admin (server's hooks)    admin_result
//                             your_turn, game_ended (notices: no id)
//                             error with "id": null (a line that had no usable id)
//
// Validation is strict on decode: every required field present with its JSON type, no unknown
// fields (a typo must not be silently ignored; fields are added only with a version bump; hello
// alone tolerates them and accepts any version number, so that a peer of any version gets a
// clean version_mismatch),
// integers as JSON integers, every number inside its range (out_of_range otherwise, which is
// how 1e300 or a 40-digit id is refused), strings within their length limits. validate() runs
// the same checks on an outgoing message, so NaN or infinity (which JSON cannot carry) are
// caught before they are sent.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include <nlohmann/json.hpp>

#include "protocol/envelope.h"
#include "protocol/errors.h"
#include "rules/game_state.h"
#include "rules/names.h"

namespace ghostball::protocol {

inline constexpr std::string_view kProtocolName = "ghostball";
inline constexpr int kProtocolVersion = 1;

// Limits every decoder enforces (docs/protocol.md §Limits).
inline constexpr std::int64_t kMaxWaitMs = 600'000;                  // get_shot long poll, 10 min
inline constexpr std::int64_t kMaxObjectId = 9'007'199'254'740'991;  // agent/game/state ids
inline constexpr double kMaxMagnitude = 1e6;      // |x| of every physical double (m, mm, deg, m/s)
inline constexpr double kMaxSeconds = 1e7;        // clocks and time_spent (115 days)
inline constexpr std::size_t kMaxNameBytes = 64;  // agent name, owner
inline constexpr std::size_t kMaxPasswordBytes = 256;
inline constexpr std::size_t kMaxConfigBytes = 256;
inline constexpr std::size_t kMaxSoftwareBytes = 128;  // hello's client/server strings
inline constexpr std::size_t kMaxStateInfoBytes = 16 * 1024;
inline constexpr std::size_t kMaxNoiseInfoBytes = 1024;
inline constexpr std::size_t kMaxMessageBytes = kMaxErrorMessageBytes;  // error messages
inline constexpr std::size_t kMaxCommandBytes = 64;                     // admin command names

// ---------------------------------------------------------------------------------------------
// Requests (client → server). The id is the client's; 0 is allowed but ClientConnection
// numbers from 1.

struct Hello {
  static constexpr std::string_view kType = "hello";
  RequestId id = 0;
  std::string protocol{kProtocolName};
  int version = kProtocolVersion;  // 1..1000
  std::string client;              // free text, e.g. "ghostball-agent/0.1.0" (optional)
  // The server's admin token (optional, 1..256 bytes): a session that says hello with it may
  // send admin requests; a wrong one is refused (forbidden). Agents leave it empty.
  std::string admin_token;
  bool operator==(const Hello&) const = default;
};

// FastFiz's register_agent: creates the agent (name, config) or logs in to it. Binds the
// connection to the agent until it closes.
struct RegisterAgent {
  static constexpr std::string_view kType = "register_agent";
  RequestId id = 0;
  std::string name;      // 1..64 bytes, no control characters
  std::string password;  // 1..256 bytes
  std::string owner;     // optional, 0..64 bytes
  std::string config;    // optional, 0..256 bytes: FastFiz's identity is (name, config)
  bool operator==(const RegisterAgent&) const = default;
};

// Asks for this agent's pending state. With wait_ms > 0 the server may hold the request until a
// state is pending or wait_ms has passed (a long poll); it may answer earlier.
struct GetShot {
  static constexpr std::string_view kType = "get_shot";
  RequestId id = 0;
  std::int64_t wait_ms = 0;  // 0..kMaxWaitMs, optional (default 0: answer now)
  bool operator==(const GetShot&) const = default;
};

struct SubmitShot {
  static constexpr std::string_view kType = "submit_shot";
  RequestId id = 0;
  std::int64_t game_id = 0;
  std::int64_t state_id = 0;
  rules::GameShot shot;  // params a b theta phi v, cue_x cue_y, ball, pocket, decision, time_spent
  bool operator==(const SubmitShot& o) const;
};

struct Ping {
  static constexpr std::string_view kType = "ping";
  RequestId id = 0;
  bool operator==(const Ping&) const = default;
};

// The server's administration hook: a command name ([a-z0-9_]+) and an arguments object the
// server validates itself (create_match, list_results, export_game, ...).
struct Admin {
  static constexpr std::string_view kType = "admin";
  RequestId id = 0;
  std::string command;
  nlohmann::json args = nlohmann::json::object();  // an object, optional
  bool operator==(const Admin&) const = default;
};

// ---------------------------------------------------------------------------------------------
// Responses (server → client), each echoing its request's id.

struct HelloResult {
  static constexpr std::string_view kType = "hello_result";
  RequestId id = 0;
  std::string protocol{kProtocolName};
  int version = kProtocolVersion;
  std::string server;               // free text, e.g. "ghostball-server/0.1.0"
  std::int64_t max_line_bytes = 0;  // the server's cap on the lines it receives
  bool operator==(const HelloResult&) const = default;
};

struct RegisterAgentResult {
  static constexpr std::string_view kType = "register_agent_result";
  RequestId id = 0;
  std::int64_t agent_id = 0;
  bool operator==(const RegisterAgentResult&) const = default;
};

// Both players' clocks in seconds when the state was handed out (0: no limit), the server's
// authoritative numbers: the server charges time from the moment of hand-out.
struct Clocks {
  double time_left = 0.0;      // the agent's
  double time_left_opp = 0.0;  // its opponent's
  bool operator==(const Clocks&) const = default;
};

struct PendingShot {
  std::int64_t game_id = 0;
  std::int64_t state_id = 0;
  std::string state_info;  // the FastFiz GameState string (rules/game_codec.h formatGameState)
  std::string noise_info;  // the FastFiz Noise string (physics/noise.h formatNoise)
  rules::GameState state;  // the same state, structured (protocol/state_json.h)
  Clocks clocks;
  bool operator==(const PendingShot&) const = default;
};

struct GetShotResult {
  static constexpr std::string_view kType = "get_shot_result";
  RequestId id = 0;
  std::optional<PendingShot> shot;  // "shot_available" is shot.has_value()
  bool operator==(const GetShotResult&) const = default;
};

enum class SubmitStatus : std::uint8_t {
  kAccepted,                // accepted: the shot was played (or the decision taken)
  kShotImpossibleResubmit,  // shot_impossible_resubmit: SR_SHOT_IMPOSSIBLE after noise; the
                            // same state stays pending and the clock keeps running
  kTimeExpired,             // time_expired: the agent's clock ran out; the game is lost on time
};
std::string_view submitStatusName(SubmitStatus s);
std::optional<SubmitStatus> submitStatusFromName(std::string_view name);

struct SubmitShotResult {
  static constexpr std::string_view kType = "submit_shot_result";
  RequestId id = 0;
  SubmitStatus status = SubmitStatus::kAccepted;
  bool operator==(const SubmitShotResult&) const = default;
};

struct PingResult {
  static constexpr std::string_view kType = "ping_result";
  RequestId id = 0;
  bool operator==(const PingResult&) const = default;
};

struct AdminResult {
  static constexpr std::string_view kType = "admin_result";
  RequestId id = 0;
  nlohmann::json result = nlohmann::json::object();  // any JSON value
  bool operator==(const AdminResult&) const = default;
};

// The answer to any request that failed, or (id absent) to a line with no usable id.
struct ErrorResponse {
  static constexpr std::string_view kType = "error";
  std::optional<RequestId> id;
  Error error;
  bool operator==(const ErrorResponse&) const = default;
};

// ---------------------------------------------------------------------------------------------
// Notices (server → client, unsolicited, no id). A notice is a hint: the agent still asks with
// get_shot, which is when its clock starts.

struct YourTurn {
  static constexpr std::string_view kType = "your_turn";
  std::int64_t game_id = 0;
  std::int64_t state_id = 0;
  bool operator==(const YourTurn&) const = default;
};

struct GameEnded {
  static constexpr std::string_view kType = "game_ended";
  std::int64_t game_id = 0;
  bool won = false;
  rules::EndReason end_reason = rules::EndReason::kNone;  // FastFiz's games.end_reason (§14)
  bool operator==(const GameEnded&) const = default;
};

using Message = std::variant<Hello, RegisterAgent, GetShot, SubmitShot, Ping, Admin, HelloResult,
                             RegisterAgentResult, GetShotResult, SubmitShotResult, PingResult,
                             AdminResult, ErrorResponse, YourTurn, GameEnded>;

std::string_view messageType(const Message& m);
bool isRequest(const Message& m);   // hello .. admin
bool isResponse(const Message& m);  // *_result and error
bool isNotice(const Message& m);    // your_turn, game_ended
// The id of a request or response (ErrorResponse: possibly none); nullopt for notices.
std::optional<RequestId> messageId(const Message& m);
// Sets the id of a request or response; no effect on notices.
void setMessageId(Message& m, RequestId id);

// The JSON object of a message. Does not validate (see validate()).
nlohmann::json toJson(const Message& m);
// toJson, dumped compactly, without the framing '\n'.
std::string encodeLine(const Message& m);

// Decodes a JSON object with every check listed at the top of this file. Errors: bad_request,
// out_of_range, unknown_type (bad_json for a non-object).
Result<Message> fromJson(const nlohmann::json& j);
// parseJsonLine + fromJson.
Result<Message> decodeLine(std::string_view line);

// The checks fromJson would make on the receiving side, applied before sending.
std::optional<Error> validate(const Message& m);

// Whether a hello speaks this protocol version: nullopt, or the version_mismatch error a
// server answers with (its message names both versions).
std::optional<Error> helloMismatch(const Hello& hello);

// The error a server sends for an undecodable request (its id echoed when it had one).
ErrorResponse errorFor(const nlohmann::json& request, Error error);

}  // namespace ghostball::protocol
