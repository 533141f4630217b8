// Shared by the tests that run a Server in process: TestServer, its options for a test (any free
// port, the minimal password-hash cost, a quick poll of scheduled matches), and the credentials
// with which an admin command creates the new agents it names (no agent is claimable, so the bots'
// password must come with the match).
#pragma once

#include <catch2/catch.hpp>

#include <chrono>
#include <string>
#include <thread>

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include "server-sim/server.h"
#include "server_test_support.h"

namespace server_test {

inline ghostball::server::ServerOptions testServerOptions(const std::string& db) {
  ghostball::server::ServerOptions o;
  o.db_path = db;
  o.port = 0;
  o.kdf = ghostball::server::KdfCost::minimal();
  o.db_poll = std::chrono::milliseconds(20);
  return o;
}

// Adds "credentials": every agent named (not by id) in args["agents"] gets `password`, unless
// the caller gave credentials itself.
inline void withBotPasswords(nlohmann::json& args, const std::string& password = "pw") {
  if (!args.is_object() || args.contains("credentials")) return;
  nlohmann::json creds = nlohmann::json::object();
  for (const auto& a : args.value("agents", nlohmann::json::array()))
    if (a.is_string()) creds[a.get<std::string>()] = password;
  args["credentials"] = creds;
}

// A Server in process on a fresh database (or `db`), started on a free port, with the admin
// calls the tests make.
struct TestServer {
  ghostball::server::Server server;
  explicit TestServer(const std::string& tag, std::string db = {})
      : server(testServerOptions(db.empty() ? tempDb(tag) : std::move(db))) {
    spdlog::set_level(spdlog::level::err);
    auto e = server.start();
    REQUIRE_FALSE(e.has_value());
  }
  std::uint16_t port() const { return server.port(); }
  // The agents named in `args` that do not exist yet are created with the bots' password "pw".
  std::int64_t match(nlohmann::json args) {
    withBotPasswords(args);
    auto r = server.admin("create_match", args);
    REQUIRE(r.ok());
    return r.value()["match_id"].get<std::int64_t>();
  }
  nlohmann::json status(std::int64_t match_id) {
    auto r = server.admin("match_status", nlohmann::json{{"match_id", match_id}});
    REQUIRE(r.ok());
    return r.value();
  }
  bool waitFinished(std::int64_t match_id, std::chrono::seconds limit = 60s) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < until) {
      if (status(match_id)["status"] == "finished") return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }
};

}  // namespace server_test
