// FastFiz's XML-RPC agent API (spec §14) as a pure component: an XML-RPC call body in, a
// response body out, over an AgentBackend. No sockets: the HTTP endpoint (http_endpoint.h)
// carries the bodies, tests and the fuzzer call handle() directly.
//
// Parsing and generating XML-RPC is xmlrpc-c's (Debian libxmlrpc-c++8, xmlrpc_c::xml::parseCall
// and generateResponse on its Expat-derived parser); nothing here reads XML by hand. Only the
// three agent methods exist — no system.* introspection, no system.multicall.
//
// The wire itself (methods, answers, error strings, fault codes) is api_pl.h.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "protocol/xmlrpc/agent_backend.h"
#include "protocol/xmlrpc/api_pl.h"

namespace ghostball::protocol::xmlrpc {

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

}  // namespace ghostball::protocol::xmlrpc
