// Shared by the tests that run a Server in process: its options for a test (any free port, the
// minimal password-hash cost, a quick poll of scheduled matches), and the credentials with which
// an admin command creates the new agents it names (no agent is claimable, so the bots'
// password must come with the match).
#pragma once

#include <chrono>
#include <string>

#include <nlohmann/json.hpp>

#include "server-sim/server.h"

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

}  // namespace server_test
