// XmlRpcApi::handle (FastFiz's api.pl, protocol/xmlrpc/) on arbitrary bytes, over a stub
// backend: never a crash, a hang or a sanitizer report, and every answer — fault or value — is a
// well-formed XML-RPC response that xmlrpc-c reads back. The same bytes also go to xmlrpc-c's
// response parser, which ghostball-agent --xmlrpc runs on what a server sends.
//
// Note: xmlrpc-c is Debian's build, not instrumented, so coverage feedback comes from our code
// only; the sanitizers still see every access our code makes to what the parser returns.
#include <cstddef>
#include <cstdint>
#include <string>

#include <xmlrpc-c/base.hpp>
#include <xmlrpc-c/xml.hpp>

#include "fuzz/fuzz_common.h"
#include "physics/rng.h"
#include "protocol/xmlrpc/xmlrpc_api.h"
#include "protocol/xmlrpc/xmlrpc_guard.h"
#include "rules/game.h"

using namespace ghostball;
using namespace ghostball::protocol::xmlrpc;

namespace {

// Deterministic answers that reach every branch of the translation back to XML-RPC.
class StubBackend : public AgentBackend {
 public:
  protocol::Result<protocol::RegisterAgentResult> registerAgent(const protocol::RegisterAgent& r,
                                                                const std::string&) override {
    if (r.password == "bad")
      return protocol::Error{protocol::ErrorCode::kBadPassword, "Bad password"};
    return protocol::RegisterAgentResult{0, static_cast<std::int64_t>(r.name.size())};
  }
  protocol::Result<protocol::GetShotResult> getShot(std::int64_t agent_id,
                                                    const std::string& password,
                                                    const std::string&) override {
    if (password == "bad")
      return protocol::Error{protocol::ErrorCode::kBadPassword, "Bad password"};
    if (agent_id % 2 == 0) return protocol::GetShotResult{0, std::nullopt};
    protocol::PendingShot p;
    p.game_id = agent_id;
    p.state_id = agent_id * 3;
    physics::Rng rng(static_cast<std::uint64_t>(agent_id));
    p.state = rules::rackedState(rules::GameType::kEightBall, rng);
    p.noise_info = password;  // any text: the API must cope with a noise string it cannot parse
    return protocol::GetShotResult{0, p};
  }
  protocol::Result<protocol::SubmitShotResult> submitShot(std::int64_t agent_id, const std::string&,
                                                          const protocol::SubmitShot& r,
                                                          const std::string&) override {
    switch (agent_id % 4) {
      case 0:
        return protocol::Error{protocol::ErrorCode::kNoSuchShot, "No such shot!"};
      case 1:
        return protocol::Error{protocol::ErrorCode::kInternalError, "database failure"};
      case 2:
        return protocol::SubmitShotResult{0, protocol::SubmitStatus::kShotImpossibleResubmit};
      default:
        return protocol::SubmitShotResult{0, r.shot.decision == rules::Decision::kConcede
                                                 ? protocol::SubmitStatus::kTimeExpired
                                                 : protocol::SubmitStatus::kAccepted};
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static StubBackend backend;
  static const XmlRpcApi api(backend);
  const std::string body(reinterpret_cast<const char*>(data), size);
  const std::string response = api.handle(body);
  try {
    xmlrpc_c::rpcOutcome outcome;
    xmlrpc_c::xml::parseResponse(response, &outcome);
  } catch (const std::exception& e) {
    fuzz::fail("handle() answered with something that is not an XML-RPC response", response);
  }
  // The body as a response, the way ghostball-agent --xmlrpc reads one: the guard first.
  if (xmlRpcHazard(body)) return 0;
  try {
    xmlrpc_c::rpcOutcome outcome;
    xmlrpc_c::xml::parseResponse(body, &outcome);
  } catch (const std::exception&) {
    // Refusing a malformed response is the parser's job; crashing is not.
  }
  return 0;
}
