// FastFiz's client stack against api.pl: xmlrpc-c's clientSimple over its curl transport, called
// with the reference client's format strings ("ssss", "is", "iisidddddddiiid"), as client.cpp
// and Agent.cpp do. Nothing of Ghostball's on the client side.
#include <catch2/catch.hpp>

#include <map>

#include <xmlrpc-c/base.hpp>
#include <xmlrpc-c/client_simple.hpp>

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
  REQUIRE(std::system(cmd.c_str()) == 0);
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
