// FastFiz's XML-RPC agent API (spec §14) as a pure component: an XML-RPC call body in, a
// response body out, over an AgentBackend. No sockets: the HTTP endpoint (http_endpoint.h)
// carries the bodies, tests and the fuzzer call handle() directly.
//
// Parsing and generating XML-RPC is xmlrpc-c's (Debian libxmlrpc-c++8, xmlrpc_c::xml::parseCall
// and generateResponse on its Expat-derived parser); nothing here reads XML by hand. Only the
// three agent methods exist — no system.* introspection, no system.multicall.
//
// On the wire, as FastFiz's api.pl:
//   register_agent(name s, config s, password s, owner s|i) → i agent id | s "Bad password"
//   get_shot(agentid i, password s) → struct {shot_available b: false}
//        | struct {shot_available b: true, gameid i, stateid i, state_info s, noise_info s}
//        | s "Bad password"
//   submit_shot(gameid i, agentid i, password s, stateid i, a b theta phi v cue_x cue_y d,
//               ball i, pocket i, decision i, timeSpent d) → b true (accepted) | b false (shot
//        impossible after noise: resubmit) | s "Bad password", "No such shot!",
//        "Shot submitted for terminal state!", "Bad shot information received!"
// state_info is the server's database encoding of the state (rules::formatGameStateServer)
// with the clock as of the hand-out, noise_info the server's noise string.
//
// Anything else — a body that is not XML-RPC, an unknown method, a wrong number or type of
// parameters, an id outside 32 bits, a body over kMaxBodyBytes — is an XML-RPC fault with a
// message saying what was wrong (fault codes below); failures of the server itself are faults
// too (kFaultServer).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "server-sim/xmlrpc/agent_backend.h"

namespace ghostball::server::xmlrpc {

inline constexpr std::size_t kMaxBodyBytes = 64 * 1024;  // an agent call is well under 2 KiB

// Fault codes (XML-RPC leaves them to the application; these follow the xmlrpc-c/"specs for
// fault code interoperability" ranges).
inline constexpr int kFaultParse = -32700;      // not well-formed XML-RPC, or too large
inline constexpr int kFaultNoMethod = -32601;   // no such method
inline constexpr int kFaultBadParams = -32602;  // wrong number or types of parameters
inline constexpr int kFaultServer = -32500;     // the server failed or is stopping

// The FastFiz api.pl error strings (spec §14), returned as string values, not faults.
inline constexpr std::string_view kBadPassword = "Bad password";
inline constexpr std::string_view kNoSuchShot = "No such shot!";
inline constexpr std::string_view kTerminalState = "Shot submitted for terminal state!";
inline constexpr std::string_view kBadShotInfo = "Bad shot information received!";

class XmlRpcApi {
 public:
  explicit XmlRpcApi(AgentBackend& backend) : backend_(backend) {}

  // The response body for a call body from `remote` (the caller's address). Never throws;
  // thread-safe when the backend is.
  std::string handle(std::string_view body, const std::string& remote = "local") const;

 private:
  AgentBackend& backend_;
};

// A fault response body, for transports that must answer before handle() (e.g. an HTTP body
// over the limit).
std::string faultResponse(int code, const std::string& message);

}  // namespace ghostball::server::xmlrpc
