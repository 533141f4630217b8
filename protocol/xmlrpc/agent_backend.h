// What FastFiz's XML-RPC agent API (spec §14) needs from a game server, in the JSON protocol's
// message types (protocol/messages.h): the XML-RPC layer (xmlrpc_api.h) translates wire values
// to these calls and their results back, and knows nothing about games; ServerBackend
// (server_backend.h) runs them through the reference server's own request handling.
//
// XML-RPC is stateless: every get_shot and submit_shot carries the agent id and password, so
// the backend authenticates each call (kBadPassword when they do not match). `remote` is the
// caller's address (the HTTP client's), which failed logins back off by.
#pragma once

#include <cstdint>
#include <string>

#include "protocol/errors.h"
#include "protocol/messages.h"

namespace ghostball::protocol::xmlrpc {

class AgentBackend {
 public:
  virtual ~AgentBackend() = default;

  // FastFiz register_agent: creates the agent (name, config) or checks its password.
  virtual protocol::Result<protocol::RegisterAgentResult> registerAgent(
      const protocol::RegisterAgent& request, const std::string& remote) = 0;
  // FastFiz get_shot: the agent's pending state, if any (answers at once; no long poll).
  virtual protocol::Result<protocol::GetShotResult> getShot(std::int64_t agent_id,
                                                            const std::string& password,
                                                            const std::string& remote) = 0;
  // FastFiz submit_shot.
  virtual protocol::Result<protocol::SubmitShotResult> submitShot(
      std::int64_t agent_id, const std::string& password, const protocol::SubmitShot& request,
      const std::string& remote) = 0;
};

}  // namespace ghostball::protocol::xmlrpc
