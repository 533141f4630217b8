// FastFiz's client stack against api.pl: xmlrpc-c's clientSimple over its curl transport, called
// with the reference client's format strings ("ssss", "is", "iisidddddddiiid"), as client.cpp
// and Agent.cpp do. Nothing of Ghostball's on the client side.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>
#include <xmlrpc-c/base.hpp>
#include <xmlrpc-c/client_simple.hpp>

#include "process_support.h"
#include "xmlrpc_test_support.h"

using namespace xmlrpc_test;

namespace {

// clientSimple::call with a format string, as FastFiz's client makes it; a fresh value each
// time (an xmlrpc_c::value cannot be assigned twice).
template <class... Args>
xmlrpc_c::value rpc(xmlrpc_c::clientSimple& c, const std::string& url, const char* method,
                    const char* format, Args... args) {
  xmlrpc_c::value v;
  c.call(url, method, format, &v, args...);
  return v;
}

}  // namespace

TEST_CASE("xmlrpc: xmlrpc-c's own client (FastFiz's stack) registers, polls and submits",
          "[xmlrpc][fastfiz]") {
  const auto dir = tempDir("fastfiz");
  const std::string db = (dir / "games.db").string();
  Child server(
      {GHOSTBALL_SERVER_EXE, "serve", "--db", db, "--port", "0", "--http-port", "0",
       "--http-port-file", (dir / "http-port").string(), "--fast-kdf", "--log-level", "warn"},
      (dir / "server.out").string(), (dir / "server.err").string());
  const int http_port = readPortFile((dir / "http-port").string());
  REQUIRE(http_port > 0);
  const std::string url = "http://127.0.0.1:" + std::to_string(http_port) + "/api.pl";
  xmlrpc_c::clientSimple client;

  const auto r1 = rpc(client, url, "register_agent", "ssss", "ff1", "", "secret1", "");
  REQUIRE(r1.type() == xmlrpc_c::value::TYPE_INT);
  const int a1 = xmlrpc_c::value_int(r1);
  const auto r2 = rpc(client, url, "register_agent", "ssss", "ff2", "", "secret2", "");
  REQUIRE(r2.type() == xmlrpc_c::value::TYPE_INT);
  const int a2 = xmlrpc_c::value_int(r2);

  const std::string cmd = std::string(GHOSTBALL_SERVER_EXE) + " create-match --db '" + db +
                          "' --games 1 --clock 60 ff1 ff2 > /dev/null";
  REQUIRE(ghostball::process::capture(cmd).status == 0);
  std::map<std::string, xmlrpc_c::value> shot;
  for (int i = 0; i < 500; ++i) {
    const auto g = rpc(client, url, "get_shot", "is", a1, "secret1");
    REQUIRE(g.type() == xmlrpc_c::value::TYPE_STRUCT);
    shot = xmlrpc_c::value_struct(g);
    if (xmlrpc_c::value_boolean(shot.at("shot_available"))) break;
    std::this_thread::sleep_for(20ms);
  }
  REQUIRE(xmlrpc_c::value_boolean(shot.at("shot_available")));
  const int game = xmlrpc_c::value_int(shot.at("gameid"));
  const int state = xmlrpc_c::value_int(shot.at("stateid"));
  CHECK(std::string(xmlrpc_c::value_string(shot.at("state_info"))).rfind("1 4 ", 0) == 0);

  // A string where Agent.cpp expects a boolean (FastFiz's client logs the mismatch).
  const auto bad = rpc(client, url, "submit_shot", "iisidddddddiiid", game, a1, "wrong", state, 0.0,
                       0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 16, 6, 4, 0.5);
  REQUIRE(bad.type() == xmlrpc_c::value::TYPE_STRING);
  CHECK(std::string(xmlrpc_c::value_string(bad)) == "Bad password");
  // DEC_CONCEDE: accepted, and the game is ff2's win.
  const auto ok = rpc(client, url, "submit_shot", "iisidddddddiiid", game, a1, "secret1", state,
                      0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 16, 6, 4, 0.5);
  REQUIRE(ok.type() == xmlrpc_c::value::TYPE_BOOLEAN);
  CHECK(xmlrpc_c::value_boolean(ok));
  const auto g2 = rpc(client, url, "get_shot", "is", a2, "secret2");
  REQUIRE(g2.type() == xmlrpc_c::value::TYPE_STRUCT);
  const std::map<std::string, xmlrpc_c::value> after = xmlrpc_c::value_struct(g2);
  CHECK_FALSE(xmlrpc_c::value_boolean(after.at("shot_available")));  // the one game is over
  // A fault reaches the client as an exception (client.cpp catches and logs it).
  CHECK_THROWS(rpc(client, url, "get_shot", "s", "no id"));
}

// Issue 15: the clock runs from the moment a state is ready, so a legacy client that polls
// get_shot every P seconds while idle (FastFiz's loop-wait mode, P = 5 s) pays, per turn, the
// time from readiness to its next poll: up to P. Measured here on a real server with two such
// clients (P = GHOSTBALL_LEGACY_POLL_S, default 0.5 s to keep the test short): per accepted shot
// the server's charge minus the client's own thinking time (its timeSpent argument).
TEST_CASE("xmlrpc: a legacy client polling every P seconds pays at most P per turn",
          "[xmlrpc][fastfiz][clock]") {
  const char* env = std::getenv("GHOSTBALL_LEGACY_POLL_S");
  const double poll_s = env != nullptr ? std::atof(env) : 0.5;
  REQUIRE(poll_s > 0.0);
  const auto dir = tempDir("fastfiz-poll");
  const std::string db = (dir / "games.db").string();
  Child server(
      {GHOSTBALL_SERVER_EXE, "serve", "--db", db, "--port", "0", "--http-port", "0",
       "--http-port-file", (dir / "http-port").string(), "--fast-kdf", "--log-level", "warn"},
      (dir / "server.out").string(), (dir / "server.err").string());
  const int http_port = readPortFile((dir / "http-port").string());
  REQUIRE(http_port > 0);
  const std::string url = "http://127.0.0.1:" + std::to_string(http_port) + "/api.pl";
  xmlrpc_c::clientSimple client;
  const std::string names[2] = {"lp1", "lp2"}, passwords[2] = {"pw1", "pw2"};
  int ids[2] = {0, 0};
  for (int k = 0; k < 2; ++k)
    ids[k] = xmlrpc_c::value_int(
        rpc(client, url, "register_agent", "ssss", names[k].c_str(), "", passwords[k].c_str(), ""));
  const std::string cmd = std::string(GHOSTBALL_SERVER_EXE) + " create-match --db '" + db +
                          "' --games 1 --clock 600 lp1 lp2 > /dev/null";
  REQUIRE(ghostball::process::capture(cmd).status == 0);

  // Both clients in loop-wait, interleaved on this thread: after a submission a client polls
  // again at once; an empty answer puts it to sleep for P. Client 2 starts half a period later.
  using SteadyClock = std::chrono::steady_clock;
  SteadyClock::time_point next_poll[2] = {
      SteadyClock::now(), SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                                   std::chrono::duration<double>(poll_s / 2))};
  int accepted = 0;
  double phi = 271.0;
  for (int polls = 0; polls < 400 && accepted < 6; ++polls) {
    const int k = next_poll[0] <= next_poll[1] ? 0 : 1;
    std::this_thread::sleep_until(next_poll[k]);
    const auto g = rpc(client, url, "get_shot", "is", ids[k], passwords[k].c_str());
    REQUIRE(g.type() == xmlrpc_c::value::TYPE_STRUCT);
    const std::map<std::string, xmlrpc_c::value> shot = xmlrpc_c::value_struct(g);
    if (!xmlrpc_c::value_boolean(shot.at("shot_available"))) {
      next_poll[k] = SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                              std::chrono::duration<double>(poll_s));
      continue;
    }
    const auto got = SteadyClock::now();
    const int game = xmlrpc_c::value_int(shot.at("gameid"));
    const int state = xmlrpc_c::value_int(shot.at("stateid"));
    // The turn type is the state's second token (§12); after a foul on the break the incoming
    // player decides (keep shooting) instead of shooting.
    std::istringstream info{std::string(xmlrpc_c::value_string(shot.at("state_info")))};
    int game_type = 0, turn_type = 0;
    info >> game_type >> turn_type;
    const int decision = turn_type == 6 || turn_type == 7 ? 1 : 0;
    // A soft shot, the cue placed behind the head string (used only when the cue is in hand);
    // false (impossible) is answered at once with another angle and placement, as reComputeShot
    // would.
    bool ok = false;
    for (int tries = 0; tries < 10 && !ok; ++tries) {
      phi = std::fmod(phi + 37.0, 360.0);
      const double cue_x = 0.15 + 0.09 * tries, cue_y = 1.75 + 0.05 * (tries % 4);
      const double think = std::chrono::duration<double>(SteadyClock::now() - got).count();
      const auto r =
          rpc(client, url, "submit_shot", "iisidddddddiiid", game, ids[k], passwords[k].c_str(),
              state, 0.0, 0.0, 15.0, phi, 2.0, cue_x, cue_y, 16, 6, decision, think);
      const std::string answer =
          r.type() == xmlrpc_c::value::TYPE_STRING ? std::string(xmlrpc_c::value_string(r)) : "";
      INFO("submit_shot on turn type " << turn_type << " answered " << answer);
      REQUIRE(r.type() == xmlrpc_c::value::TYPE_BOOLEAN);
      ok = xmlrpc_c::value_boolean(r);
    }
    if (ok) ++accepted;
    next_poll[k] = SteadyClock::now();  // loop on at once
  }
  REQUIRE(accepted >= 4);

  // The records: charged (time_spent) minus thought (time_spent_client), per accepted shot.
  const auto out =
      test_support::capture(std::string(GHOSTBALL_SERVER_EXE) + " export-game --db '" + db + "' 1");
  REQUIRE(out.status == 0);
  const auto exported = nlohmann::json::parse(out.output);
  double worst = 0.0, sum = 0.0;
  int n = 0;
  for (const auto& s : exported["shots"]) {
    if (s["result"] != "ok" && s["result"] != "ok_lost_turn") continue;
    const double paid = s["time_spent"].get<double>() - s["time_spent_client"].get<double>();
    worst = std::max(worst, paid);
    sum += paid;
    ++n;
  }
  REQUIRE(n >= 4);
  WARN("legacy poll every " << poll_s << " s: " << n << " turns, paid for polling " << sum / n
                            << " s per turn on average, " << worst << " s at most");
  CHECK(worst <= poll_s + 0.25);  // one poll period, plus the round trips
}
