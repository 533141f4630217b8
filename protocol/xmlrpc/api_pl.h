// FastFiz's XML-RPC agent API (spec §14) as it is on the wire, for both ends: the server's
// call-body layer (xmlrpc_api.h) answers it, ghostball-agent --xmlrpc (agent/client/) calls it.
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
#include <string_view>

namespace ghostball::protocol::xmlrpc {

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

}  // namespace ghostball::protocol::xmlrpc
