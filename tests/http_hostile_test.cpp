// Hostile HTTP clients (issue 15): slow request heads (slowloris) and XML-RPC callers with wrong
// passwords, against an in-process server with its HTTP listener and /api.pl over loopback.
// Attackers connect from 127.0.0.2, the legitimate caller from 127.0.0.1.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include "hostile_support.h"
#include "protocol/xmlrpc/xmlrpc_api.h"
#include "server-sim/http/http_server.h"
#include "server-sim/xmlrpc/api_pl_route.h"
#include "server-sim/xmlrpc/server_backend.h"

using namespace server_test;
using namespace hostile;
using namespace ghostball;
using nlohmann::json;

namespace {

std::string xmlCall(const std::string& method, const std::string& params) {
  return "<?xml version=\"1.0\"?><methodCall><methodName>" + method + "</methodName><params>" +
         params + "</params></methodCall>";
}
std::string str(const std::string& s) {
  return "<param><value><string>" + s + "</string></value></param>";
}
std::string i4(long v) {
  return "<param><value><i4>" + std::to_string(v) + "</i4></value></param>";
}

// The server, its HTTP listener and /api.pl.
struct Web {
  server::Server server;
  std::optional<server::xmlrpc::ServerBackend> backend;
  std::optional<protocol::xmlrpc::XmlRpcApi> api;
  std::optional<server::http::HttpServer> web;

  Web(server::ServerOptions o, server::http::HttpOptions ho) : server(std::move(o)) {
    quietLogs();
    REQUIRE_FALSE(server.start());
    backend.emplace(server);
    api.emplace(*backend);
    web.emplace(ho);
    web->route("/api/health",
               [](const server::http::Request&) { return server::http::Response::json("{}"); });
    web->route(server::xmlrpc::kApiPath, server::xmlrpc::apiPlHandler(*api));
    REQUIRE_FALSE(web->start());
  }
  ~Web() {
    web->stop();
    server.stop();
  }
  std::uint16_t port() const { return web->port(); }
};

// Opens `n` connections from 127.0.0.2 that send half a request head and then nothing.
std::vector<int> slowloris(std::uint16_t port, int n) {
  std::vector<int> fds;
  for (int i = 0; i < n; ++i) {
    const int fd = connectFrom("127.0.0.2", port, 1s);
    if (fd < 0) continue;
    sendAll(fd, "POST /api.pl HTTP/1.1\r\nHost: x\r\nX-Slow: ");
    fds.push_back(fd);
  }
  return fds;
}

}  // namespace

TEST_CASE("hostile: slowloris from one address does not 503 a legit /api.pl call", "[hostile]") {
  server::http::HttpOptions ho;  // the defaults: 32 per address, 256 in all
  Web w(serverOptions(tempDb("hostile-slowloris")), ho);
  auto fds = slowloris(w.port(), 300);
  std::this_thread::sleep_for(100ms);
  std::string body;
  const int code =
      httpPost("127.0.0.1", w.port(), "/api.pl", xmlCall("get_shot", i4(1) + str("nobody")), &body);
  CHECK(code == 200);
  CHECK(body.find("Bad password") != std::string::npos);
  for (int fd : fds) ::close(fd);
}

TEST_CASE("hostile: at the total connection cap a new call evicts the slowest request head",
          "[hostile]") {
  server::http::HttpOptions ho;
  ho.max_connections = 24;
  ho.max_connections_per_address = 1000;  // only the total cap and eviction are in play
  Web w(serverOptions(tempDb("hostile-evict")), ho);
  auto fds = slowloris(w.port(), 40);
  std::this_thread::sleep_for(100ms);
  for (int i = 0; i < 5; ++i) CHECK(httpPost("127.0.0.1", w.port(), "/api/health", "") == 200);
  for (int fd : fds) ::close(fd);
}

TEST_CASE("hostile: a slow request head is cut at the header deadline", "[hostile]") {
  server::http::HttpOptions ho;
  ho.header_timeout = 300ms;
  Web w(serverOptions(tempDb("hostile-head")), ho);
  auto fds = slowloris(w.port(), 1);
  REQUIRE(fds.size() == 1);
  const auto t0 = std::chrono::steady_clock::now();
  char c = 0;
  CHECK(::recv(fds[0], &c, 1, 0) <= 0);  // closed (no answer to half a head)
  CHECK(secondsSince(t0) < 2.0);
  ::close(fds[0]);
}

TEST_CASE("hostile: XML-RPC callers with wrong passwords do not slow a legit XML-RPC caller",
          "[hostile]") {
  auto o = serverOptions(tempDb("hostile-xmlrpc"));
  o.kdf = server::KdfCost::interactive();
  Web w(o, server::http::HttpOptions{});
  std::string body;
  REQUIRE(httpPost("127.0.0.1", w.port(), "/api.pl",
                   xmlCall("register_agent", str("legit") + str("") + str("pw") + str("me")),
                   &body) == 200);
  const auto at =
      body.find("<i4>") != std::string::npos ? body.find("<i4>") + 4 : body.find("<int>") + 5;
  const long id = std::stol(body.substr(at));
  REQUIRE(id > 0);
  const auto legitCall = [&] {
    const auto t0 = std::chrono::steady_clock::now();
    std::string b;
    const int code =
        httpPost("127.0.0.1", w.port(), "/api.pl", xmlCall("get_shot", i4(id) + str("pw")), &b);
    CHECK(code == 200);
    CHECK(b.find("shot_available") != std::string::npos);
    return secondsSince(t0);
  };
  legitCall();  // authenticated and cached from here on

  std::atomic<bool> stop{false};
  std::atomic<int> attempts{0};
  std::vector<std::thread> attackers;
  for (int t = 0; t < 8; ++t) {
    attackers.emplace_back([&, t] {
      for (int i = 0; !stop.load() && i < 2000; ++i) {
        httpPost("127.0.0.2", w.port(), "/api.pl",
                 xmlCall("get_shot", i4(id) + str("wrong" + std::to_string(t * 10000 + i))));
        ++attempts;
      }
    });
  }
  std::this_thread::sleep_for(300ms);
  std::vector<double> lat;
  for (int i = 0; i < 20; ++i) {
    lat.push_back(legitCall());
    std::this_thread::sleep_for(50ms);
  }
  stop = true;
  for (auto& t : attackers) t.join();
  std::sort(lat.begin(), lat.end());
  INFO("legit get_shot median " << lat[10] * 1e3 << " ms, max " << lat.back() * 1e3 << " ms; "
                                << attempts.load() << " wrong-password calls");
  CHECK(attempts.load() > 50);
  CHECK(lat[10] < 0.05);
  CHECK(lat[18] < 0.25);
}
