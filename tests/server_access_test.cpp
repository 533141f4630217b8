// Issue 15, closed admin and identity, as a hostile client would try them against a real server
// over loopback: admin after a bare hello, with a wrong token, with admin disabled; the token file
// `serve` keeps; claiming an agent an operator scheduled before it registered (also an old
// file's password-less agent); FastFiz's (name, config) identity in create-match; names with
// controls, escape sequences and bidi overrides on every path, and printing what old files hold.
// Each case failed against the server before the fix (anonymous admin answered; the first
// register_agent claimed a scheduled agent; "a\nb" was accepted as a name by create_match).
#include <sys/stat.h>

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "process_support.h"
#include "protocol/admin_token.h"
#include "protocol/display_text.h"
#include "server-sim/db.h"
#include "server-sim/records.h"
#include "server-sim/server.h"
#include "server_options_support.h"
#include "server_test_support.h"

#include <spdlog/spdlog.h>

using namespace ghostball;
using namespace server_test;
using namespace test_support;
using nlohmann::json;

namespace {

server::ServerOptions serverOptions(const std::string& db, bool allow_admin = true) {
  server::ServerOptions o = testServerOptions(db);
  o.allow_admin = allow_admin;
  return o;
}

struct Started {
  server::Server server;
  explicit Started(server::ServerOptions o) : server(std::move(o)) {
    spdlog::set_level(spdlog::level::err);
    REQUIRE_FALSE(server.start().has_value());
  }
};

Result<HelloResult> helloWith(SyncClient& c, const std::string& token) {
  Hello h;
  h.client = "server_access_test";
  h.admin_token = token;
  return await<HelloResult>([&](auto cb) { c.conn->hello(h, cb); });
}

Result<RegisterAgentResult> registerAs(SyncClient& c, const std::string& name,
                                       const std::string& password,
                                       const std::string& config = "") {
  RegisterAgent r;
  r.name = name;
  r.password = password;
  r.config = config;
  return await<RegisterAgentResult>([&](auto cb) { c.conn->registerAgent(r, cb); });
}

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

}  // namespace

TEST_CASE("admin: a bare hello is forbidden, a wrong token fails the hello, the token opens admin",
          "[server][hostile][admin]") {
  Started s(serverOptions(tempDb("admin-access")));
  IoThread io;
  const std::string token = s.server.adminToken();
  REQUIRE(token.size() == 64);  // 32 random bytes, drawn at start

  SyncClient anonymous(io, s.server.port());
  REQUIRE(anonymous.hello());
  for (const char* command : {"list_agents", "results", "create_match", "create_tournament"}) {
    auto r = anonymous.admin(command, json{{"agents", {"victim", "attacker"}}, {"games", 100000}});
    INFO(command);
    REQUIRE_FALSE(r);
    CHECK(r.error().code == ErrorCode::kForbidden);
  }
  CHECK(s.server.admin("list_agents", json::object()).value().empty());  // nothing was created

  SyncClient guesser(io, s.server.port());
  std::string wrong = token;
  wrong[0] = wrong[0] == 'a' ? 'b' : 'a';
  auto refused = helloWith(guesser, wrong);
  REQUIRE_FALSE(refused);
  CHECK(refused.error().code == ErrorCode::kForbidden);
  auto after = guesser.admin("list_agents", json::object());  // no session, still no admin
  REQUIRE_FALSE(after);
  CHECK(after.error().code == ErrorCode::kHelloRequired);

  SyncClient operator_(io, s.server.port());
  REQUIRE(helloWith(operator_, token));
  auto listed = operator_.admin("list_agents", json::object());
  REQUIRE(listed);
  CHECK(listed->result.is_array());
}

TEST_CASE("admin: with admin disabled even the right token is refused",
          "[server][hostile][admin]") {
  Started s(serverOptions(tempDb("admin-off"), /*allow_admin=*/false));
  IoThread io;
  SyncClient c(io, s.server.port());
  auto r = helloWith(c, s.server.adminToken());
  REQUIRE_FALSE(r);
  CHECK(r.error().code == ErrorCode::kForbidden);
  SyncClient plain(io, s.server.port());
  REQUIRE(plain.hello());
  auto a = plain.admin("results", json::object());
  REQUIRE_FALSE(a);
  CHECK(a.error().code == ErrorCode::kForbidden);
}

TEST_CASE("admin token file: serve creates it 0600, keeps it, and refuses one others can read",
          "[server][hostile][admin]") {
  const std::string db = tempDb("token-file");
  const std::string token_file = protocol::adminTokenPath(db);
  std::filesystem::remove(token_file);
  const auto serveOnce = [&] {
    const auto port = freePort();
    REQUIRE(port != 0);
    const std::string pid_file = db + ".pid";
    // Start, wait for the port to answer, stop with SIGTERM: the token file is written before
    // the server listens.
    const std::string cmd =
        std::string(GHOSTBALL_SERVER_EXE) + " serve --fast-kdf --db " + shellQuote(db) +
        " --port " + std::to_string(port) + " --log-level off & echo $! > " + shellQuote(pid_file) +
        "; for i in $(seq 100); do (exec 3<>/dev/tcp/127.0.0.1/" + std::to_string(port) +
        ") 2>/dev/null && break; sleep 0.05; done; kill $(cat " + shellQuote(pid_file) + "); wait";
    return run("bash -c " + shellQuote(cmd));
  };
  const Run first = serveOnce();
  INFO(first.output);
  REQUIRE(std::filesystem::exists(token_file));
  struct stat st {};
  REQUIRE(::stat(token_file.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0600);
  const std::string token = protocol::readAdminToken(token_file);
  CHECK(token.size() == 64);
  serveOnce();
  CHECK(protocol::readAdminToken(token_file) == token);  // kept across restarts

  ::chmod(token_file.c_str(), 0644);
  const Run refused = run(std::string(GHOSTBALL_SERVER_EXE) + " serve --fast-kdf --db " +
                          shellQuote(db) + " --port 0 --log-level off");
  CHECK(refused.status == 1);
  CHECK_THAT(refused.output, Catch::Matchers::Contains("readable by others"));
}

TEST_CASE("identity: an agent scheduled before it registered cannot be claimed",
          "[server][hostile][identity]") {
  const std::string db = tempDb("no-claim");
  Started s(serverOptions(db));
  IoThread io;
  auto created = s.server.admin("create_match", json{{"agents", {"victim1", "victim2"}}});
  REQUIRE(created.ok());
  const json issued = created.value()["new_agents"];
  REQUIRE(issued.size() == 2);
  for (const auto& a : issued) {
    CHECK(a["generated"] == true);
    CHECK(a["password"].get<std::string>().size() == 32);
  }
  // The first caller with any password used to become the agent.
  SyncClient attacker(io, s.server.port());
  REQUIRE(attacker.hello());
  auto hijack = registerAs(attacker, "victim1", "first-come");
  REQUIRE_FALSE(hijack);
  CHECK(hijack.error().code == ErrorCode::kBadPassword);
  // The owner, with the password the operator was shown, is the agent (after the failed
  // attempt's backoff, which answers overloaded: agents retry that).
  SyncClient owner(io, s.server.port());
  REQUIRE(owner.hello());
  auto ok = registerAs(owner, "victim1", issued[0]["password"].get<std::string>());
  for (int i = 0; i < 100 && !ok && ok.error().code == ErrorCode::kOverloaded; ++i) {
    std::this_thread::sleep_for(50ms);
    ok = registerAs(owner, "victim1", issued[0]["password"].get<std::string>());
  }
  REQUIRE(ok);
  CHECK(ok->agent_id == issued[0]["agent_id"].get<std::int64_t>());

  // An old file's password-less agent waits for the operator instead of the first caller.
  {
    server::Db raw(db);
    raw.prepare("UPDATE agents SET pwhash=NULL WHERE name='victim2'").run();
  }
  SyncClient second(io, s.server.port());
  REQUIRE(second.hello());
  auto claim = registerAs(second, "victim2", "mine-now");
  REQUIRE_FALSE(claim);
  CHECK(claim.error().code == ErrorCode::kBadPassword);
  ::setenv("GB_TEST_RESET_PW", "operator-set", 1);
  const Run reset = run(std::string(GHOSTBALL_SERVER_EXE) + " add-agent --db " + shellQuote(db) +
                        " victim2 --reset --password-env GB_TEST_RESET_PW");
  INFO(reset.output);
  REQUIRE(reset.status == 0);
  SyncClient third(io, s.server.port());
  REQUIRE(third.hello());
  CHECK(registerAs(third, "victim2", "operator-set"));
}

TEST_CASE("identity: create-match names FastFiz's (name, config) agents and ids",
          "[server][identity]") {
  const std::string db = tempDb("name-config");
  Started s(serverOptions(db));
  IoThread io;
  // FastFiz's client registers with its config file's name as the config.
  SyncClient ff(io, s.server.port());
  REQUIRE(ff.hello());
  auto legacy = registerAs(ff, "fz", "pw", "fastfiz.cfg");
  REQUIRE(legacy);
  SyncClient other(io, s.server.port());
  REQUIRE(other.hello());
  auto opponent = registerAs(other, "opponent", "pw");
  REQUIRE(opponent);

  auto by_name_config = s.server.admin(
      "create_match",
      json{{"agents", {"fz:fastfiz.cfg", "#" + std::to_string(opponent->agent_id)}}, {"games", 1}});
  REQUIRE(by_name_config.ok());
  CHECK(by_name_config.value()["new_agents"].empty());  // both existed: nothing created
  const auto playersOf = [&](std::int64_t match_id) {
    server::Db raw(db);
    auto q = raw.prepare("SELECT agent1, agent2 FROM matches WHERE id=?1");
    q.args(match_id);
    REQUIRE(q.step());
    return std::pair{q.integer(0), q.integer(1)};
  };
  CHECK(playersOf(by_name_config.value()["match_id"].get<std::int64_t>()) ==
        std::pair{legacy->agent_id, opponent->agent_id});

  auto missing_id = s.server.admin("create_match", json{{"agents", {"fz:fastfiz.cfg", 999}}});
  REQUIRE_FALSE(missing_id.ok());
  CHECK(missing_id.error().code == ErrorCode::kBadRequest);
  auto itself =
      s.server.admin("create_match", json{{"agents", {"fz:fastfiz.cfg", legacy->agent_id}}});
  REQUIRE_FALSE(itself.ok());

  // On the file, the same forms (the CLI prints the match id on stdout).
  const Run cli = capture(std::string(GHOSTBALL_SERVER_EXE) + " create-match --db " +
                          shellQuote(db) + " --games 1 fz:fastfiz.cfg opponent 2>/dev/null");
  REQUIRE(cli.status == 0);
  CHECK(playersOf(std::atoll(cli.output.c_str())) ==
        std::pair{legacy->agent_id, opponent->agent_id});
}

TEST_CASE("names: controls, escape sequences, bidi overrides and long names are refused",
          "[protocol][names]") {
  using protocol::displayTextProblem;
  CHECK_FALSE(displayTextProblem("greedy-2", "name"));
  CHECK_FALSE(displayTextProblem("Jürgen 台球", "name"));
  for (const std::string& bad :
       {std::string("a\nb"), std::string("\x1b[31mred"), std::string("del\x7f"),
        std::string("c1\xc2\x85"), std::string("rtl\xe2\x80\xae"), std::string("iso\xe2\x81\xa6"),
        std::string("mark\xe2\x80\x8f"), std::string("bad\xff"), std::string("\xc0\xaf"),
        std::string(65, 'x'), std::string()}) {
    INFO(protocol::escapeForDisplay(bad));
    CHECK(displayTextProblem(bad, "name"));
  }
  CHECK(protocol::escapeForDisplay("\x1b[31mred\nline\\") == "\\u{001B}[31mred\\u{000A}line\\\\");
  CHECK(protocol::escapeForDisplay("rtl\xe2\x80\xae") == "rtl\\u{202E}");
  CHECK(protocol::escapeForDisplay("bad\xff") == "bad\\xFF");
  CHECK(protocol::escapeForDisplay("Jürgen") == "Jürgen");
}

TEST_CASE("names: every path refuses a bad name, and printing escapes one from an old file",
          "[server][hostile][names]") {
  const std::string db = tempDb("names");
  Started s(serverOptions(db));
  IoThread io;
  const std::string forged = "x\nmatch 1: winner forged";
  // register_agent
  SyncClient c(io, s.server.port());
  REQUIRE(c.hello());
  auto reg = registerAs(c, "evil\xe2\x80\xae", "pw");
  REQUIRE_FALSE(reg);
  CHECK(reg.error().code == ErrorCode::kBadRequest);
  // admin create_match and create_tournament (agents and the tournament's name)
  for (const json& args :
       {json{{"agents", {forged, "b"}}}, json{{"agents", {std::string(60000, 'n'), "b"}}},
        json{{"agent1", "a"}, {"agent2", "b:\x1b[2J"}}}) {
    auto r = s.server.admin("create_match", args);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().code == ErrorCode::kBadRequest);
  }
  auto t = s.server.admin("create_tournament",
                          json{{"name", "cup\x1b]0;pwned\x07"}, {"agents", {"a", "b", "c"}}});
  REQUIRE_FALSE(t.ok());
  CHECK(t.error().code == ErrorCode::kBadRequest);
  auto t2 = s.server.admin("create_tournament", json{{"agents", {"a", "b", "c\x1b"}}});
  REQUIRE_FALSE(t2.ok());
  CHECK(s.server.admin("list_agents", json::object()).value().empty());  // nothing half-made
  // the CLI on the file
  const Run cli = run(std::string(GHOSTBALL_SERVER_EXE) + " create-match --db " + shellQuote(db) +
                      " " + shellQuote(forged) + " b");
  CHECK(cli.status != 0);
  CHECK_THAT(cli.output, Catch::Matchers::Contains("control or bidirectional character U+000A"));

  // A name an older build let in is printed escaped: no line of its own, no ESC byte.
  {
    server::Db raw(db);
    raw.prepare("INSERT INTO agents(name, config, pwhash, created_at) VALUES(?1, '', 'x', 0)")
        .args(std::string("\x1b[31mred\nmatch 9: forged"))
        .run();
    raw.prepare("INSERT INTO agents(name, config, pwhash, created_at) VALUES('plain', '', 'x', 0)")
        .run();
  }
  REQUIRE(s.server.admin("create_match", json{{"agents", {"#1", "#2"}}, {"games", 1}}).ok());
  const Run results =
      capture(std::string(GHOSTBALL_SERVER_EXE) + " results --db " + shellQuote(db) + " 2>&1");
  REQUIRE(results.status == 0);
  CHECK(results.output.find('\x1b') == std::string::npos);
  CHECK(results.output.find("\nmatch 9: forged") == std::string::npos);
  CHECK_THAT(results.output, Catch::Matchers::Contains("\\u{001B}[31mred\\u{000A}match 9: forged"));
}
