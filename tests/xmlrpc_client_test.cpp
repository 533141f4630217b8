// ghostball-agent --xmlrpc against a scripted FastFiz-style server (the HTTP listener of
// server-sim/http with a handler written on xmlrpc-c): the reference client's behaviour on
// faults, on answers of the wrong type, on shots the server keeps refusing (the same shot
// resubmitted 10 times, then a concession; a refused concession ends the agent), and ./STOP.
#include <catch2/catch.hpp>

#include <map>
#include <mutex>

#include <xmlrpc-c/base.hpp>
#include <xmlrpc-c/xml.hpp>

#include "physics/rng.h"
#include "rules/game.h"
#include "rules/game_codec.h"
#include "server-sim/http/http_server.h"
#include "xmlrpc_test_support.h"

using namespace xmlrpc_test;
namespace http = ghostball::server::http;

namespace {

struct ScriptedServer {
  std::mutex mu;
  int get_shots = 0;
  bool offer_shot = true;
  std::vector<xmlrpc_c::paramList> submits;
  std::string state_info;
  http::HttpServer web{http::HttpOptions{}};

  ScriptedServer() {
    ghostball::physics::Rng rng(4);
    state_info = ghostball::rules::formatGameStateServer(
        ghostball::rules::rackedState(ghostball::rules::GameType::kEightBall, rng));
    web.route("/api.pl", [this](const http::Request& req) {
      std::string method;
      xmlrpc_c::paramList params;
      xmlrpc_c::xml::parseCall(req.body, &method, &params);
      std::string raw;
      xmlrpc_c::rpcOutcome out = answer(method, params, raw);
      http::Response r;
      r.content_type = "text/xml";
      if (!raw.empty())
        r.body = raw;
      else
        xmlrpc_c::xml::generateResponse(out, &r.body);
      return r;
    });
    REQUIRE(!web.start());
  }

  // `raw`, when set, is sent instead of the outcome.
  xmlrpc_c::rpcOutcome answer(const std::string& method, const xmlrpc_c::paramList& p,
                              std::string& raw) {
    std::lock_guard<std::mutex> lock(mu);
    if (method == "register_agent") return xmlrpc_c::rpcOutcome(xmlrpc_c::value_int(7));
    if (method == "get_shot") {
      ++get_shots;
      // First a fault, then a string where a struct belongs: the client must carry on.
      if (get_shots == 1) return xmlrpc_c::rpcOutcome(xmlrpc_c::fault("database is down"));
      if (get_shots == 2) return xmlrpc_c::rpcOutcome(xmlrpc_c::value_string("surprise"));
      // Then a malformed i8, on which Debian's xmlrpc-c crashes unless the client's guard
      // refuses the body first (protocol/xmlrpc/xmlrpc_guard.h).
      if (get_shots == 3) {
        raw =
            "<?xml version=\"1.0\"?><methodResponse><params><param><value><i8>x</i8></value>"
            "</param></params></methodResponse>";
        return xmlrpc_c::rpcOutcome(xmlrpc_c::value_int(0));
      }
      std::map<std::string, xmlrpc_c::value> s;
      s["shot_available"] = xmlrpc_c::value_boolean(offer_shot);
      if (offer_shot) {
        s["gameid"] = xmlrpc_c::value_int(3);
        s["stateid"] = xmlrpc_c::value_int(11);
        s["state_info"] = xmlrpc_c::value_string(state_info);
        s["noise_info"] = xmlrpc_c::value_string("1 ");
      }
      return xmlrpc_c::rpcOutcome(xmlrpc_c::value_struct(s));
    }
    if (method == "submit_shot") {
      submits.push_back(p);
      return xmlrpc_c::rpcOutcome(xmlrpc_c::value_boolean(false));  // never possible
    }
    return xmlrpc_c::rpcOutcome(xmlrpc_c::fault("no such method"));
  }
};

std::vector<std::string> agentArgs(int port) {
  return {GHOSTBALL_AGENT_EXE,
          "--xmlrpc",
          "http://127.0.0.1:" + std::to_string(port) + "/api.pl",
          "--xmlrpc-idle-ms",
          "20",
          "--name",
          "fz",
          "--password",
          "pw",
          "--player",
          "greedy"};
}

}  // namespace

TEST_CASE(
    "xmlrpc client: faults are survived, a refused shot is resubmitted 10 times, then "
    "conceded, a refused concession ends the agent",
    "[xmlrpc][client]") {
  ScriptedServer server;
  const auto d = tempDir("client");
  Child agent(agentArgs(server.web.port()), (d / "out").string(), (d / "err").string(), d.string());
  REQUIRE(agent.waitExit(60s));
  INFO(slurp((d / "err").string()));
  CHECK(WIFEXITED(agent.status()));
  CHECK(WEXITSTATUS(agent.status()) == 3);
  std::lock_guard<std::mutex> lock(server.mu);
  CHECK(server.get_shots == 4);  // the fault, the wrong type, the bad i8, then the state
  // AIBase: the shot, 10 resubmissions of the same shot, then DEC_CONCEDE (4).
  REQUIRE(server.submits.size() == 12);
  const auto& first = server.submits.front();
  CHECK(xmlrpc_c::value_int(first[0]) == 3);  // gameid
  CHECK(xmlrpc_c::value_int(first[1]) == 7);  // agentid
  CHECK(std::string(xmlrpc_c::value_string(first[2])) == "pw");
  CHECK(xmlrpc_c::value_int(first[3]) == 11);     // stateid
  CHECK(xmlrpc_c::value_double(first[8]) > 0.0);  // a real break, v > 0
  for (std::size_t i = 0; i < 11; ++i) {
    INFO("submission " << i);
    const auto& s = server.submits[i];
    CHECK(xmlrpc_c::value_int(s[13]) != 4);
    for (unsigned k = 4; k <= 10; ++k)
      CHECK(xmlrpc_c::value_double(s[k]) == xmlrpc_c::value_double(first[k]));
    CHECK(xmlrpc_c::value_int(s[11]) == xmlrpc_c::value_int(first[11]));
    CHECK(xmlrpc_c::value_int(s[12]) == xmlrpc_c::value_int(first[12]));
  }
  CHECK(xmlrpc_c::value_int(server.submits.back()[13]) == 4);
  CHECK(slurp((d / "out").string()).find("event=fatal") != std::string::npos);
}

TEST_CASE("xmlrpc client: a file ./STOP ends the polling loop", "[xmlrpc][client]") {
  ScriptedServer server;
  server.offer_shot = false;
  const auto d = tempDir("stop");
  Child agent(agentArgs(server.web.port()), (d / "out").string(), (d / "err").string(), d.string());
  // Polling: wait until it has asked a few times, then drop the file.
  for (int i = 0; i < 500; ++i) {
    {
      std::lock_guard<std::mutex> lock(server.mu);
      if (server.get_shots >= 4) break;
    }
    std::this_thread::sleep_for(10ms);
  }
  CHECK(!agent.waitExit(200ms));  // still polling
  std::ofstream(d / "STOP") << "\n";
  REQUIRE(agent.waitExit(5s));
  CHECK(WIFEXITED(agent.status()));
  CHECK(WEXITSTATUS(agent.status()) == 0);
  std::lock_guard<std::mutex> lock(server.mu);
  CHECK(server.submits.empty());
}
