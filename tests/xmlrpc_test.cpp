// FastFiz's XML-RPC API (spec §14) end to end on loopback: a real ghostball-server process with
// its HTTP port, requests written by hand as a FastFiz client puts them on the wire, responses
// compared as text; malformed bodies; and ghostball-agent --xmlrpc playing a whole match
// against a JSON agent through a proxy that records the exchange, whose every call and answer is
// then checked against §14's signatures with xmlrpc-c's own parser.
#include <catch2/catch.hpp>

#include <cctype>
#include <cmath>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <xmlrpc-c/base.hpp>
#include <xmlrpc-c/xml.hpp>

#include "physics/constants.h"
#include "rules/game_codec.h"
#include "server-sim/db.h"
#include "xmlrpc_test_support.h"

using namespace xmlrpc_test;

namespace {

// An XML-RPC parameter as FastFiz's client (xmlrpc-c, "iisid..." format strings) writes it.
std::string str(const std::string& s) {
  return "<param><value><string>" + s + "</string></value></param>";
}
std::string i4(long v) {
  return "<param><value><i4>" + std::to_string(v) + "</i4></value></param>";
}
std::string dbl(double v) {
  std::ostringstream os;
  os << v;
  return "<param><value><double>" + os.str() + "</double></value></param>";
}
std::string call(const std::string& method, const std::string& params) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\r\n<methodCall>\r\n<methodName>" + method +
         "</methodName>\r\n<params>\r\n" + params + "\r\n</params>\r\n</methodCall>\r\n";
}
// The response without the whitespace between tags (XML-RPC gives it no meaning).
std::string compact(const std::string& xml) {
  std::string s = std::regex_replace(xml, std::regex(">\\s+<"), "><");
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  const auto start = s.find("<methodResponse>");
  return start == std::string::npos ? s : s.substr(start);
}
std::string value(const std::string& inner) {
  return "<methodResponse><params><param><value>" + inner +
         "</value></param></params></methodResponse>";
}
bool isFault(const std::string& xml, int* code = nullptr) {
  std::smatch m;
  const std::string c = compact(xml);
  if (!std::regex_search(c, m,
                         std::regex("^<methodResponse><fault><value><struct>(<member><name>"
                                    "faultCode</name><value><(?:i4|int)>(-?\\d+)</(?:i4|int)>"
                                    "</value></member>)<member><name>faultString</name><value>"
                                    "<string>[^<]*</string></value></member></struct></value>"
                                    "</fault></methodResponse>\\s*$")))
    return false;
  if (code) *code = std::stoi(m[2]);
  return true;
}

// submit_shot's fifteen parameters in FastFiz's order, "iisidddddddiiid".
std::string submitParams(long game, long agent, const std::string& pw, long state, double a,
                         double b, double theta, double phi, double v, double cue_x, double cue_y,
                         long ball, long pocket, long decision, double time_spent) {
  return i4(game) + i4(agent) + str(pw) + i4(state) + dbl(a) + dbl(b) + dbl(theta) + dbl(phi) +
         dbl(v) + dbl(cue_x) + dbl(cue_y) + i4(ball) + i4(pocket) + i4(decision) + dbl(time_spent);
}

struct ServerProcess {
  std::filesystem::path dir;
  std::string db;
  std::unique_ptr<Child> child;
  int port = 0;
  int http_port = 0;

  explicit ServerProcess(const std::string& tag)
      : dir(tempDir(tag)), db((dir / "games.db").string()) {
    child = std::make_unique<Child>(
        std::vector<std::string>{GHOSTBALL_SERVER_EXE, "serve", "--db", db, "--port", "0",
                                 "--port-file", (dir / "port").string(), "--http-port", "0",
                                 "--http-port-file", (dir / "http-port").string(), "--fast-kdf",
                                 "--log-level", "warn"},
        (dir / "server.out").string(), (dir / "server.err").string());
    port = readPortFile((dir / "port").string());
    http_port = readPortFile((dir / "http-port").string());
  }
  int admin(const std::vector<std::string>& args) const {
    std::string cmd = GHOSTBALL_SERVER_EXE;
    for (const auto& a : args) cmd += " '" + a + "'";
    return ghostball::process::capture(cmd + " > /dev/null").status;
  }
  std::string matchStatus() const {
    ghostball::server::Db d(db);
    auto s = d.prepare("SELECT status FROM matches WHERE id=1");
    return s.step() ? s.text(0) : std::string();
  }
};

// With config "", as create-match's agents have: FastFiz identifies an agent by (name, config).
long registerAgent(HttpClient& c, const std::string& name, const std::string& pw) {
  const auto r = c.post(call("register_agent", str(name) + str("") + str(pw) + str("")));
  std::smatch m;
  const std::string body = compact(r.body());
  if (!std::regex_match(body, m,
                        std::regex("<methodResponse><params><param><value><i4>(\\d+)</i4>"
                                   "</value></param></params></methodResponse>\\s*")))
    return -1;
  return std::stol(m[1]);
}

}  // namespace

TEST_CASE("xmlrpc: api.pl answers FastFiz's calls with §14's types and strings", "[xmlrpc][wire]") {
  ServerProcess server("wire");
  REQUIRE(server.http_port > 0);
  HttpClient c(server.http_port);

  // register_agent(name, config, password, owner) → int; the same (name, config) with another
  // password → "Bad password"; the same name with another config is another agent.
  const long a1 = registerAgent(c, "fz1", "pw1");
  REQUIRE(a1 > 0);
  CHECK(registerAgent(c, "fz1", "pw1") == a1);
  auto r = c.post(call("register_agent", str("fz1") + str("") + str("nope") + str("")));
  CHECK(r.result_int() == 200);
  CHECK(r[bhttp::field::content_type] == "text/xml");
  CHECK(compact(r.body()) == value("<string>Bad password</string>"));
  r = c.post(call("register_agent", str("fz1") + str("other.conf") + str("pw") + i4(7)));
  CHECK(compact(r.body()).find("<i4>") != std::string::npos);  // owner as int, as documented
  const long a2 = registerAgent(c, "fz2", "pw2");
  REQUIRE(a2 > 0);
  REQUIRE(a2 != a1);

  // get_shot(agentid, password) → {shot_available: false} with nothing to do.
  r = c.post(call("get_shot", i4(a1) + str("pw1")));
  CHECK(compact(r.body()) ==
        value("<struct><member><name>shot_available</name><value><boolean>0</boolean></value>"
              "</member></struct>"));
  // fz1 failed a login above: for 100 ms its logins are refused without a check (a fault,
  // overloaded); after that a wrong password is checked and is "Bad password" again.
  std::this_thread::sleep_for(150ms);
  r = c.post(call("get_shot", i4(a1) + str("pw2")));
  CHECK(compact(r.body()) == value("<string>Bad password</string>"));
  r = c.post(call("get_shot", i4(999) + str("pw1")));
  CHECK(compact(r.body()) == value("<string>Bad password</string>"));

  // A match: fz1 breaks game 1. The running server picks it up from the file.
  REQUIRE(server.admin({"create-match", "--db", server.db, "--games", "2", "--clock", "60", "fz1",
                        "fz2"}) == 0);
  std::string shot;
  for (int i = 0; i < 500 && shot.find("<boolean>1</boolean>") == std::string::npos; ++i) {
    std::this_thread::sleep_for(20ms);
    shot = compact(c.post(call("get_shot", i4(a1) + str("pw1"))).body());
  }
  std::smatch m;
  auto memberOf = [&](const std::string& name, const std::string& type) {
    std::smatch mm;
    const bool found =
        std::regex_search(shot, mm,
                          std::regex("<member><name>" + name + "</name><value><" + type +
                                     ">([^<]*)</" + type + "></value></member>"));
    return found ? std::optional<std::string>(mm[1]) : std::nullopt;
  };
  INFO(shot);
  CHECK(memberOf("shot_available", "boolean") == std::optional<std::string>("1"));
  const auto gameid = memberOf("gameid", "i4");
  const auto stateid = memberOf("stateid", "i4");
  const auto state_info = memberOf("state_info", "string");
  const auto noise_info = memberOf("noise_info", "string");
  REQUIRE(gameid);
  REQUIRE(stateid);
  REQUIRE(state_info);
  REQUIRE(noise_info);
  CHECK(std::regex_search(shot, std::regex("^<methodResponse><params><param><value><struct>"
                                           "(<member>.*?</member>){5}</struct></value></param>"
                                           "</params></methodResponse>")));
  // The server encoding (§12): 8-ball, TT_BREAK, the clocks (60 s minus a moment), player A,
  // "16" and two spaces, 16 balls of radius 0.028575, then open=1 solids=0.
  std::istringstream tokens(*state_info);
  std::vector<std::string> t{std::istream_iterator<std::string>(tokens), {}};
  REQUIRE(t.size() == 5 + 1 + 16 * 5 + 2);
  CHECK(t[0] == "1");
  CHECK(t[1] == "4");
  CHECK(std::stod(t[2]) > 55.0);
  CHECK(std::stod(t[2]) <= 60.0);
  CHECK(t[3] == "60");
  CHECK(t[4] == "1");
  CHECK(state_info->find(" 16  0.028575 ") != std::string::npos);
  CHECK(t[6] == "0.028575");
  CHECK(t[86] == "1");
  CHECK(t[87] == "0");
  CHECK(*noise_info == "2 0.5 0.5 0.1 0.125 0.075");

  const long g = std::stol(*gameid), s = std::stol(*stateid);
  auto submit = [&](const std::string& params) {
    return compact(c.post(call("submit_shot", params)).body());
  };
  // The error strings, in FastFiz's order of checks (after fz1's backoff from its two failed
  // logins, 200 ms, has passed).
  std::this_thread::sleep_for(250ms);
  CHECK(submit(submitParams(g, a1, "bad", s, 0, 0, 0, 0, 4, 0.5, 1.9, 16, 6, 0, 1)) ==
        value("<string>Bad password</string>"));
  CHECK(submit(submitParams(g + 100, a1, "pw1", s, 0, 0, 0, 0, 4, 0.5, 1.9, 16, 6, 0, 1)) ==
        value("<string>No such shot!</string>"));
  CHECK(submit(submitParams(g, a1, "pw1", s + 1000, 0, 0, 0, 0, 4, 0.5, 1.9, 16, 6, 0, 1)) ==
        value("<string>No such shot!</string>"));
  CHECK(submit(submitParams(g, a2, "pw2", s, 0, 0, 0, 0, 4, 0.5, 1.9, 16, 6, 0, 1)) ==
        value("<string>No such shot!</string>"));  // not fz2's turn
  // The cue ball in front of the head string on the break (cue_y < 1.677): SR_BAD_PARAMS.
  CHECK(submit(submitParams(g, a1, "pw1", s, 0, 0, 0, 0, 4, 0.5, 0.5, 16, 6, 0, 1)) ==
        value("<string>Bad shot information received!</string>"));
  CHECK(submit(submitParams(g, a1, "pw1", s, 0, 0, 0, 0, 4, 0.5, 1.9, 17, 6, 0, 1)) ==
        value("<string>Bad shot information received!</string>"));
  // A cue tip 100 mm off centre is impossible whatever the noise: false, the state stays.
  CHECK(submit(submitParams(g, a1, "pw1", s, 100, 0, 5, 0, 4, 0.5, 1.9, 16, 6, 0, 1)) ==
        value("<boolean>0</boolean>"));
  // A concession (decision 4) is accepted: true; the game is over.
  CHECK(submit(submitParams(g, a1, "pw1", s, 0, 0, 0, 0, 0, 0, 0, 16, 6, 4, 1)) ==
        value("<boolean>1</boolean>"));
  CHECK(submit(submitParams(g, a1, "pw1", s, 0, 0, 0, 0, 0, 0, 0, 16, 6, 4, 1)) ==
        value("<string>Shot submitted for terminal state!</string>"));
  // Game 2 is fz2's break.
  shot = compact(c.post(call("get_shot", i4(a2) + str("pw2"))).body());
  CHECK(memberOf("shot_available", "boolean") == std::optional<std::string>("1"));
  CHECK(memberOf("gameid", "i4") != gameid);
}

TEST_CASE("xmlrpc: malformed calls get a fault and the server keeps serving", "[xmlrpc][bad]") {
  ServerProcess server("bad");
  REQUIRE(server.http_port > 0);
  HttpClient c(server.http_port);
  const long a = registerAgent(c, "m1", "pw");
  REQUIRE(a > 0);
  const std::string idle = value(
      "<struct><member><name>shot_available</name><value><boolean>0</boolean></value></member>"
      "</struct>");
  auto stillServing = [&] {
    return compact(c.post(call("get_shot", i4(a) + str("pw"))).body()) == idle;
  };
  std::string nested = "<value>";
  for (int i = 0; i < 5000; ++i) nested += "<array><data><value>";
  const std::string laughs =
      "<?xml version=\"1.0\"?><!DOCTYPE lolz [<!ENTITY lol \"lol\"><!ENTITY lol2 "
      "\"&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;\"><!ENTITY lol3 "
      "\"&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;\"><!ENTITY lol4 "
      "\"&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;\"><!ENTITY lol5 "
      "\"&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;\"><!ENTITY lol6 "
      "\"&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;\"><!ENTITY lol7 "
      "\"&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;\"><!ENTITY lol8 "
      "\"&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;\">]>"
      "<methodCall><methodName>get_shot</methodName><params><param><value><string>&lol8;"
      "</string></value></param></params></methodCall>";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"empty", ""},
      {"not XML", "hello, world"},
      {"truncated", call("get_shot", i4(a) + str("pw")).substr(0, 60)},
      {"not a call", "<?xml version=\"1.0\"?><methodResponse><params/></methodResponse>"},
      {"unknown method", call("shoot", i4(a))},
      {"introspection", call("system.listMethods", "")},
      {"multicall",
       call("system.multicall", "<param><value><array><data/></array></value></param>")},
      {"too few", call("get_shot", i4(a))},
      // Each of these crashed Debian 12's xmlrpc-c (1.33.14) inside its parser (fuzz_xmlrpc).
      {"bad i8", call("get_shot", "<param><value><i8>+</i8></value></param>" + str("pw"))},
      {"bad ex:i8", call("get_shot", "<param><value><ex:i8>x</ex:i8></value></param>" + str("pw"))},
      {"i8 by entity",
       "<?xml version=\"1.0\"?><!DOCTYPE methodCall [<!ENTITY e \"<i8>x</i8>\">]><methodCall>"
       "<methodName>get_shot</methodName><params><param><value>&e;</value></param></params>"
       "</methodCall>"},
      {"too many", call("get_shot", i4(a) + str("pw") + str("x"))},
      {"string for int", call("get_shot", str("1") + str("pw"))},
      {"int for string", call("register_agent", str("n") + str("c") + i4(5) + str(""))},
      {"double for int",
       call("submit_shot", submitParams(1, a, "pw", 1, 0, 0, 0, 0, 1, 0, 0, 16, 6, 0, 0)
                               .replace(0, i4(1).size(), dbl(1.5)))},
      {"submit short", call("submit_shot", i4(1) + i4(a) + str("pw") + i4(1))},
      {"bad int", call("get_shot", "<param><value><i4>12abc</i4></value></param>" + str("pw"))},
      {"int overflow",
       call("get_shot", "<param><value><i4>99999999999</i4></value></param>" + str("pw"))},
      {"bad double",
       call("submit_shot", i4(1) + i4(a) + str("pw") + i4(1) +
                               "<param><value><double>1.0.0</double></value></param>" + dbl(0) +
                               dbl(0) + dbl(0) + dbl(1) + dbl(0) + dbl(0) + i4(16) + i4(6) + i4(0) +
                               dbl(0))},
      {"deep nesting", call("get_shot", "<param>" + nested + "</param>")},
      {"entity expansion", laughs},
      {"empty name", call("register_agent", str("") + str("c") + str("pw") + str(""))},
      {"long name",
       call("register_agent", str(std::string(300, 'n')) + str("c") + str("pw") + str(""))},
      {"over 64 KiB", call("get_shot", i4(a) + str(std::string(70'000, 'p')))},
  };
  for (const auto& [what, body] : bad) {
    INFO(what);
    const auto start = std::chrono::steady_clock::now();
    const auto r = c.post(body);
    CHECK(r.result_int() == 200);
    int code = 0;
    CHECK(isFault(r.body(), &code));
    CHECK(code < 0);
    CHECK(std::chrono::steady_clock::now() - start < 5s);
    CHECK(stillServing());
  }
  // Doubles that parse but are not finite are bad shot information, as out-of-range values are.
  for (const char* d : {"nan", "inf", "1e999"}) {
    INFO(d);
    const auto r = c.post(call(
        "submit_shot", i4(1) + i4(a) + str("pw") + i4(1) + "<param><value><double>" +
                           std::string(d) + "</double></value></param>" + dbl(0) + dbl(0) + dbl(0) +
                           dbl(1) + dbl(0) + dbl(0) + i4(16) + i4(6) + i4(0) + dbl(0)));
    const std::string body = compact(r.body());
    CHECK((isFault(r.body()) || body == value("<string>Bad shot information received!</string>")));
    CHECK(stillServing());
  }
  // Over the listener's body cap: HTTP 413 before any XML is read; then a new connection serves.
  {
    HttpClient big(server.http_port);
    const auto r = big.post(call("get_shot", i4(a) + str(std::string(2u << 20, 'p'))));
    CHECK(r.result_int() == 413);
  }
  // api.pl takes POST only.
  CHECK(c.post("", "/api.pl", bhttp::verb::get).result_int() == 405);
  CHECK(stillServing());
}

TEST_CASE("xmlrpc: ghostball-agent --xmlrpc plays a full match against a JSON agent",
          "[xmlrpc][game]") {
  ServerProcess server("game");
  REQUIRE(server.port > 0);
  REQUIRE(server.http_port > 0);
  const int games = 2;
  // The agents are new: their passwords come with the match (from the environment).
  ::setenv("GB_TEST_PXR", "pxr", 1);
  ::setenv("GB_TEST_PJS", "pjs", 1);
  REQUIRE(server.admin({"create-match", "--db", server.db, "--games", std::to_string(games),
                        "--clock", "120", "--seed", "3", "xr", "js", "--credential",
                        "xr=GB_TEST_PXR", "--credential", "js=GB_TEST_PJS"}) == 0);
  RecordingProxy proxy(server.http_port);
  const std::string url = "http://127.0.0.1:" + std::to_string(proxy.port()) + "/api.pl";
  const auto d = server.dir;
  Child xr({GHOSTBALL_AGENT_EXE, "--xmlrpc", url, "--xmlrpc-idle-ms", "20", "--name", "xr",
            "--password", "pxr", "--player", "greedy", "--seed", "1"},
           (d / "xr.out").string(), (d / "xr.err").string(), d.string());
  Child js(
      {GHOSTBALL_AGENT_EXE, "--port", std::to_string(server.port), "--name", "js", "--password",
       "pjs", "--player", "greedy", "--seed", "2", "--quit-after", std::to_string(games)},
      (d / "js.out").string(), (d / "js.err").string());
  // The JSON agent leaves after both games have ended; the match is finished by then.
  REQUIRE(js.waitExit(180s));
  CHECK(WIFEXITED(js.status()));
  CHECK(WEXITSTATUS(js.status()) == 0);
  CHECK(server.matchStatus() == "finished");
  // The XML-RPC agent plays until told to stop (SIGTERM), and then exits cleanly.
  xr.terminate();
  CHECK(WIFEXITED(xr.status()));
  CHECK(WEXITSTATUS(xr.status()) == 0);
  INFO(slurp((d / "xr.err").string()));

  // Both games were played to an end by shots, not by clocks or crashes, and xr took part.
  ghostball::server::Db db(server.db);
  auto q = db.prepare(
      "SELECT COUNT(*), SUM(end_reason IN (1, 2)) FROM games WHERE match_id=1 AND "
      "status='finished'");
  REQUIRE(q.step());
  CHECK(q.integer(0) == games);
  CHECK(q.integer(1) == games);
  q.run();
  auto shots = db.prepare(
      "SELECT SUM(result NOT IN ('shot_impossible', 'bad_params')), SUM(result='shot_impossible') "
      "FROM shots s JOIN agents a ON a.id=s.agent_id WHERE a.name='xr'");
  REQUIRE(shots.step());
  const long accepted_in_db = shots.integer(0);
  const long impossible_in_db = shots.isNull(1) ? 0 : shots.integer(1);
  shots.run();
  CHECK(accepted_in_db > 0);

  // Every recorded call and answer against §14, read back by xmlrpc-c's parser.
  const auto log = proxy.exchanges();
  REQUIRE(!log.empty());
  std::map<std::string, int> calls;
  long trues = 0, falses = 0, agent_id = 0;
  std::set<std::string> state_members;
  for (const auto& x : log) {
    CHECK(x.target == "/api.pl");
    std::string method;
    xmlrpc_c::paramList params;
    REQUIRE_NOTHROW(xmlrpc_c::xml::parseCall(x.request, &method, &params));
    std::string types;
    for (unsigned i = 0; i < params.size(); ++i) {
      switch (params[i].type()) {
        case xmlrpc_c::value::TYPE_INT:
          types += 'i';
          break;
        case xmlrpc_c::value::TYPE_STRING:
          types += 's';
          break;
        case xmlrpc_c::value::TYPE_DOUBLE:
          types += 'd';
          break;
        default:
          types += '?';
      }
    }
    ++calls[method];
    xmlrpc_c::rpcOutcome outcome;
    REQUIRE_NOTHROW(xmlrpc_c::xml::parseResponse(x.response, &outcome));
    REQUIRE(outcome.succeeded());
    const xmlrpc_c::value result = outcome.getResult();
    if (method == "register_agent") {
      CHECK(types == "ssss");
      CHECK(std::string(xmlrpc_c::value_string(params[0])) == "xr");
      CHECK(std::string(xmlrpc_c::value_string(params[1])).empty());  // create-match's agent
      CHECK(std::string(xmlrpc_c::value_string(params[2])) == "pxr");
      REQUIRE(result.type() == xmlrpc_c::value::TYPE_INT);
      agent_id = xmlrpc_c::value_int(result);
    } else if (method == "get_shot") {
      CHECK(types == "is");
      CHECK(xmlrpc_c::value_int(params[0]) == agent_id);
      REQUIRE(result.type() == xmlrpc_c::value::TYPE_STRUCT);
      const std::map<std::string, xmlrpc_c::value> s = xmlrpc_c::value_struct(result);
      REQUIRE(s.count("shot_available"));
      REQUIRE(s.at("shot_available").type() == xmlrpc_c::value::TYPE_BOOLEAN);
      if (xmlrpc_c::value_boolean(s.at("shot_available"))) {
        CHECK(s.size() == 5);
        CHECK(s.at("gameid").type() == xmlrpc_c::value::TYPE_INT);
        CHECK(s.at("stateid").type() == xmlrpc_c::value::TYPE_INT);
        CHECK(s.at("state_info").type() == xmlrpc_c::value::TYPE_STRING);
        CHECK(s.at("noise_info").type() == xmlrpc_c::value::TYPE_STRING);
        for (const auto& [k, v] : s) state_members.insert(k);
      } else {
        CHECK(s.size() == 1);
      }
    } else if (method == "submit_shot") {
      CHECK(types == "iisidddddddiiid");
      CHECK(xmlrpc_c::value_int(params[1]) == agent_id);
      CHECK(std::string(xmlrpc_c::value_string(params[2])) == "pxr");
      const int ball = xmlrpc_c::value_int(params[11]);
      const int pocket = xmlrpc_c::value_int(params[12]);
      const int decision = xmlrpc_c::value_int(params[13]);
      CHECK((ball >= 0 && ball <= 16));
      CHECK((pocket >= 0 && pocket <= 6));
      CHECK((decision >= 0 && decision <= 5));
      REQUIRE(result.type() == xmlrpc_c::value::TYPE_BOOLEAN);
      (xmlrpc_c::value_boolean(result) ? trues : falses) += 1;
    } else {
      FAIL("unexpected method " << method);
    }
  }
  CHECK(calls["register_agent"] == 1);
  CHECK(calls["get_shot"] > calls["submit_shot"]);
  CHECK(state_members ==
        std::set<std::string>{"gameid", "noise_info", "shot_available", "state_info", "stateid"});
  // What the agent heard is what the server recorded.
  CHECK(trues == accepted_in_db);
  CHECK(falses == impossible_in_db);
}

// libcurl sends "Expect: 100-continue" with POST bodies over 1 KiB — a submit_shot is about
// 1.3 KiB — unless told not to (xmlrpc-c's curl transport, FastFiz's stack, suppresses it), and
// then waits up to 1 s for "100 Continue"; a listener that never answers adds that second to
// every submission, on the agent's clock.
TEST_CASE("xmlrpc: api.pl answers Expect: 100-continue before the body", "[xmlrpc][expect]") {
  ServerProcess server("expect");
  REQUIRE(server.http_port > 0);
  HttpClient c(server.http_port);
  const std::string body = call("get_shot", i4(1) + str("pw"));
  const std::string head =
      "POST /api.pl HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/xml\r\n"
      "Expect: 100-continue\r\nContent-Length: " +
      std::to_string(body.size()) + "\r\n\r\n";
  asio::write(c.socket, asio::buffer(head));
  timeval tv{2, 0};
  ::setsockopt(c.socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  std::string got(64, '\0');
  beast::error_code ec;
  const std::size_t n = c.socket.read_some(asio::buffer(got), ec);
  got.resize(ec ? 0 : n);
  CHECK(got.rfind("HTTP/1.1 100 Continue\r\n", 0) == 0);
}

// Issue 15: agents an operator scheduled before they registered used to be claimable by the
// first caller with any password, here through get_shot(id, anything) with sequential ids, also
// on a server with --no-admin. Now they are created with a password the operator was shown.
TEST_CASE("xmlrpc: scheduled agents cannot be claimed through get_shot(id, anything)",
          "[xmlrpc][hostile]") {
  ServerProcess server("hijack");
  REQUIRE(server.http_port > 0);
  REQUIRE(server.admin({"create-match", "--db", server.db, "--games", "1", "hj1", "hj2"}) == 0);
  HttpClient c(server.http_port);
  for (int id : {1, 2}) {
    INFO("agent " << id);
    const auto r = c.post(call("get_shot", i4(id) + str("anything")));
    CHECK(compact(r.body()) == value("<string>Bad password</string>"));
  }
  // Nor by registering under the scheduled name first (after hj1's backoff from the failed
  // login above has passed: inside it the login is refused as overloaded, unchecked).
  std::this_thread::sleep_for(150ms);
  const auto r = c.post(call("register_agent", str("hj1") + str("") + str("first") + str("")));
  CHECK(compact(r.body()) == value("<string>Bad password</string>"));
}

TEST_CASE("xmlrpc: api.pl hands out 9-ball states as FastFiz encodes them", "[xmlrpc][nine]") {
  ServerProcess server("nine");
  REQUIRE(server.http_port > 0);
  HttpClient c(server.http_port);
  const long a1 = registerAgent(c, "nz1", "pw1");
  REQUIRE(a1 > 0);
  REQUIRE(registerAgent(c, "nz2", "pw2") > 0);
  REQUIRE(server.admin({"create-match", "--db", server.db, "--game", "nine", "--games", "1",
                        "--clock", "60", "nz1", "nz2"}) == 0);
  std::string shot;
  for (int i = 0; i < 500 && shot.find("<boolean>1</boolean>") == std::string::npos; ++i) {
    std::this_thread::sleep_for(20ms);
    shot = compact(c.post(call("get_shot", i4(a1) + str("pw1"))).body());
  }
  INFO(shot);
  std::smatch m;
  REQUIRE(std::regex_search(
      shot, m, std::regex("<member><name>state_info</name><value><string>([^<]*)</string>")));
  const std::string state_info = m[1];
  // §12's server encoding with gametype 2 (§10.5): TT_BREAK, the clocks, player A, the rack's
  // ten balls in its vector order (§9: 0, 1, 2, 3, 4, 9, 5, 6, 7, 8), then the two foul
  // counters where 8-ball has open and solids.
  std::istringstream tokens(state_info);
  std::vector<std::string> t{std::istream_iterator<std::string>(tokens), {}};
  REQUIRE(t.size() == 5 + 1 + 10 * 5 + 2);
  CHECK(t[0] == "2");
  CHECK(t[1] == "4");
  CHECK(t[4] == "1");
  CHECK(t[5] == "10");
  CHECK(state_info.find(" 10  0.028575 ") != std::string::npos);
  const int ids[10] = {0, 1, 2, 3, 4, 9, 5, 6, 7, 8};
  for (int k = 0; k < 10; ++k) CHECK(t[6 + 5 * k + 2] == std::to_string(ids[k]));
  CHECK(t[56] == "0");
  CHECK(t[57] == "0");
  // FastFiz's parser (GameState::Factory, §12) reads it; the 9 sits in the diamond's middle.
  const auto parsed = ghostball::rules::parseGameState(state_info);
  REQUIRE(parsed.ok());
  CHECK(parsed.value().game_type == ghostball::rules::GameType::kNineBall);
  CHECK(parsed.value().turn_type == ghostball::rules::TurnType::kBreak);
  const auto* nine = parsed.value().table.find(9);
  const auto* one = parsed.value().table.find(1);
  REQUIRE(nine != nullptr);
  REQUIRE(one != nullptr);
  CHECK(std::abs(nine->pos.x - ghostball::physics::kTableWidth / 2.0) < 0.005);
  CHECK(nine->pos.y < one->pos.y - 0.09);  // two rows behind the 1 on the foot spot
}
