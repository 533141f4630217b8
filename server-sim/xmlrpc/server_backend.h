// AgentBackend on the reference server: every XML-RPC call becomes the JSON protocol's request on
// one of the server's in-process connections (Server::connectLocal), so XML-RPC agents and
// JSON agents meet the same handlers, clocks, noise, records and error checks.
//
// Authentication: an agent that registered or authenticated once keeps a local connection bound
// to its id, with a keyed BLAKE2b digest of the password it used; later calls whose password has
// the same digest reuse it, so no call of an authenticated (id, password) runs Argon2. Any other
// password is checked by registering (agent name, config) on a fresh connection from the
// caller's address, i.e. through the server's login guard (its backoff per address and per
// agent, its bounded hashing pool) against the stored Argon2 hash; a wrong password leaves the
// cached login as it was. An unknown agent id is "Bad password" without any hashing.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "server-sim/server.h"
#include "server-sim/xmlrpc/agent_backend.h"

namespace ghostball::server::xmlrpc {

class ServerBackend : public AgentBackend {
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
  struct Channel;  // one local connection and the reply it waits for
  struct Agent {
    std::shared_ptr<Channel> channel;
    Digest digest{};
  };

  std::shared_ptr<Channel> open(const std::string& remote);
  protocol::Result<protocol::Message> call(Channel& c, protocol::Message request);
  // The agent's channel for this password, authenticating when needed.
  protocol::Result<std::shared_ptr<Channel>> channelFor(std::int64_t agent_id,
                                                        const std::string& password,
                                                        const std::string& remote);
  Digest digest(const std::string& password) const;

  Server& server_;
  std::chrono::milliseconds call_timeout_;
  std::array<unsigned char, 32> key_{};  // per process: digests never leave memory
  std::mutex mu_;
  std::map<std::int64_t, Agent> agents_;
  // (name, config) of agent ids asked for, so a flood of wrong passwords for one id costs no
  // lookup under the server's lock; bounded (cleared when it grows past kMaxIdentities).
  std::map<std::int64_t, std::pair<std::string, std::string>> identities_;
};

}  // namespace ghostball::server::xmlrpc
