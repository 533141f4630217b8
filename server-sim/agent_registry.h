// Agents as the administration names them, and how an operator brings one into being. FastFiz
// keys an agent by (name, config); so do the records. An agent is never claimable: one an
// operator schedules before it registered gets its password at creation — the operator's own
// (from the environment, never the command line) or a generated one shown once — so nobody
// but the agent's owner can register as it (issue 15).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "server-sim/db.h"
#include "server-sim/game_store_reads.h"  // findAgent
#include "server-sim/password.h"

namespace ghostball::server {

// "#12" (or a JSON integer) names agent 12; anything else is "name" or "name:config", split at
// the first ':' (a name with a ':' in it is scheduled by id).
struct AgentRef {
  std::optional<std::int64_t> id;
  std::string name;
  std::string config;

  std::string text() const;  // "#12", "alice", "alice:fastfiz.cfg"
  bool operator==(const AgentRef&) const = default;
};

// Throws std::invalid_argument for a malformed id, or a name or config that
// protocol::displayTextProblem refuses (names 1..64 bytes, configs 0..256).
AgentRef parseAgentRef(std::string_view text);
AgentRef agentRefFromJson(const nlohmann::json& v);  // an integer id or a string as above

// An agent an admin command created, with the password it was given.
struct NewAgentCredential {
  std::int64_t agent_id = 0;
  std::string name;
  std::string config;
  std::string password;
  bool generated = false;  // drawn by the server (print it: it is shown once)
};
nlohmann::json toJson(const NewAgentCredential& c);

// How agents that do not exist yet are created: with the password supplied for them (keyed by
// AgentRef::text() of their name form), else a generated one. Supplied passwords of agents that
// exist already are not used (their password stands). `created` collects the new agents.
struct AgentProvisioning {
  std::map<std::string, std::string> passwords;
  KdfCost kdf = KdfCost::interactive();
  std::vector<NewAgentCredential> created;
};
// {"alice": "pw", "#3": ...} as the admin commands' "credentials" argument; invalid_argument on
// anything else.
std::map<std::string, std::string> passwordsFromJson(const nlohmann::json& v);

// The agent's id: an id must exist (invalid_argument otherwise); a (name, config) is found or
// created with a password as above. Runs in the caller's transaction, if any.
std::int64_t resolveAgent(Db& db, const AgentRef& ref, AgentProvisioning& provisioning);

// Sets the password of an existing agent (the operator's reset); invalid_argument if there is
// no such agent. Returns its id.
std::int64_t setAgentPassword(Db& db, const AgentRef& ref, const std::string& password,
                              KdfCost kdf);

}  // namespace ghostball::server
