#include "server-sim/xmlrpc/api_pl_route.h"

namespace ghostball::server::xmlrpc {

http::Handler apiPlHandler(const protocol::xmlrpc::XmlRpcApi& api) {
  return [&api](const http::Request& req) {
    http::Response r;
    if (req.method != "POST") {
      r.status = 405;
      r.content_type = "text/plain";
      r.body = "api.pl takes XML-RPC calls by POST\n";
      r.headers.emplace_back("Allow", "POST");
      return r;
    }
    r.content_type = "text/xml";
    r.body = api.handle(req.body, req.remote);
    return r;
  };
}

}  // namespace ghostball::server::xmlrpc
