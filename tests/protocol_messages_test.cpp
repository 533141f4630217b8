// The protocol's message codec (protocol/messages.h, envelope.h, state_json.h): a round trip of
// every message, and the strict rejections — malformed JSON, unknown types, missing, mistyped
// and unknown fields, huge numbers, NaN, bad strings.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <regex>
#include <set>
#include <string>

#include "physics/noise.h"
#include "physics/rng.h"
#include "protocol/envelope.h"
#include "protocol/messages.h"
#include "protocol/state_json.h"
#include "rules/game.h"
#include "rules/game_codec.h"

using namespace ghostball;
using namespace ghostball::protocol;
using nlohmann::json;

namespace {

rules::GameState rackedEightBall() {
  physics::Rng rng(7);
  rules::GameState s = rules::rackedState(rules::GameType::kEightBall, rng);
  s.time_left = 600.0;
  s.time_left_opp = 577.25;
  return s;
}

PendingShot samplePending() {
  PendingShot p;
  p.game_id = 12;
  p.state_id = 345;
  p.state = rackedEightBall();
  p.state_info = rules::formatGameState(p.state);
  p.noise_info = physics::formatNoise(physics::Noise::fastfiz());
  p.clocks = {600.0, 577.25};
  return p;
}

SubmitShot sampleSubmit() {
  SubmitShot m;
  m.id = 9;
  m.game_id = 12;
  m.state_id = 345;
  m.shot.params = {0.5, -1.25, 5.0, 271.5, 4.0};
  m.shot.cue_x = 0.6;
  m.shot.cue_y = 0.7;
  m.shot.ball = 3;
  m.shot.pocket = physics::Pocket::kNE;
  m.shot.decision = rules::Decision::kNoDecision;
  m.shot.time_spent = 1.75;
  return m;
}

std::vector<Message> everyMessage() {
  GetShotResult none;
  none.id = 4;
  GetShotResult some;
  some.id = 5;
  some.shot = samplePending();
  Admin admin;
  admin.id = 8;
  admin.command = "create_match";
  admin.args = {{"agents", {1, 2}}, {"games", 4}};
  AdminResult admin_result;
  admin_result.id = 8;
  admin_result.result = {{"match_id", 3}};
  return {
      Hello{1, "ghostball", 1, "ghostball-agent/0.1.0", "an-admin-token"},
      RegisterAgent{2, "greedy", "s3cret", "tester", "greedy.cfg"},
      GetShot{3, 5000},
      sampleSubmit(),
      Ping{6},
      admin,
      HelloResult{1, "ghostball", 1, "ghostball-server/0.1.0", 65536},
      RegisterAgentResult{2, 17},
      none,
      some,
      SubmitShotResult{9, SubmitStatus::kShotImpossibleResubmit},
      PingResult{6},
      admin_result,
      ErrorResponse{9, {ErrorCode::kStaleState, "state 344 was already played"}},
      ErrorResponse{std::nullopt, {ErrorCode::kBadJson, "syntax error"}},
      YourTurn{12, 346},
      GameEnded{12, true, rules::EndReason::kWon},
  };
}

ErrorCode codeOf(const std::string& line) {
  auto r = decodeLine(line);
  REQUIRE_FALSE(r.ok());
  return r.error().code;
}

std::string messageOf(const std::string& line) {
  auto r = decodeLine(line);
  REQUIRE_FALSE(r.ok());
  return r.error().message;
}

json submitJson() {
  return toJson(Message(sampleSubmit()));
}

ErrorCode codeOfJson(const json& j) {
  auto r = fromJson(j);
  REQUIRE_FALSE(r.ok());
  return r.error().code;
}

}  // namespace

TEST_CASE("protocol codec: every message round-trips through its line", "[protocol][codec]") {
  const auto messages = everyMessage();
  std::set<std::size_t> kinds;
  for (const auto& m : messages) {
    INFO(messageType(m));
    kinds.insert(m.index());
    const std::string line = encodeLine(m);
    CHECK(line.find('\n') == std::string::npos);
    auto back = decodeLine(line);
    REQUIRE(back.ok());
    CHECK(back.value() == m);
    CHECK_FALSE(validate(m).has_value());
    CHECK(toJson(back.value()) == toJson(m));
  }
  CHECK(kinds.size() == std::variant_size_v<Message>);  // every alternative is covered
}

TEST_CASE("protocol codec: message classes, ids and types", "[protocol][codec]") {
  for (const auto& m : everyMessage()) {
    const auto j = toJson(m);
    CHECK(j.at("type") == std::string(messageType(m)));
    const int classes = int(isRequest(m)) + int(isResponse(m)) + int(isNotice(m));
    CHECK(classes == 1);
    if (isNotice(m)) {
      CHECK_FALSE(j.contains("id"));
      CHECK_FALSE(messageId(m).has_value());
    } else {
      CHECK(j.contains("id"));
    }
  }
  Message m = Ping{1};
  setMessageId(m, 77);
  CHECK(messageId(m) == RequestId{77});
}

TEST_CASE(
    "protocol codec: a pending shot carries the FastFiz strings and the same state structured",
    "[protocol][codec]") {
  const PendingShot p = samplePending();
  // The structured state and the FastFiz string describe one state.
  auto parsed = rules::parseGameState(p.state_info);
  REQUIRE(parsed.ok());
  auto from_json = gameStateFromJson(gameStateToJson(p.state));
  REQUIRE(from_json.ok());
  CHECK(from_json.value() == p.state);
  CHECK(parsed.value().table.count == from_json.value().table.count);
  CHECK(parsed.value().turn_type == from_json.value().turn_type);
  CHECK(p.noise_info.rfind("2 ", 0) == 0);

  const json j = gameStateToJson(p.state);
  CHECK(j.at("game_type") == 1);
  CHECK(j.at("turn_type") == 4);
  CHECK(j.at("balls").size() == 16);
  CHECK(j.at("balls")[0].at("id") == 0);
  CHECK(j.at("balls")[0].at("x").get<double>() == p.state.table.balls[0].pos.x);  // full precision
}

TEST_CASE("protocol codec: nine-ball states and their fields round-trip", "[protocol][codec]") {
  physics::Rng rng(3);
  rules::GameState s = rules::rackedState(rules::GameType::kNineBall, rng);
  s.turn_type = rules::TurnType::kNineBallPushOut;
  s.fouls = 2;
  s.fouls_opp = 1;
  s.time_left = -0.5;  // a timeout leaves a negative clock
  auto back = gameStateFromJson(gameStateToJson(s));
  REQUIRE(back.ok());
  CHECK(back.value() == s);
}

TEST_CASE("protocol codec: the turn-type table agrees with the rules", "[protocol][codec]") {
  for (int g = 1; g <= 2; ++g) {
    for (int t = 0; t <= 9; ++t) {
      rules::GameState s;
      s.game_type = static_cast<rules::GameType>(g);
      s.turn_type = static_cast<rules::TurnType>(t);
      const bool legal = rules::isLegalTurnType(s.game_type, s.turn_type);
      INFO("game " << g << " turn " << t);
      CHECK(gameStateFromJson(gameStateToJson(s)).ok() == legal);
    }
  }
}

TEST_CASE("protocol codec: error codes have unique stable snake_case names", "[protocol][codec]") {
  const std::regex snake("[a-z][a-z0-9]*(_[a-z0-9]+)*");
  std::set<std::string> names;
  for (int i = 0; i < kErrorCodeCount; ++i) {
    const auto code = static_cast<ErrorCode>(i);
    const std::string name(errorCodeName(code));
    CHECK(std::regex_match(name, snake));
    CHECK(names.insert(name).second);
    CHECK(errorCodeFromName(name) == code);
  }
  CHECK_FALSE(errorCodeFromName("no_such_code").has_value());
  // A few names are contracts with FastFiz-era clients and the docs.
  CHECK(errorCodeName(ErrorCode::kLineTooLong) == "line_too_long");
  CHECK(errorCodeName(ErrorCode::kUnknownType) == "unknown_type");
  CHECK(errorCodeName(ErrorCode::kBadPassword) == "bad_password");
  CHECK(submitStatusName(SubmitStatus::kShotImpossibleResubmit) == "shot_impossible_resubmit");
}

TEST_CASE("protocol codec: malformed JSON is bad_json", "[protocol][codec][reject]") {
  CHECK(codeOf("{") == ErrorCode::kBadJson);
  CHECK(codeOf("{\"type\":\"ping\",\"id\":1,}") == ErrorCode::kBadJson);
  CHECK(codeOf("{'type':'ping'}") == ErrorCode::kBadJson);
  CHECK(codeOf("{\"type\":\"ping\",\"id\":1} trailing") == ErrorCode::kBadJson);
  CHECK(codeOf("{\"type\":\"ping\",\"id\":NaN}") == ErrorCode::kBadJson);
  CHECK(codeOf("{\"type\":\"ping\",\"id\":Infinity}") == ErrorCode::kBadJson);
  CHECK(codeOf("{\"type\":\"ping\" /* c */,\"id\":1}") == ErrorCode::kBadJson);
  CHECK(codeOf("[]") == ErrorCode::kBadJson);
  CHECK(codeOf("42") == ErrorCode::kBadJson);
  CHECK(codeOf("\"ping\"") == ErrorCode::kBadJson);
  CHECK(codeOf("null") == ErrorCode::kBadJson);
  // Duplicate keys: which one wins is undefined, so neither does.
  CHECK(codeOf("{\"type\":\"ping\",\"id\":1,\"id\":2}") == ErrorCode::kBadJson);
  CHECK_THAT(messageOf("{\"type\":\"ping\",\"id\":1,\"id\":2}"),
             Catch::Matchers::Contains("duplicate key 'id'"));
  // Nesting is bounded.
  std::string deep = "{\"type\":\"admin\",\"id\":1,\"command\":\"x\",\"args\":{\"a\":";
  for (int i = 0; i < 40; ++i) deep += "[";
  for (int i = 0; i < 40; ++i) deep += "]";
  deep += "}}";
  CHECK(codeOf(deep) == ErrorCode::kBadJson);
}

TEST_CASE("protocol codec: unknown and missing types", "[protocol][codec][reject]") {
  CHECK(codeOf(R"({"type":"get_shots","id":1})") == ErrorCode::kUnknownType);
  CHECK(codeOf(R"({"type":"","id":1})") == ErrorCode::kUnknownType);
  CHECK_THAT(messageOf(R"({"type":"launch_missiles","id":1})"),
             Catch::Matchers::Contains("launch_missiles"));
  CHECK(codeOf(R"({"id":1})") == ErrorCode::kBadRequest);
  CHECK(codeOf(R"({"type":7,"id":1})") == ErrorCode::kBadRequest);
  // The id of a bad request is still echoed in the error.
  const auto j = parseJsonLine(R"({"type":"get_shots","id":31})");
  REQUIRE(j.ok());
  const ErrorResponse e = errorFor(j.value(), fromJson(j.value()).error());
  CHECK(e.id == RequestId{31});
  CHECK(e.error.code == ErrorCode::kUnknownType);
  CHECK(toJson(Message(e)).at("error").at("code") == "unknown_type");
}

TEST_CASE("protocol codec: every missing submit_shot field is bad_request naming it",
          "[protocol][codec][reject]") {
  const json full = submitJson();
  for (const auto& [key, value] : full.items()) {
    if (key == "type") continue;
    json j = full;
    j.erase(key);
    auto r = fromJson(j);
    INFO(key);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().code == ErrorCode::kBadRequest);
    CHECK_THAT(r.error().message, Catch::Matchers::Contains("'" + key + "'"));
  }
}

TEST_CASE("protocol codec: mistyped fields are bad_request", "[protocol][codec][reject]") {
  const json full = submitJson();
  for (const auto& [key, value] : full.items()) {
    if (key == "type") continue;
    for (const json& wrong :
         {json("1"), json(true), json(nullptr), json::array(), json::object()}) {
      json j = full;
      j[key] = wrong;
      INFO(key << " = " << wrong.dump());
      CHECK(codeOfJson(j) == ErrorCode::kBadRequest);
    }
  }
  // Integers must be JSON integers.
  json j = full;
  j["ball"] = 3.5;
  CHECK(codeOfJson(j) == ErrorCode::kBadRequest);
  j = full;
  j["id"] = 1.5;
  CHECK(codeOfJson(j) == ErrorCode::kBadRequest);
  CHECK(codeOf(R"({"type":"get_shot","id":1,"wait_ms":"100"})") == ErrorCode::kBadRequest);
  CHECK(codeOf(R"({"type":"register_agent","id":1,"name":5,"password":"p"})") ==
        ErrorCode::kBadRequest);
  CHECK(codeOf(R"({"type":"game_ended","game_id":1,"won":1,"end_reason":1})") ==
        ErrorCode::kBadRequest);
}

TEST_CASE("protocol codec: unknown fields are bad_request (hello excepted)",
          "[protocol][codec][reject]") {
  json j = submitJson();
  j["spin"] = 1;
  CHECK(codeOfJson(j) == ErrorCode::kBadRequest);
  CHECK_THAT(fromJson(j).error().message, Catch::Matchers::Contains("unknown field 'spin'"));
  CHECK(codeOf(R"({"type":"ping","id":1,"extra":null})") == ErrorCode::kBadRequest);
  CHECK(codeOf(R"({"type":"your_turn","id":1,"game_id":1,"state_id":2})") ==
        ErrorCode::kBadRequest);  // notices carry no id
  // Nothing but shot_available when no shot is available.
  CHECK(codeOf(R"({"type":"get_shot_result","id":1,"shot_available":false,"game_id":3})") ==
        ErrorCode::kBadRequest);
  // Nested objects are strict too.
  GetShotResult g;
  g.id = 1;
  g.shot = samplePending();
  json gj = toJson(Message(g));
  gj["state"]["balls"][2]["vx"] = 0.0;
  CHECK(codeOfJson(gj) == ErrorCode::kBadRequest);
  CHECK_THAT(fromJson(gj).error().message, Catch::Matchers::Contains("state.balls[2]"));
  gj = toJson(Message(g));
  gj["clocks"]["extra"] = 1;
  CHECK(codeOfJson(gj) == ErrorCode::kBadRequest);

  // Hello decodes whatever a future version adds, so the version check can answer it.
  auto h = decodeLine(R"({"type":"hello","id":1,"protocol":"ghostball","version":2,"caps":[]})");
  REQUIRE(h.ok());
  const auto mismatch = helloMismatch(std::get<Hello>(h.value()));
  REQUIRE(mismatch.has_value());
  CHECK(mismatch->code == ErrorCode::kVersionMismatch);
  CHECK_THAT(mismatch->message, Catch::Matchers::Contains("version 2"));
  CHECK_FALSE(helloMismatch(Hello{}).has_value());
  CHECK(helloMismatch(Hello{1, "fastfiz", 1, "", ""})->code == ErrorCode::kVersionMismatch);
}

TEST_CASE("protocol codec: huge numbers are out_of_range", "[protocol][codec][reject]") {
  // Beyond any double: the parser refuses, with the range code.
  CHECK(codeOf(R"({"type":"ping","id":1e400})") == ErrorCode::kOutOfRange);
  CHECK(codeOf(R"({"type":"get_shot","id":1,"wait_ms":-1e999})") == ErrorCode::kOutOfRange);
  // Beyond 64 bits (parsed as doubles) and beyond 2^53 for ids.
  CHECK(codeOf(R"({"type":"ping","id":123456789012345678901234567890})") == ErrorCode::kOutOfRange);
  CHECK(codeOf(R"({"type":"ping","id":18446744073709551615})") == ErrorCode::kOutOfRange);
  CHECK(codeOf(R"({"type":"ping","id":9007199254740992})") == ErrorCode::kOutOfRange);
  CHECK(decodeLine(R"({"type":"ping","id":9007199254740991})").ok());
  CHECK(codeOf(R"({"type":"ping","id":-1})") == ErrorCode::kOutOfRange);
  CHECK(codeOf(R"({"type":"ping","id":1e30})") == ErrorCode::kOutOfRange);

  const json full = submitJson();
  for (const char* key : {"a", "b", "theta", "phi", "v", "cue_x", "cue_y", "time_spent"}) {
    for (const double huge : {1e300, -1e300, 1e8, std::numeric_limits<double>::max()}) {
      json j = full;
      j[key] = huge;
      INFO(key << " = " << huge);
      CHECK(codeOfJson(j) == ErrorCode::kOutOfRange);
    }
  }
  // Enumerations and counters.
  for (const auto& [key, bad] :
       std::vector<std::pair<std::string, json>>{{"ball", 17},
                                                 {"ball", -1},
                                                 {"pocket", 7},
                                                 {"decision", 6},
                                                 {"game_id", -1},
                                                 {"state_id", json(std::uint64_t{1} << 63)},
                                                 {"time_spent", -0.001}}) {
    json j = full;
    j[key] = bad;
    INFO(key << " = " << bad.dump());
    CHECK(codeOfJson(j) == ErrorCode::kOutOfRange);
  }
  CHECK(codeOf(R"({"type":"get_shot","id":1,"wait_ms":600001})") == ErrorCode::kOutOfRange);
  CHECK(codeOf(R"({"type":"get_shot","id":1,"wait_ms":-1})") == ErrorCode::kOutOfRange);
  CHECK(decodeLine(R"({"type":"get_shot","id":1,"wait_ms":600000})").ok());
  CHECK(decodeLine(R"({"type":"get_shot","id":1})").ok());  // wait_ms defaults to 0
}

TEST_CASE("protocol codec: NaN and infinity are caught before sending",
          "[protocol][codec][reject]") {
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
    SubmitShot m = sampleSubmit();
    m.shot.params.phi = bad;
    const auto e = validate(m);
    REQUIRE(e.has_value());
    CHECK(e->code == ErrorCode::kOutOfRange);
    CHECK_THAT(e->message, Catch::Matchers::Contains("phi"));

    GetShotResult g;
    g.shot = samplePending();
    g.shot->state.table.balls[5].pos.y = bad;
    REQUIRE(validate(g).has_value());
    CHECK(validate(g)->code == ErrorCode::kOutOfRange);
    g.shot = samplePending();
    g.shot->clocks.time_left_opp = bad;
    CHECK(validate(g)->code == ErrorCode::kOutOfRange);
  }
}

TEST_CASE("protocol codec: strings are checked", "[protocol][codec][reject]") {
  CHECK(codeOf(R"({"type":"register_agent","id":1,"name":"","password":"p"})") ==
        ErrorCode::kBadRequest);
  CHECK(codeOf(R"({"type":"register_agent","id":1,"name":"a\tb","password":"p"})") ==
        ErrorCode::kBadRequest);
  CHECK(codeOf(R"({"type":"register_agent","id":1,"name":"a","password":""})") ==
        ErrorCode::kBadRequest);
  const std::string long_name(65, 'x');
  CHECK(codeOf(R"({"type":"register_agent","id":1,"name":")" + long_name +
               R"(","password":"p"})") == ErrorCode::kBadRequest);
  // UTF-8 names are fine; lone surrogates are not JSON the parser accepts.
  auto ok = decodeLine(R"({"type":"register_agent","id":1,"name":"Zoë \u00e9 🎱","password":"p"})");
  REQUIRE(ok.ok());
  CHECK(std::get<RegisterAgent>(ok.value()).name == "Zoë é 🎱");
  CHECK(codeOf(R"({"type":"register_agent","id":1,"name":"\ud800","password":"p"})") ==
        ErrorCode::kBadJson);
  CHECK(codeOf(R"({"type":"admin","id":1,"command":"Drop Table"})") == ErrorCode::kBadRequest);
  CHECK(codeOf(R"({"type":"admin","id":1,"command":"x","args":[1]})") == ErrorCode::kBadRequest);
  CHECK(codeOf(R"({"type":"submit_shot_result","id":1,"status":"maybe"})") ==
        ErrorCode::kBadRequest);
  CHECK(codeOf(R"({"type":"error","id":1,"error":{"code":"no_such_code","message":""}})") ==
        ErrorCode::kBadRequest);
  CHECK(codeOf(R"({"type":"error","id":"1","error":{"code":"timeout","message":""}})") ==
        ErrorCode::kBadRequest);
}

TEST_CASE("protocol codec: structured states are validated", "[protocol][codec][reject]") {
  const json good = gameStateToJson(rackedEightBall());
  const auto code = [](const json& j) {
    auto r = gameStateFromJson(j);
    REQUIRE_FALSE(r.ok());
    return r.error().code;
  };
  json j = good;
  j["game_type"] = 3;
  CHECK(code(j) == ErrorCode::kOutOfRange);
  j = good;
  j["turn_type"] = 8;  // a 9-ball turn type in 8-ball
  CHECK(code(j) == ErrorCode::kOutOfRange);
  j = good;
  j["balls"].push_back(good["balls"][0]);  // 17 balls
  CHECK(code(j) == ErrorCode::kOutOfRange);
  j = good;
  j["balls"][3]["id"] = 16;
  CHECK(code(j) == ErrorCode::kOutOfRange);
  j = good;
  j["balls"][3]["state"] = 14;
  CHECK(code(j) == ErrorCode::kOutOfRange);
  j = good;
  j["balls"][3]["x"] = 1e12;
  CHECK(code(j) == ErrorCode::kOutOfRange);
  j = good;
  j["balls"][3] = 5;
  CHECK(code(j) == ErrorCode::kBadRequest);
  j = good;
  j["open_table"] = 1;
  CHECK(code(j) == ErrorCode::kBadRequest);
  j = good;
  j.erase("solids");
  CHECK(code(j) == ErrorCode::kBadRequest);
  j = good;
  j["fouls"] = -1;
  CHECK(code(j) == ErrorCode::kOutOfRange);
  CHECK(gameStateFromJson(json::array()).error().code == ErrorCode::kBadRequest);
}

TEST_CASE("protocol codec: requestIdOf and the error envelope", "[protocol][codec]") {
  CHECK(requestIdOf(json{{"id", 5}}) == RequestId{5});
  CHECK_FALSE(requestIdOf(json{{"id", -5}}).has_value());
  CHECK_FALSE(requestIdOf(json{{"id", "5"}}).has_value());
  CHECK_FALSE(requestIdOf(json{{"x", 5}}).has_value());
  CHECK_FALSE(requestIdOf(json::array()).has_value());
  CHECK(errorLine(std::nullopt, {ErrorCode::kLineTooLong, "too long"}) ==
        R"({"error":{"code":"line_too_long","message":"too long"},"id":null,"type":"error"})");
  // Errors that echo what the peer sent stay decodable however long that was.
  const json big = {{"type", "ping"}, {"id", 1}, {std::string(10000, 'k'), 1}};
  const Error unknown = fromJson(big).error();
  CHECK(unknown.code == ErrorCode::kBadRequest);
  CHECK(unknown.message.size() < 200);
  CHECK(decodeLine(errorLine(1, unknown)).ok());
  CHECK(decodeLine(errorLine(1, {ErrorCode::kInternalError, std::string(10000, 'm')})).ok());
  CHECK(truncateUtf8("h\xc3\xa9llo", 5) == "h...");  // never cuts a character in two
  CHECK(truncateUtf8("short", 5) == "short");
  // Invalid UTF-8 from storage does not throw on the way out.
  json bad = {{"type", "error"}, {"text", std::string("\xff\xfe")}};
  CHECK_NOTHROW(dumpJson(bad));
}
