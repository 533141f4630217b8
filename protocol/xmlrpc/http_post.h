// HTTP POST for the XML-RPC client (Boost.Beast): one keep-alive connection to the URL's host,
// re-opened when the server closed it, every request bounded by a deadline (connect, write and
// read together). Synchronous for the caller; the asynchronous operations run on a private
// io_context so that the deadline is enforced (Beast's timeouts apply to asynchronous operations
// only).
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>

#include "protocol/errors.h"

namespace ghostball::protocol::xmlrpc {

struct HttpUrl {
  std::string host;
  std::string port = "80";
  std::string target = "/";  // path and query
};
// "http://host[:port][/path]"; an error message for anything else (https is not supported).
protocol::Result<HttpUrl> parseHttpUrl(const std::string& url);

class HttpPost {
 public:
  HttpPost(HttpUrl url, std::chrono::milliseconds timeout, std::size_t max_response_bytes);
  ~HttpPost();
  HttpPost(const HttpPost&) = delete;
  HttpPost& operator=(const HttpPost&) = delete;

  // The response body of a 200 answer; kTimeout, kConnectFailed, kConnectionClosed or
  // kBadResponse (another status, a body over the cap) otherwise.
  protocol::Result<std::string> post(const std::string& content_type, const std::string& body);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostball::protocol::xmlrpc
