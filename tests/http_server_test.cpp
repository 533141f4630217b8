// The HTTP listener over real loopback TCP: routing, limits, keep-alive, handlers off the I/O
// thread, and clients that misbehave.
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <future>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "server-sim/http/http_server.h"
#include "server-sim/viewer/viewer_api.h"

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace bhttp = beast::http;
using tcp = asio::ip::tcp;
using namespace ghostball::server;

// A blocking client socket whose reads give up after 5 s, so a broken server fails the test
// instead of hanging it.
struct Client {
  asio::io_context io;
  tcp::socket socket{io};
  beast::flat_buffer buffer;

  explicit Client(std::uint16_t port) {
    socket.connect(tcp::endpoint(asio::ip::make_address("127.0.0.1"), port));
    timeval tv{5, 0};
    ::setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }

  bhttp::response<bhttp::string_body> request(bhttp::verb verb, const std::string& target,
                                              const std::string& body = "",
                                              bool keep_alive = true) {
    bhttp::request<bhttp::string_body> req{verb, target, 11};
    req.set(bhttp::field::host, "127.0.0.1");
    req.keep_alive(keep_alive);
    req.body() = body;
    req.prepare_payload();
    bhttp::write(socket, req);
    return read();
  }

  bhttp::response<bhttp::string_body> read() {
    bhttp::response_parser<bhttp::string_body> parser;
    parser.body_limit(64u << 20);
    bhttp::read(socket, buffer, parser);
    return parser.release();
  }
};

http::Handler echo(std::string tag) {
  return [tag](const http::Request& r) {
    nlohmann::json j{{"tag", tag},
                     {"method", r.method},
                     {"path", r.path},
                     {"body", r.body},
                     {"x", r.queryParam("x").value_or("-")},
                     {"agent", r.header("user-agent")}};
    return http::Response::json(j.dump());
  };
}

nlohmann::json bodyJson(const bhttp::response<bhttp::string_body>& res) {
  return nlohmann::json::parse(res.body());
}

}  // namespace

TEST_CASE("http: exact routes beat prefixes, the longest prefix wins, unknown paths are 404 JSON",
          "[http]") {
  http::HttpServer web(http::HttpOptions{});
  web.route("/api/games", echo("exact"));
  web.routePrefix("/api/", echo("api"));
  web.routePrefix("/api/games/", echo("games"));
  REQUIRE_FALSE(web.start().has_value());
  Client c(web.port());

  auto r = c.request(bhttp::verb::get, "/api/games?x=a%20b&y=2");
  CHECK(r.result_int() == 200);
  CHECK(r[bhttp::field::content_type] == "application/json");
  CHECK(bodyJson(r)["tag"] == "exact");
  CHECK(bodyJson(r)["x"] == "a b");
  CHECK(bodyJson(c.request(bhttp::verb::get, "/api/games/7"))["tag"] == "games");
  CHECK(bodyJson(c.request(bhttp::verb::get, "/api/matches"))["tag"] == "api");
  auto post = c.request(bhttp::verb::post, "/api/x", "hello");
  CHECK(bodyJson(post)["method"] == "POST");
  CHECK(bodyJson(post)["body"] == "hello");

  auto missing = c.request(bhttp::verb::get, "/nothing/here");
  CHECK(missing.result_int() == 404);
  CHECK(bodyJson(missing)["error"].get<std::string>().find("/nothing/here") != std::string::npos);
}

TEST_CASE("http: keep-alive serves several requests on one connection, Connection: close ends it",
          "[http]") {
  http::HttpServer web(http::HttpOptions{});
  web.route("/a", echo("a"));
  web.route("/fixed", [](const http::Request&) {
    http::Response r;
    r.content_type = "text/plain";
    r.body = "abcdefghijklmnopqrstuvwxyz";
    return r;
  });
  REQUIRE_FALSE(web.start().has_value());
  Client c(web.port());
  for (int i = 0; i < 5; ++i) CHECK(c.request(bhttp::verb::get, "/a").result_int() == 200);
  // HEAD: the GET's length, no body, and the connection stays usable.
  const std::size_t get_length = c.request(bhttp::verb::get, "/fixed").body().size();
  REQUIRE(get_length == 26);
  {
    bhttp::request<bhttp::string_body> head{bhttp::verb::head, "/fixed", 11};
    bhttp::write(c.socket, head);
    bhttp::response_parser<bhttp::empty_body> parser;
    parser.skip(true);  // a response to HEAD has no body whatever its Content-Length says
    bhttp::read(c.socket, c.buffer, parser);
    CHECK(parser.get().result_int() == 200);
    CHECK(parser.get()[bhttp::field::content_length] == std::to_string(get_length));
  }
  CHECK(c.request(bhttp::verb::get, "/fixed").body().size() == get_length);
  auto last = c.request(bhttp::verb::get, "/a", "", false);
  CHECK_FALSE(last.keep_alive());
  // The server closed: the next read sees end of stream.
  beast::error_code ec;
  char byte;
  c.socket.read_some(asio::buffer(&byte, 1), ec);
  CHECK(ec == asio::error::eof);
}

TEST_CASE("http: an oversized body gets 413 before it is read, a malformed request 400", "[http]") {
  http::HttpOptions o;
  o.max_body_bytes = 1000;
  http::HttpServer web(o);
  web.route("/a", echo("a"));
  REQUIRE_FALSE(web.start().has_value());
  {
    Client c(web.port());
    CHECK(c.request(bhttp::verb::post, "/a", std::string(1000, 'x')).result_int() == 200);
    auto big = c.request(bhttp::verb::post, "/a", std::string(100000, 'x'));
    CHECK(big.result_int() == 413);
    CHECK(bodyJson(big).contains("error"));
  }
  {
    Client c(web.port());
    asio::write(c.socket, asio::buffer(std::string("NOT HTTP AT ALL\r\n\r\n")));
    auto bad = c.read();
    CHECK(bad.result_int() == 400);
  }
  // The server is still fine.
  Client c(web.port());
  CHECK(c.request(bhttp::verb::get, "/a").result_int() == 200);
}

TEST_CASE("http: handlers run off the I/O thread, a throwing handler answers 500", "[http]") {
  http::HttpOptions o;
  o.handler_threads = 2;
  http::HttpServer web(o);
  std::promise<void> release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<bool> slow_entered{false};
  web.route("/slow", [&](const http::Request&) {
    slow_entered = true;
    released.wait();
    return http::Response::json("{}");
  });
  web.route("/fast", echo("fast"));
  web.route("/throw",
            [](const http::Request&) -> http::Response { throw std::runtime_error("boom"); });
  REQUIRE_FALSE(web.start().has_value());

  Client slow(web.port());
  bhttp::request<bhttp::string_body> req{bhttp::verb::get, "/slow", 11};
  bhttp::write(slow.socket, req);
  while (!slow_entered) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  // While /slow blocks its handler thread, another connection is still served.
  Client fast(web.port());
  CHECK(fast.request(bhttp::verb::get, "/fast").result_int() == 200);
  auto thrown = fast.request(bhttp::verb::get, "/throw");
  CHECK(thrown.result_int() == 500);
  CHECK(bodyJson(thrown)["error"].get<std::string>().find("boom") != std::string::npos);
  release.set_value();
  CHECK(slow.read().result_int() == 200);
}

TEST_CASE("http: clients vanishing mid-response or idling do not hurt the server, stop() is prompt",
          "[http]") {
  http::HttpOptions o;
  o.read_timeout = std::chrono::milliseconds(300);
  http::HttpServer web(o);
  const std::string big(32u << 20, 'z');  // far more than the socket buffers hold
  web.route("/big", [&](const http::Request&) {
    http::Response r;
    r.content_type = "text/plain";
    r.body = big;
    return r;
  });
  web.route("/a", echo("a"));
  REQUIRE_FALSE(web.start().has_value());
  for (int i = 0; i < 4; ++i) {
    Client c(web.port());
    bhttp::request<bhttp::string_body> req{bhttp::verb::get, "/big", 11};
    bhttp::write(c.socket, req);
    char head[100];
    c.socket.read_some(asio::buffer(head));  // the response has started
    // The socket closes here with most of the response unsent.
  }
  // A connection that never sends a request is dropped after read_timeout.
  Client idle(web.port());
  beast::error_code ec;
  char byte;
  const auto t0 = std::chrono::steady_clock::now();
  idle.socket.read_some(asio::buffer(&byte, 1), ec);
  CHECK(ec == asio::error::eof);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(4));

  Client c(web.port());
  CHECK(c.request(bhttp::verb::get, "/big").body().size() == big.size());
  Client open_conn(web.port());
  CHECK(open_conn.request(bhttp::verb::get, "/a").result_int() == 200);
  web.stop();  // with open_conn still connected
  open_conn.socket.read_some(asio::buffer(&byte, 1), ec);
  CHECK(ec);
}

// (At the total cap, max_connections, a newcomer evicts the connection waiting longest for a
// request head instead: the hostile suite's slowloris cases.)
TEST_CASE("http: connections beyond max_connections_per_address get 503, a freed slot serves again",
          "[http]") {
  http::HttpOptions o;
  o.max_connections_per_address = 2;
  http::HttpServer web(o);
  web.route("/a", echo("a"));
  REQUIRE_FALSE(web.start().has_value());
  auto first = std::make_unique<Client>(web.port());
  Client second(web.port());
  CHECK(first->request(bhttp::verb::get, "/a").result_int() == 200);
  CHECK(second.request(bhttp::verb::get, "/a").result_int() == 200);
  {
    Client third(web.port());
    CHECK(third.read().result_int() == 503);
  }
  first.reset();  // the server sees EOF and ends that session
  int status = 0;
  for (int attempt = 0; attempt < 100 && status != 200; ++attempt) {
    Client again(web.port());
    status = again.request(bhttp::verb::get, "/a").result_int();
    if (status != 200) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  CHECK(status == 200);
}

TEST_CASE("http: a port in use is reported, not thrown", "[http]") {
  http::HttpServer first(http::HttpOptions{});
  REQUIRE_FALSE(first.start().has_value());
  http::HttpOptions o;
  o.port = first.port();
  // SO_REUSEADDR does not allow two listeners on one port.
  http::HttpServer second(o);
  auto err = second.start();
  REQUIRE(err.has_value());
  CHECK(err->find(std::to_string(first.port())) != std::string::npos);
  http::HttpOptions bad;
  bad.address = "not-an-address";
  CHECK(http::HttpServer(bad).start().has_value());
}

TEST_CASE("http: percent-decoding", "[http]") {
  CHECK(http::percentDecode("a%2Fb+c") == std::optional<std::string>("a/b c"));
  CHECK_FALSE(http::percentDecode("%zz").has_value());
  CHECK_FALSE(http::percentDecode("abc%2").has_value());
  CHECK_FALSE(http::percentDecode("%").has_value());
}

TEST_CASE("http: a request target that is not UTF-8 gets a JSON 404 or 400, not a 500", "[http]") {
  http::HttpServer web(http::HttpOptions{});
  web.route("/a", echo("a"));
  const std::string db = "/tmp/ghostball_http_utf8_" + std::to_string(::getpid()) + ".db";
  ghostball::server::viewer::mountViewer(web, db);
  REQUIRE_FALSE(web.start().has_value());
  // Raw bytes: Beast passes obs-text through to the handlers, whose error messages quote it.
  for (const auto& [target, status] : std::vector<std::pair<std::string, unsigned>>{
           {"/\xff", 404}, {"/api/games/\xff", 400}, {"/api/games/1/shots/\xc3(/events", 400}}) {
    Client c(web.port());
    asio::write(c.socket, asio::buffer("GET " + target + " HTTP/1.1\r\nHost: x\r\n\r\n"));
    const auto res = c.read();
    INFO(target);
    CHECK(res.result_int() == status);
    const auto body = nlohmann::json::parse(res.body());  // valid JSON (invalid bytes replaced)
    CHECK(body["error"].get<std::string>().find("\xef\xbf\xbd") != std::string::npos);
  }
  std::remove(db.c_str());
  std::remove((db + "-wal").c_str());
  std::remove((db + "-shm").c_str());
}
