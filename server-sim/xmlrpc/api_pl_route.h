// FastFiz's api.pl endpoint on the shared HTTP listener (server-sim/http/): POST an XML-RPC call,
// get the XML-RPC response (text/xml, HTTP 200, faults included, as XML-RPC prescribes). Other
// methods get 405; bodies over the listener's cap get its 413.
#pragma once

#include "protocol/xmlrpc/xmlrpc_api.h"
#include "server-sim/http/http_server.h"

namespace ghostball::server::xmlrpc {

inline constexpr const char* kApiPath = "/api.pl";

// The handler; `api` must outlive the listener.
http::Handler apiPlHandler(const protocol::xmlrpc::XmlRpcApi& api);

}  // namespace ghostball::server::xmlrpc
