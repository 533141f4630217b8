#include "protocol/messages.h"

#include <array>
#include <utility>

#include "protocol/json_reader.h"
#include "protocol/state_json.h"

namespace ghostball::protocol {

using detail::JsonReader;
using nlohmann::json;

bool SubmitShot::operator==(const SubmitShot& o) const {
  return id == o.id && game_id == o.game_id && state_id == o.state_id &&
         shot.params == o.shot.params && shot.cue_x == o.shot.cue_x && shot.cue_y == o.shot.cue_y &&
         shot.ball == o.shot.ball && shot.pocket == o.shot.pocket &&
         shot.decision == o.shot.decision && shot.time_spent == o.shot.time_spent;
}

namespace {

constexpr std::array<std::string_view, 3> kStatusNames = {"accepted", "shot_impossible_resubmit",
                                                          "time_expired"};

// --- Encoding --------------------------------------------------------------------------------

json head(std::string_view type, RequestId id) {
  return {{"type", std::string(type)}, {"id", id}};
}

json encode(const Hello& m) {
  json j = head(m.kType, m.id);
  j["protocol"] = m.protocol;
  j["version"] = m.version;
  if (!m.client.empty()) j["client"] = m.client;
  if (!m.admin_token.empty()) j["admin_token"] = m.admin_token;
  return j;
}

json encode(const RegisterAgent& m) {
  json j = head(m.kType, m.id);
  j["name"] = m.name;
  j["password"] = m.password;
  if (!m.owner.empty()) j["owner"] = m.owner;
  if (!m.config.empty()) j["config"] = m.config;
  return j;
}

json encode(const GetShot& m) {
  json j = head(m.kType, m.id);
  j["wait_ms"] = m.wait_ms;
  return j;
}

json encode(const SubmitShot& m) {
  json j = head(m.kType, m.id);
  j["game_id"] = m.game_id;
  j["state_id"] = m.state_id;
  j["a"] = m.shot.params.a;
  j["b"] = m.shot.params.b;
  j["theta"] = m.shot.params.theta;
  j["phi"] = m.shot.params.phi;
  j["v"] = m.shot.params.v;
  j["cue_x"] = m.shot.cue_x;
  j["cue_y"] = m.shot.cue_y;
  j["ball"] = m.shot.ball;
  j["pocket"] = static_cast<int>(m.shot.pocket);
  j["decision"] = static_cast<int>(m.shot.decision);
  j["time_spent"] = m.shot.time_spent;
  return j;
}

json encode(const Ping& m) {
  return head(m.kType, m.id);
}

json encode(const Admin& m) {
  json j = head(m.kType, m.id);
  j["command"] = m.command;
  j["args"] = m.args;
  return j;
}

json encode(const HelloResult& m) {
  json j = head(m.kType, m.id);
  j["protocol"] = m.protocol;
  j["version"] = m.version;
  j["server"] = m.server;
  j["max_line_bytes"] = m.max_line_bytes;
  return j;
}

json encode(const RegisterAgentResult& m) {
  json j = head(m.kType, m.id);
  j["agent_id"] = m.agent_id;
  return j;
}

json encode(const GetShotResult& m) {
  json j = head(m.kType, m.id);
  j["shot_available"] = m.shot.has_value();
  if (m.shot) {
    const PendingShot& p = *m.shot;
    j["game_id"] = p.game_id;
    j["state_id"] = p.state_id;
    j["state_info"] = p.state_info;
    j["noise_info"] = p.noise_info;
    j["state"] = gameStateToJson(p.state);
    j["clocks"] = {{"time_left", p.clocks.time_left}, {"time_left_opp", p.clocks.time_left_opp}};
  }
  return j;
}

json encode(const SubmitShotResult& m) {
  json j = head(m.kType, m.id);
  j["status"] = std::string(submitStatusName(m.status));
  return j;
}

json encode(const PingResult& m) {
  return head(m.kType, m.id);
}

json encode(const AdminResult& m) {
  json j = head(m.kType, m.id);
  j["result"] = m.result;
  return j;
}

json encode(const ErrorResponse& m) {
  return errorEnvelope(m.id, m.error);
}

json encode(const YourTurn& m) {
  return {{"type", std::string(m.kType)}, {"game_id", m.game_id}, {"state_id", m.state_id}};
}

json encode(const GameEnded& m) {
  return {{"type", std::string(m.kType)},
          {"game_id", m.game_id},
          {"won", m.won},
          {"end_reason", static_cast<int>(m.end_reason)}};
}

// --- Decoding --------------------------------------------------------------------------------

Result<Message> done(JsonReader& r, Message m) {
  if (const auto& e = r.finish()) return *e;
  return Message(std::move(m));
}

Result<Message> decodeHello(JsonReader& r) {
  Hello m;
  m.id = r.requestId("id");
  m.protocol = r.string("protocol", 1, kMaxNameBytes, true);
  // Any version decodes, so that a peer of another version gets version_mismatch (see
  // helloMismatch) rather than a range error; likewise unknown fields are tolerated here only.
  m.version = static_cast<int>(r.integer("version", 0, 1'000'000));
  m.client = r.optionalString("client", 0, kMaxSoftwareBytes).value_or("");
  m.admin_token = r.optionalString("admin_token", 1, kMaxPasswordBytes, true).value_or("");
  if (r.failed()) return *r.error();
  return Message(std::move(m));
}

Result<Message> decodeRegisterAgent(JsonReader& r) {
  RegisterAgent m;
  m.id = r.requestId("id");
  m.name = r.string("name", 1, kMaxNameBytes, true);
  m.password = r.string("password", 1, kMaxPasswordBytes);
  m.owner = r.optionalString("owner", 0, kMaxNameBytes, true).value_or("");
  m.config = r.optionalString("config", 0, kMaxConfigBytes, true).value_or("");
  return done(r, std::move(m));
}

Result<Message> decodeGetShot(JsonReader& r) {
  GetShot m;
  m.id = r.requestId("id");
  m.wait_ms = r.optionalInteger("wait_ms", 0, kMaxWaitMs).value_or(0);
  return done(r, m);
}

Result<Message> decodeSubmitShot(JsonReader& r) {
  SubmitShot m;
  m.id = r.requestId("id");
  m.game_id = r.integer("game_id", 0, kMaxObjectId);
  m.state_id = r.integer("state_id", 0, kMaxObjectId);
  auto& p = m.shot.params;
  p.a = r.number("a", -kMaxMagnitude, kMaxMagnitude);
  p.b = r.number("b", -kMaxMagnitude, kMaxMagnitude);
  p.theta = r.number("theta", -kMaxMagnitude, kMaxMagnitude);
  p.phi = r.number("phi", -kMaxMagnitude, kMaxMagnitude);
  p.v = r.number("v", -kMaxMagnitude, kMaxMagnitude);
  m.shot.cue_x = r.number("cue_x", -kMaxMagnitude, kMaxMagnitude);
  m.shot.cue_y = r.number("cue_y", -kMaxMagnitude, kMaxMagnitude);
  m.shot.ball = static_cast<physics::BallId>(r.integer("ball", 0, physics::kUnknownBall));
  m.shot.pocket = static_cast<physics::Pocket>(r.integer("pocket", 0, 6));
  m.shot.decision = static_cast<rules::Decision>(r.integer("decision", 0, 5));
  m.shot.time_spent = r.number("time_spent", 0.0, kMaxSeconds);
  return done(r, m);
}

Result<Message> decodePing(JsonReader& r) {
  Ping m;
  m.id = r.requestId("id");
  return done(r, m);
}

bool isCommandName(const std::string& s) {
  for (const char c : s) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

Result<Message> decodeAdmin(JsonReader& r) {
  Admin m;
  m.id = r.requestId("id");
  m.command = r.string("command", 1, kMaxCommandBytes);
  if (!r.failed() && !isCommandName(m.command)) {
    r.fail(ErrorCode::kBadRequest, r.fieldPath("command") + ": must match [a-z0-9_]+");
  }
  if (r.has("args")) {
    if (const json* a = r.object("args")) m.args = *a;
  }
  return done(r, std::move(m));
}

Result<Message> decodeHelloResult(JsonReader& r) {
  HelloResult m;
  m.id = r.requestId("id");
  m.protocol = r.string("protocol", 1, kMaxNameBytes, true);
  m.version = static_cast<int>(r.integer("version", 0, 1'000'000));
  m.server = r.string("server", 0, kMaxSoftwareBytes);
  m.max_line_bytes = r.integer("max_line_bytes", 1, std::int64_t{1} << 40);
  return done(r, std::move(m));
}

Result<Message> decodeRegisterAgentResult(JsonReader& r) {
  RegisterAgentResult m;
  m.id = r.requestId("id");
  m.agent_id = r.integer("agent_id", 0, kMaxObjectId);
  return done(r, m);
}

Result<Message> decodeGetShotResult(JsonReader& r) {
  GetShotResult m;
  m.id = r.requestId("id");
  if (r.boolean("shot_available")) {
    PendingShot p;
    p.game_id = r.integer("game_id", 0, kMaxObjectId);
    p.state_id = r.integer("state_id", 0, kMaxObjectId);
    p.state_info = r.string("state_info", 1, kMaxStateInfoBytes);
    p.noise_info = r.string("noise_info", 0, kMaxNoiseInfoBytes);
    if (const json* st = r.object("state")) {
      auto s = gameStateFromJson(*st, r.fieldPath("state"));
      if (!s) {
        r.fail(s.error().code, s.error().message);
      } else {
        p.state = std::move(s).value();
      }
    }
    if (const json* c = r.object("clocks")) {
      JsonReader cr(*c, r.fieldPath("clocks"));
      p.clocks.time_left = cr.number("time_left", -kMaxSeconds, kMaxSeconds);
      p.clocks.time_left_opp = cr.number("time_left_opp", -kMaxSeconds, kMaxSeconds);
      if (const auto& e = cr.finish()) r.fail(e->code, e->message);
    }
    m.shot = std::move(p);
  }
  return done(r, std::move(m));
}

Result<Message> decodeSubmitShotResult(JsonReader& r) {
  SubmitShotResult m;
  m.id = r.requestId("id");
  const std::string s = r.string("status", 1, 64);
  if (!r.failed()) {
    if (const auto st = submitStatusFromName(s)) {
      m.status = *st;
    } else {
      r.fail(ErrorCode::kBadRequest, r.fieldPath("status") + ": unknown status '" + s + "'");
    }
  }
  return done(r, m);
}

Result<Message> decodePingResult(JsonReader& r) {
  PingResult m;
  m.id = r.requestId("id");
  return done(r, m);
}

Result<Message> decodeAdminResult(JsonReader& r) {
  AdminResult m;
  m.id = r.requestId("id");
  if (const json* v = r.any("result")) m.result = *v;
  return done(r, std::move(m));
}

Result<Message> decodeError(JsonReader& r, const json& j) {
  ErrorResponse m;
  if (const json* id = r.any("id"); id && !id->is_null()) {
    m.id = requestIdOf(j);
    if (!m.id) {
      r.fail(ErrorCode::kBadRequest, "error.id: expected null or an integer 0..2^53-1");
    }
  }
  if (const json* e = r.object("error")) {
    JsonReader er(*e, "error.error");
    const std::string code = er.string("code", 1, 64);
    m.error.message = er.string("message", 0, kMaxMessageBytes);
    if (!er.failed()) {
      if (const auto c = errorCodeFromName(code)) {
        m.error.code = *c;
      } else {
        er.fail(ErrorCode::kBadRequest, "error.error.code: unknown error code '" + code + "'");
      }
    }
    if (const auto& err = er.finish()) r.fail(err->code, err->message);
  }
  return done(r, std::move(m));
}

Result<Message> decodeYourTurn(JsonReader& r) {
  YourTurn m;
  m.game_id = r.integer("game_id", 0, kMaxObjectId);
  m.state_id = r.integer("state_id", 0, kMaxObjectId);
  return done(r, m);
}

Result<Message> decodeGameEnded(JsonReader& r) {
  GameEnded m;
  m.game_id = r.integer("game_id", 0, kMaxObjectId);
  m.won = r.boolean("won");
  m.end_reason = static_cast<rules::EndReason>(r.integer("end_reason", 0, 255));
  return done(r, m);
}

}  // namespace

std::string_view submitStatusName(SubmitStatus s) {
  return kStatusNames[static_cast<std::size_t>(s)];
}

std::optional<SubmitStatus> submitStatusFromName(std::string_view name) {
  for (std::size_t i = 0; i < kStatusNames.size(); ++i) {
    if (kStatusNames[i] == name) return static_cast<SubmitStatus>(i);
  }
  return std::nullopt;
}

std::string_view messageType(const Message& m) {
  return std::visit([](const auto& v) { return std::decay_t<decltype(v)>::kType; }, m);
}

bool isRequest(const Message& m) {
  return m.index() <= 5;
}
bool isResponse(const Message& m) {
  return m.index() >= 6 && m.index() <= 12;
}
bool isNotice(const Message& m) {
  return m.index() >= 13;
}

std::optional<RequestId> messageId(const Message& m) {
  return std::visit(
      [](const auto& v) -> std::optional<RequestId> {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, YourTurn> || std::is_same_v<T, GameEnded>) {
          return std::nullopt;
        } else {
          return v.id;
        }
      },
      m);
}

void setMessageId(Message& m, RequestId id) {
  std::visit(
      [id](auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (!std::is_same_v<T, YourTurn> && !std::is_same_v<T, GameEnded>) v.id = id;
      },
      m);
}

json toJson(const Message& m) {
  return std::visit([](const auto& v) { return encode(v); }, m);
}

std::string encodeLine(const Message& m) {
  return dumpJson(toJson(m));
}

Result<Message> fromJson(const json& j) {
  if (!j.is_object()) {
    return Error{ErrorCode::kBadJson, std::string("a message must be a JSON object, got ") +
                                          std::string(detail::jsonTypeName(j))};
  }
  const auto t = j.find("type");
  if (t == j.end()) return Error{ErrorCode::kBadRequest, "message: missing field 'type'"};
  if (!t->is_string()) {
    return Error{ErrorCode::kBadRequest,
                 "message.type: expected a string, got " + std::string(detail::jsonTypeName(*t))};
  }
  const auto& type = t->get_ref<const std::string&>();
  JsonReader r(j, type.size() <= 64 ? type : std::string("message"));  // known types are short
  r.skip("type");
  if (type == Hello::kType) return decodeHello(r);
  if (type == RegisterAgent::kType) return decodeRegisterAgent(r);
  if (type == GetShot::kType) return decodeGetShot(r);
  if (type == SubmitShot::kType) return decodeSubmitShot(r);
  if (type == Ping::kType) return decodePing(r);
  if (type == Admin::kType) return decodeAdmin(r);
  if (type == HelloResult::kType) return decodeHelloResult(r);
  if (type == RegisterAgentResult::kType) return decodeRegisterAgentResult(r);
  if (type == GetShotResult::kType) return decodeGetShotResult(r);
  if (type == SubmitShotResult::kType) return decodeSubmitShotResult(r);
  if (type == PingResult::kType) return decodePingResult(r);
  if (type == AdminResult::kType) return decodeAdminResult(r);
  if (type == ErrorResponse::kType) return decodeError(r, j);
  if (type == YourTurn::kType) return decodeYourTurn(r);
  if (type == GameEnded::kType) return decodeGameEnded(r);
  return Error{ErrorCode::kUnknownType, "unknown message type '" + truncateUtf8(type, 64) + "'"};
}

Result<Message> decodeLine(std::string_view line) {
  auto j = parseJsonLine(line);
  if (!j) return j.error();
  return fromJson(j.value());
}

std::optional<Error> validate(const Message& m) {
  auto r = fromJson(toJson(m));
  if (!r) return r.error();
  return std::nullopt;
}

ErrorResponse errorFor(const json& request, Error error) {
  return ErrorResponse{requestIdOf(request), std::move(error)};
}

std::optional<Error> helloMismatch(const Hello& hello) {
  if (hello.protocol == kProtocolName && hello.version == kProtocolVersion) return std::nullopt;
  return Error{ErrorCode::kVersionMismatch,
               "this server speaks " + std::string(kProtocolName) + " version " +
                   std::to_string(kProtocolVersion) + "; the client asked for " +
                   hello.protocol.substr(0, 64) + " version " + std::to_string(hello.version)};
}

}  // namespace ghostball::protocol
