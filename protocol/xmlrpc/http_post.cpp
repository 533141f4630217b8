#include "protocol/xmlrpc/http_post.h"

#include <optional>
#include <utility>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/version.hpp>

namespace ghostball::protocol::xmlrpc {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using protocol::Error;
using protocol::ErrorCode;

protocol::Result<HttpUrl> parseHttpUrl(const std::string& url) {
  const std::string scheme = "http://";
  if (url.compare(0, scheme.size(), scheme) != 0)
    return Error{ErrorCode::kBadRequest, "not an http:// URL: " + url};
  std::string rest = url.substr(scheme.size());
  HttpUrl u;
  const auto slash = rest.find('/');
  if (slash != std::string::npos) {
    u.target = rest.substr(slash);
    rest.resize(slash);
  }
  const auto colon = rest.rfind(':');
  if (colon != std::string::npos && rest.find(']') == std::string::npos) {
    u.port = rest.substr(colon + 1);
    rest.resize(colon);
  }
  u.host = rest;
  if (!rest.empty() && rest.front() == '[' && rest.back() == ']')
    u.host = rest.substr(1, rest.size() - 2);
  if (u.host.empty()) return Error{ErrorCode::kBadRequest, "no host in URL: " + url};
  if (u.port.empty() || u.port.find_first_not_of("0123456789") != std::string::npos)
    return Error{ErrorCode::kBadRequest, "bad port in URL: " + url};
  return u;
}

struct HttpPost::Impl {
  HttpUrl url;
  std::chrono::milliseconds timeout;
  std::size_t max_response_bytes;
  asio::io_context io;
  std::optional<beast::tcp_stream> stream;
  beast::flat_buffer buffer;

  // Runs the io_context until `done`; the stream's expiry (set by the caller) bounds it.
  void runUntil(const bool& done) {
    io.restart();
    while (!done && io.run_one() > 0) {
    }
  }

  std::optional<Error> connect() {
    stream.emplace(io);
    buffer.clear();
    asio::ip::tcp::resolver resolver(io);
    bool done = false;
    beast::error_code ec;
    asio::ip::tcp::resolver::results_type endpoints;
    resolver.async_resolve(
        url.host, url.port,
        [&](const beast::error_code& e, asio::ip::tcp::resolver::results_type r) {
          ec = e;
          endpoints = std::move(r);
          done = true;
        });
    runUntil(done);
    if (ec) return Error{ErrorCode::kConnectFailed, "resolving " + url.host + ": " + ec.message()};
    done = false;
    stream->expires_after(timeout);
    stream->async_connect(endpoints, [&](const beast::error_code& e, const auto&) {
      ec = e;
      done = true;
    });
    runUntil(done);
    if (ec) {
      stream.reset();
      return Error{ec == beast::error::timeout ? ErrorCode::kTimeout : ErrorCode::kConnectFailed,
                   "connecting to " + url.host + ":" + url.port + ": " + ec.message()};
    }
    return std::nullopt;
  }

  // One exchange on the open stream; `retryable` tells whether a failure may be a keep-alive
  // connection the server had already closed (nothing received at all).
  protocol::Result<std::string> exchange(const std::string& content_type, const std::string& body,
                                         bool& retryable) {
    http::request<http::string_body> req{http::verb::post, url.target, 11};
    req.set(http::field::host, url.host);
    req.set(http::field::user_agent, "ghostball-agent/0.1.0 (" BOOST_BEAST_VERSION_STRING ")");
    req.set(http::field::content_type, content_type);
    req.keep_alive(true);
    req.body() = body;
    req.prepare_payload();
    beast::error_code ec;
    bool done = false;
    stream->expires_after(timeout);
    http::async_write(*stream, req, [&](const beast::error_code& e, std::size_t) {
      ec = e;
      done = true;
    });
    runUntil(done);
    retryable = ec && ec != beast::error::timeout;
    if (ec) return failure(ec, "sending");
    http::response_parser<http::string_body> parser;
    parser.body_limit(max_response_bytes);
    done = false;
    http::async_read(*stream, buffer, parser, [&](const beast::error_code& e, std::size_t) {
      ec = e;
      done = true;
    });
    runUntil(done);
    retryable = ec == http::error::end_of_stream || ec == asio::error::connection_reset ||
                ec == asio::error::eof;
    if (ec) return failure(ec, "reading the response");
    auto res = parser.release();
    if (!res.keep_alive()) stream.reset();
    if (res.result() != http::status::ok)
      return Error{ErrorCode::kBadResponse,
                   "HTTP " + std::to_string(res.result_int()) + " from " + url.target};
    return std::move(res.body());
  }

  Error failure(const beast::error_code& ec, const std::string& what) {
    stream.reset();
    if (ec == beast::error::timeout)
      return Error{ErrorCode::kTimeout,
                   what + ": no answer within " + std::to_string(timeout.count()) + " ms"};
    if (ec == http::error::body_limit)
      return Error{ErrorCode::kBadResponse,
                   what + ": response over " + std::to_string(max_response_bytes) + " bytes"};
    return Error{ErrorCode::kConnectionClosed, what + ": " + ec.message()};
  }
};

HttpPost::HttpPost(HttpUrl url, std::chrono::milliseconds timeout, std::size_t max_response_bytes)
    : impl_(new Impl{std::move(url), timeout, max_response_bytes, {}, {}, {}}) {}

HttpPost::~HttpPost() = default;

protocol::Result<std::string> HttpPost::post(const std::string& content_type,
                                             const std::string& body) {
  const bool reused = impl_->stream.has_value();
  if (!reused)
    if (auto e = impl_->connect()) return *e;
  bool retryable = false;
  auto r = impl_->exchange(content_type, body, retryable);
  if (r || !reused || !retryable) return r;
  // The kept-alive connection had been closed by the server: once more on a fresh one.
  if (auto e = impl_->connect()) return *e;
  return impl_->exchange(content_type, body, retryable);
}

}  // namespace ghostball::protocol::xmlrpc
