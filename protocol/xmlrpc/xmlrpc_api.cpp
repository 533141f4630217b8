#include "protocol/xmlrpc/xmlrpc_api.h"

#include <climits>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <xmlrpc-c/base.hpp>
#include <xmlrpc-c/girerr.hpp>
#include <xmlrpc-c/xml.hpp>

#include "physics/noise.h"
#include "protocol/xmlrpc/xmlrpc_guard.h"
#include "rules/game_codec.h"

namespace ghostball::protocol::xmlrpc {

namespace {

using protocol::ErrorCode;

// A fault raised while handling a call; becomes the response.
struct Fault {
  int code;
  std::string message;
};

std::string responseFor(const xmlrpc_c::rpcOutcome& outcome) {
  std::string xml;
  xmlrpc_c::xml::generateResponse(outcome, &xml);
  return xml;
}

const char* typeName(xmlrpc_c::value::type_t t) {
  switch (t) {
    case xmlrpc_c::value::TYPE_INT:
      return "int";
    case xmlrpc_c::value::TYPE_BOOLEAN:
      return "boolean";
    case xmlrpc_c::value::TYPE_DOUBLE:
      return "double";
    case xmlrpc_c::value::TYPE_DATETIME:
      return "dateTime.iso8601";
    case xmlrpc_c::value::TYPE_STRING:
      return "string";
    case xmlrpc_c::value::TYPE_BYTESTRING:
      return "base64";
    case xmlrpc_c::value::TYPE_ARRAY:
      return "array";
    case xmlrpc_c::value::TYPE_STRUCT:
      return "struct";
    case xmlrpc_c::value::TYPE_C_PTR:
      return "c pointer";
    case xmlrpc_c::value::TYPE_NIL:
      return "nil";
    case xmlrpc_c::value::TYPE_I8:
      return "i8";
    case xmlrpc_c::value::TYPE_DEAD:
      break;
  }
  return "unknown";
}

// The parameters of one call, checked against its signature before anything runs: a message
// names the method, the position (from 1) and both types.
class Params {
 public:
  Params(std::string method, const xmlrpc_c::paramList& list, const char* signature)
      : method_(std::move(method)), list_(list) {
    const std::size_t want = std::string_view(signature).size();
    if (list_.size() != want)
      throw Fault{kFaultBadParams, method_ + " takes " + std::to_string(want) +
                                       " parameters, got " + std::to_string(list_.size())};
  }

  std::string str(unsigned i) const {
    expect(i, xmlrpc_c::value::TYPE_STRING, "string");
    return xmlrpc_c::value_string(list_[i]);
  }
  int integer(unsigned i) const {
    expect(i, xmlrpc_c::value::TYPE_INT, "int");
    return xmlrpc_c::value_int(list_[i]);
  }
  double real(unsigned i) const {
    expect(i, xmlrpc_c::value::TYPE_DOUBLE, "double");
    return xmlrpc_c::value_double(list_[i]);
  }
  xmlrpc_c::value::type_t type(unsigned i) const { return list_[i].type(); }

 private:
  void expect(unsigned i, xmlrpc_c::value::type_t t, const char* name) const {
    if (list_[i].type() != t)
      throw Fault{kFaultBadParams, method_ + " parameter " + std::to_string(i + 1) + ": expected " +
                                       name + ", got " + typeName(list_[i].type())};
  }
  std::string method_;
  const xmlrpc_c::paramList& list_;
};

int toWireInt(std::int64_t v, const char* what) {
  if (v < INT_MIN || v > INT_MAX)
    throw Fault{kFaultServer,
                std::string(what) + " " + std::to_string(v) + " does not fit XML-RPC's 32-bit int"};
  return static_cast<int>(v);
}

// Errors that FastFiz answered with a string value (spec §14); everything else is a fault.
xmlrpc_c::value errorValue(const protocol::Error& e) {
  switch (e.code) {
    case ErrorCode::kBadPassword:
      return xmlrpc_c::value_string(std::string(kBadPassword));
    case ErrorCode::kNoSuchShot:
    case ErrorCode::kNotYourGame:
    case ErrorCode::kStaleState:  // FastFiz looks the shot up by (gameid, stateid, agent)
      return xmlrpc_c::value_string(std::string(kNoSuchShot));
    case ErrorCode::kTerminalState:
      return xmlrpc_c::value_string(std::string(kTerminalState));
    case ErrorCode::kBadShotParams:
    case ErrorCode::kOutOfRange:
    case ErrorCode::kBadRequest:
      return xmlrpc_c::value_string(std::string(kBadShotInfo));
    default:
      throw Fault{kFaultServer, protocol::describe(e)};
  }
}

xmlrpc_c::value registerAgent(AgentBackend& backend, const xmlrpc_c::paramList& list,
                              const std::string& remote) {
  const Params p("register_agent", list, "ssss");
  protocol::RegisterAgent req;
  req.name = p.str(0);
  req.config = p.str(1);
  req.password = p.str(2);
  // The reference client sends the owner as a string, FastFiz's documentation says int.
  if (p.type(3) == xmlrpc_c::value::TYPE_INT)
    req.owner = std::to_string(p.integer(3));
  else
    req.owner = p.str(3);
  if (auto e = protocol::validate(req)) throw Fault{kFaultBadParams, protocol::describe(*e)};
  auto r = backend.registerAgent(req, remote);
  if (!r) {
    if (r.error().code == ErrorCode::kBadPassword) return errorValue(r.error());
    throw Fault{kFaultServer, protocol::describe(r.error())};
  }
  return xmlrpc_c::value_int(toWireInt(r->agent_id, "agent id"));
}

xmlrpc_c::value getShot(AgentBackend& backend, const xmlrpc_c::paramList& list,
                        const std::string& remote) {
  const Params p("get_shot", list, "is");
  const int agent = p.integer(0);
  const std::string password = p.str(1);
  auto r = backend.getShot(agent, password, remote);
  if (!r) return errorValue(r.error());
  std::map<std::string, xmlrpc_c::value> s;
  s["shot_available"] = xmlrpc_c::value_boolean(r->shot.has_value());
  if (r->shot) {
    const protocol::PendingShot& shot = *r->shot;
    // The clocks as of the hand-out, as FastFiz's encoded_gamestates view computes them.
    rules::GameState state = shot.state;
    state.time_left = shot.clocks.time_left;
    state.time_left_opp = shot.clocks.time_left_opp;
    auto noise = physics::parseNoise(shot.noise_info);
    s["gameid"] = xmlrpc_c::value_int(toWireInt(shot.game_id, "game id"));
    s["stateid"] = xmlrpc_c::value_int(toWireInt(shot.state_id, "state id"));
    s["state_info"] = xmlrpc_c::value_string(rules::formatGameStateServer(state));
    s["noise_info"] =
        xmlrpc_c::value_string(noise ? physics::formatNoiseServer(noise.value()) : shot.noise_info);
  }
  return xmlrpc_c::value_struct(s);
}

xmlrpc_c::value submitShot(AgentBackend& backend, const xmlrpc_c::paramList& list,
                           const std::string& remote) {
  const Params p("submit_shot", list, "iisidddddddiiid");
  protocol::SubmitShot req;
  req.game_id = p.integer(0);
  const int agent = p.integer(1);
  const std::string password = p.str(2);
  req.state_id = p.integer(3);
  req.shot.params.a = p.real(4);
  req.shot.params.b = p.real(5);
  req.shot.params.theta = p.real(6);
  req.shot.params.phi = p.real(7);
  req.shot.params.v = p.real(8);
  req.shot.cue_x = p.real(9);
  req.shot.cue_y = p.real(10);
  const int ball = p.integer(11);
  const int pocket = p.integer(12);
  const int decision = p.integer(13);
  req.shot.time_spent = p.real(14);
  // Enumerations out of their ranges are bad shot information, as SR_BAD_PARAMS is (§10.2).
  if (ball < 0 || ball > 16 || pocket < 0 || pocket > 6 || decision < 0 || decision > 5)
    return xmlrpc_c::value_string(std::string(kBadShotInfo));
  req.shot.ball = static_cast<physics::BallId>(ball);
  req.shot.pocket = static_cast<physics::Pocket>(pocket);
  req.shot.decision = static_cast<rules::Decision>(decision);
  if (protocol::validate(req)) return xmlrpc_c::value_string(std::string(kBadShotInfo));
  auto r = backend.submitShot(agent, password, req, remote);
  if (!r) return errorValue(r.error());
  // A loss on time is still an accepted submission: the game is over and get_shot says so.
  return xmlrpc_c::value_boolean(r->status != protocol::SubmitStatus::kShotImpossibleResubmit);
}

}  // namespace

std::string faultResponse(int code, const std::string& message) {
  try {
    return responseFor(
        xmlrpc_c::rpcOutcome(xmlrpc_c::fault(message, xmlrpc_c::fault::code_t(code))));
  } catch (...) {
    // generateResponse fails only on allocation; a fixed body keeps the transport answering.
    return "<?xml version=\"1.0\"?><methodResponse><fault><value><struct><member><name>faultCode"
           "</name><value><i4>-32500</i4></value></member><member><name>faultString</name><value>"
           "<string>server error</string></value></member></struct></value></fault>"
           "</methodResponse>";
  }
}

std::string XmlRpcApi::handle(std::string_view body, const std::string& remote) const {
  if (body.size() > kMaxBodyBytes)
    return faultResponse(kFaultParse, "call of " + std::to_string(body.size()) +
                                          " bytes is over the limit of " +
                                          std::to_string(kMaxBodyBytes));
  if (const auto why = xmlRpcHazard(body))
    return faultResponse(kFaultParse, "not an XML-RPC call this server accepts: " + *why);
  std::string method;
  xmlrpc_c::paramList params;
  try {
    xmlrpc_c::xml::parseCall(std::string(body), &method, &params);
  } catch (const std::exception& e) {
    return faultResponse(kFaultParse, std::string("not an XML-RPC call: ") + e.what());
  }
  try {
    xmlrpc_c::value result;
    if (method == "register_agent")
      result = registerAgent(backend_, params, remote);
    else if (method == "get_shot")
      result = getShot(backend_, params, remote);
    else if (method == "submit_shot")
      result = submitShot(backend_, params, remote);
    else
      throw Fault{kFaultNoMethod, "no method '" + protocol::truncateUtf8(method, 64) +
                                      "' (register_agent, get_shot, submit_shot)"};
    return responseFor(xmlrpc_c::rpcOutcome(result));
  } catch (const Fault& f) {
    return faultResponse(f.code, f.message);
  } catch (const std::exception& e) {
    return faultResponse(kFaultServer, std::string("server error: ") + e.what());
  }
}

}  // namespace ghostball::protocol::xmlrpc
