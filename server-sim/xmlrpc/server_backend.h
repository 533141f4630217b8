// AgentBackend on the reference server: every XML-RPC call is one of the server's typed agent
// calls (Server::loginAgent, pendingShot, submitShot), the same ones a JSON session's handlers
// run, so XML-RPC agents and JSON agents meet the same checks, clocks, noise and records.
//
// Authentication: an agent that registered or authenticated once is remembered by its id with a
// keyed BLAKE2b digest of the password it used; later calls whose password has the same digest
// go straight through, so no call of an authenticated (id, password) runs Argon2. Any other
// password is checked by logging (agent name, config) in from the caller's address, i.e.
// through the server's login guard (its backoff per address and per agent, its bounded hashing
// pool) against the stored Argon2 hash; a wrong password leaves the remembered login as it was.
// An unknown agent id is "Bad password" without any hashing.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "protocol/xmlrpc/agent_backend.h"
#include "server-sim/server.h"

namespace ghostball::server::xmlrpc {

class ServerBackend : public protocol::xmlrpc::AgentBackend {
 public:
  // `server` must be started and outlive this backend.
  explicit ServerBackend(Server& server,
                         std::chrono::milliseconds call_timeout = std::chrono::seconds(30));
  ~ServerBackend() override;

  protocol::Result<protocol::RegisterAgentResult> registerAgent(
      const protocol::RegisterAgent& request, const std::string& remote) override;
  protocol::Result<protocol::GetShotResult> getShot(std::int64_t agent_id,
                                                    const std::string& password,
                                                    const std::string& remote) override;
  protocol::Result<protocol::SubmitShotResult> submitShot(std::int64_t agent_id,
                                                          const std::string& password,
                                                          const protocol::SubmitShot& request,
                                                          const std::string& remote) override;

 private:
  using Digest = std::array<unsigned char, 32>;

  // Logs in on the server and waits (up to call_timeout) for its answer: the agent's id.
  protocol::Result<std::int64_t> login(const protocol::RegisterAgent& request,
                                       const std::string& remote);
  // Whether this (agent id, password) may act, authenticating when it is not remembered.
  std::optional<protocol::Error> authenticate(std::int64_t agent_id, const std::string& password,
                                              const std::string& remote);
  Digest digest(const std::string& password) const;

  Server& server_;
  std::chrono::milliseconds call_timeout_;
  std::array<unsigned char, 32> key_{};  // per process: digests never leave memory
  std::mutex mu_;
  std::map<std::int64_t, Digest> agents_;  // authenticated logins
  // (name, config) of agent ids asked for, so a flood of wrong passwords for one id costs no
  // lookup under the server's lock; bounded (cleared when it grows past kMaxIdentities).
  std::map<std::int64_t, std::pair<std::string, std::string>> identities_;
};

}  // namespace ghostball::server::xmlrpc
