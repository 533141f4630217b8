// ghostball-agent --xmlrpc URL: one Player against a FastFiz-style XML-RPC tournament server
// (spec §14), playing as FastFiz's reference client (client.cpp, Agent.cpp) does in its
// loop-wait mode:
//
//   register_agent(name, config, password, owner) → agent id   (skipped with a given agent id)
//   repeat until stopped or ./STOP exists:
//     get_shot(id, password) → nothing: sleep idle_sleep (FastFiz: 5 s)
//                            → a state: parse state_info and noise_info (optional), decide,
//     submit_shot(gameid, id, password, stateid, a b theta phi v cue_x cue_y, ball pocket
//                 decision, timeSpent) → false (impossible after noise): as the RetryPolicy says
//                 (by default the same shot up to 10 times, then concede); a refused concession
//                 is fatal.
//
// XML-RPC faults, transport errors and answers of the wrong type (e.g. "No such shot!" where a
// boolean was expected) are logged and the loop goes on, after a pause; "Bad password" stops the
// agent (exit status 3). XML is built and parsed by xmlrpc-c; HTTP is
// protocol/xmlrpc/http_post.h's.
//
// The thinking budget is the state's own clock (state_info's timeLeft, as of the hand-out) minus
// clock_margin, capped by max_think; the player is trusted to keep it (FastFiz had a 1000 s
// hang alarm), as the server charges its own measurement anyway.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "agent/client/agent_client.h"
#include "agent/player.h"
#include "agent/retry_policy.h"

namespace ghostball::agent {

struct XmlRpcAgentOptions {
  std::string url;  // http://host:port/api.pl
  std::string name;
  std::string password;
  std::string owner;
  std::string config;
  std::int64_t agent_id = 0;                    // > 0: already registered (FastFiz -i)
  std::chrono::milliseconds idle_sleep{5'000};  // between polls when nothing is pending
  std::chrono::milliseconds request_timeout{10'000};
  double clock_margin = 1.0;       // s kept in reserve for the round trip
  double max_think = 0.0;          // s per decision at most (0: the clock decides)
  RetryPolicy retry;               // after an impossible shot (AIBase::reComputeShot by default)
  std::string stop_file = "STOP";  // "" disables the check
};

class XmlRpcAgent {
 public:
  XmlRpcAgent(std::unique_ptr<Player> player, XmlRpcAgentOptions options);
  ~XmlRpcAgent();

  // Plays until `stop` is set or the stop file appears (0), or a fatal error (3: bad password,
  // a bad URL, a refused concession). Events as AgentClient's (kRegistered, kSubmitted, kFatal).
  int run(const std::atomic<bool>& stop, const std::function<void(const AgentEvent&)>& on_event);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostball::agent
