// A small HTTP/1.1 server (Boost.Beast) for ghostball-server's browser-facing endpoints: the
// replay viewer and FastFiz's XML-RPC API share one listener through its route table.
//
// Threading: one I/O thread owns the acceptor and every connection (one Session object each);
// route handlers run on a separate handler pool, never on the I/O thread, so a handler may block
// on the database or run a simulation; its response is written back on the connection's strand.
//
// Limits, so nothing a client sends can hurt the process:
//  * a connection's first request head must arrive within header_timeout, its body within
//    read_timeout after the head; an idle keep-alive connection is closed after idle_timeout;
//    each response must be written within write_timeout — a client that stops reading (or
//    vanishes) just loses its connection;
//  * request heads are capped at max_header_bytes (431) and bodies at max_body_bytes (413);
//  * at most max_connections_per_address from one address (one more gets 503 and is closed) and
//    max_connections in all. At the total cap a new connection evicts the one that has waited
//    longest for a complete request head (slowloris holds connections that way), and only
//    when no connection is waiting for a head is the new one answered 503;
//  * a handler that throws answers 500 with a JSON error; no route answers 404 JSON.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ghostball::server::http {

struct Request {
  std::string method;  // "GET", "POST", ... as sent
  std::string target;  // as sent: path and query
  std::string path;    // target without the query, percent-decoding not applied
  std::string query;   // after '?', "" if none
  std::string body;
  std::map<std::string, std::string> headers;  // names lower-cased; repeated names: last wins
  std::string remote;                          // the client's address ("127.0.0.1")

  // The value of `name` in the query string (percent-decoded), nullopt if absent.
  std::optional<std::string> queryParam(std::string_view name) const;
  // The header's value or "" (name lower-case).
  std::string header(std::string_view name) const;
};

struct Response {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;  // extra headers

  // {"error": message} with the status, the shape every JSON API error has.
  static Response jsonError(int status, std::string_view message);
  static Response json(std::string body, int status = 200);
};

using Handler = std::function<Response(const Request&)>;

struct HttpOptions {
  std::string address = "127.0.0.1";  // loopback unless asked otherwise
  std::uint16_t port = 0;             // 0: any free port (see HttpServer::port())
  std::size_t max_body_bytes = 1u << 20;
  std::size_t max_header_bytes = 16u << 10;
  std::chrono::milliseconds header_timeout{5'000};  // the first request head, from connect
  std::chrono::milliseconds read_timeout{15'000};   // a request body, after its head
  std::chrono::milliseconds idle_timeout{60'000};   // between keep-alive requests
  std::chrono::milliseconds write_timeout{15'000};  // a whole response
  int handler_threads = 2;
  std::size_t max_connections = 256;             // in all; see above (eviction)
  std::size_t max_connections_per_address = 32;  // beyond this one address gets 503
  std::string server_name = "ghostball";         // the Server header
};

class HttpServer {
 public:
  explicit HttpServer(HttpOptions options);
  ~HttpServer();  // stop()
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Routes, added before start(). An exact path wins over prefixes; among prefixes the longest
  // match wins. The handler sees every method; it answers 405 itself if it cares.
  void route(std::string path, Handler handler);
  void routePrefix(std::string prefix, Handler handler);

  // Binds and starts the threads; an error message if the address cannot be bound.
  std::optional<std::string> start();
  // Closes the listener and every connection, joins the threads. Idempotent.
  void stop();

  std::uint16_t port() const;
  const HttpOptions& options() const;

  // The handler `target` would reach (for tests and for the session); nullptr: 404.
  const Handler* find(std::string_view path) const;

  struct Impl;  // opaque; public only so the connection objects in the .cpp can name it

 private:
  std::unique_ptr<Impl> impl_;
};

// Percent-decoding of a URL component ('+' as space); nullopt on a malformed escape.
std::optional<std::string> percentDecode(std::string_view s);

}  // namespace ghostball::server::http
