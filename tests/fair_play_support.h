// Shared pieces of the fair-play tests (issue 15): an in-process server with the viewer's HTTP
// API mounted on its records (as `serve --http-port` does), admin and HTTP reads as any client
// could make them, and the records read straight from the file.
#pragma once

#include <sys/socket.h>
#include <sys/time.h>

#include <chrono>
#include <string>
#include <thread>

#include <spdlog/spdlog.h>
#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "server-sim/http/http_server.h"
#include "server-sim/server.h"
#include "server-sim/viewer/viewer_api.h"
#include "server_options_support.h"
#include "server_test_support.h"

namespace fair_test {

using nlohmann::json;
using namespace std::chrono_literals;

// GET `target` on 127.0.0.1:`port`: the status and the body.
inline std::pair<int, std::string> httpGet(std::uint16_t port, const std::string& target) {
  namespace beast = boost::beast;
  namespace bhttp = beast::http;
  boost::asio::io_context io;
  boost::asio::ip::tcp::socket socket(io);
  socket.connect({boost::asio::ip::make_address("127.0.0.1"), port});
  timeval tv{5, 0};  // a broken server fails the test instead of hanging it
  ::setsockopt(socket.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  bhttp::request<bhttp::string_body> req{bhttp::verb::get, target, 11};
  req.set(bhttp::field::host, "127.0.0.1");
  req.keep_alive(false);
  bhttp::write(socket, req);
  beast::flat_buffer buffer;
  bhttp::response<bhttp::string_body> res;
  bhttp::read(socket, buffer, res);
  return {static_cast<int>(res.result_int()), res.body()};
}

struct FairServer {
  std::string db;
  ghostball::server::Server server;
  ghostball::server::http::HttpServer web{ghostball::server::http::HttpOptions{}};

  explicit FairServer(const std::string& tag) : db(server_test::tempDb(tag)), server(options(db)) {
    spdlog::set_level(spdlog::level::err);
    REQUIRE_FALSE(server.start().has_value());
    ghostball::server::viewer::mountViewer(web, db);
    REQUIRE_FALSE(web.start().has_value());
  }
  ~FairServer() {
    web.stop();
    server.stop();
  }
  static ghostball::server::ServerOptions options(const std::string& db) {
    return server_test::testServerOptions(db);
  }
  std::uint16_t port() const { return server.port(); }

  // New agents named by create_match get the bots' password "pw" (no agent is claimable).
  json admin(const std::string& command, const json& in) {
    json args = in;
    if (command == "create_match" || command == "create_tournament")
      server_test::withBotPasswords(args);
    auto r = server.admin(command, args);
    INFO(command << " " << args.dump());
    REQUIRE(r.ok());
    return r.value();
  }
  json get(const std::string& target) {
    const auto [status, body] = httpGet(web.port(), target);
    INFO(target << ": " << body);
    REQUIRE(status == 200);
    return json::parse(body);
  }
  json status(std::int64_t match_id) { return admin("match_status", {{"match_id", match_id}}); }
  // The id of game `game_no` of the match once it exists, 0 if it does not within 10 s.
  std::int64_t gameId(std::int64_t match_id, int game_no = 0) {
    for (int i = 0; i < 1000; ++i) {
      const json st = status(match_id);  // (a range-for over a temporary's member dangles)
      for (const json& g : st["game_list"])
        if (g["game_no"] == game_no) return g["game_id"].get<std::int64_t>();
      std::this_thread::sleep_for(10ms);
    }
    return 0;
  }
  bool waitFinished(std::int64_t match_id, std::chrono::seconds limit = 60s) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < until) {
      if (status(match_id)["status"] == "finished") return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }
};

}  // namespace fair_test
