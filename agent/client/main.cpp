// ghostball-agent: one player over the network. Connects to a ghostball server, registers and
// plays every state the server hands it until stopped (SIGINT/SIGTERM) or --quit-after games.
// Events go to stdout as key=value lines (see agent/client/agent_client.h), logs to stderr.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <iostream>
#include <thread>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>

#include "agent/client/agent_client.h"
#include "agent/client/xmlrpc_agent.h"
#include "agent/player.h"

int main(int argc, char** argv) {
  using namespace ghostball;
  CLI::App app{"ghostball-agent: plays 8-ball against a ghostball server"};
  agent::AgentClientOptions o;
  std::string player = "jpool";  // the strong player is the product (issue 19)
  std::uint64_t seed = 1;
  std::int64_t poll_ms = o.poll_wait.count();
  std::int64_t request_timeout_ms = o.connection.request_timeout.count();
  std::int64_t keepalive_ms = o.connection.keepalive_interval.count();
  std::string log_level = "info";
  std::string xmlrpc_url;
  std::int64_t xmlrpc_idle_ms = 5'000;
  app.add_option("--xmlrpc", xmlrpc_url,
                 "Play a FastFiz XML-RPC server at this URL (http://host:port/api.pl) instead");
  app.add_option("--xmlrpc-idle-ms", xmlrpc_idle_ms, "--xmlrpc: pause between idle polls (ms)")
      ->capture_default_str();
  app.add_option("--host", o.host, "Server address")->capture_default_str();
  app.add_option("--port", o.port, "Server port")->capture_default_str();
  app.add_option("--name", o.name, "Agent name (1..64 bytes)")->required();
  app.add_option("--password", o.password, "Agent password")->required();
  app.add_option("--owner", o.owner, "Owner (optional)");
  app.add_option("--config", o.config, "FastFiz agent config name (optional)");
  app.add_option("--player", player, "Player plug-in")
      ->check(CLI::IsMember(agent::playerNames()))
      ->capture_default_str();
  app.add_option("--seed", seed, "Seed of the player's random choices")->capture_default_str();
  agent::PlayerOptions player_options;
  // Every hardware thread plans unless told otherwise (at least 1: the value may be unknown).
  player_options.threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 64);
  app.add_option("--params", player_options.params_file, "Planner parameter JSON (jpool)");
  app.add_option("--threads", player_options.threads, "Planning threads (jpool)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--poll-ms", poll_ms, "get_shot long-poll limit (ms)")->capture_default_str();
  app.add_option("--request-timeout-ms", request_timeout_ms, "Deadline of every request (ms)")
      ->capture_default_str();
  app.add_option("--keepalive-ms", keepalive_ms, "Ping after this much silence (ms)")
      ->capture_default_str();
  app.add_option("--margin", o.clock_margin, "Seconds of the clock kept in reserve")
      ->capture_default_str();
  app.add_option("--max-think", o.max_think, "Seconds per decision at most (0: the clock)")
      ->capture_default_str();
  app.add_option("--quit-after", o.quit_after_games, "Exit after this many games end (0: never)")
      ->capture_default_str();
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  auto logger = spdlog::stderr_color_mt("agent");
  logger->set_pattern("[%H:%M:%S.%e] [" + o.name + "] [%l] %v");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(log_level));

  o.poll_wait = std::chrono::milliseconds(poll_ms);
  o.connection.request_timeout = std::chrono::milliseconds(request_timeout_ms);
  o.connection.keepalive_interval = std::chrono::milliseconds(keepalive_ms);

  // One player for both protocols, with its options (--params, --threads): a bad parameter
  // file is an error before anything connects.
  std::unique_ptr<agent::Player> chosen;
  try {
    chosen = agent::makePlayer(player, seed, player_options);
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}", e.what());
    return 2;
  }

  if (!xmlrpc_url.empty()) {
    static std::atomic<bool> stop{false};
    std::signal(SIGINT, [](int) { stop.store(true); });
    std::signal(SIGTERM, [](int) { stop.store(true); });
    agent::XmlRpcAgentOptions x;
    x.url = xmlrpc_url;
    x.name = o.name;
    x.password = o.password;
    x.owner = o.owner;
    x.config = o.config;
    x.idle_sleep = std::chrono::milliseconds(xmlrpc_idle_ms);
    x.request_timeout = o.connection.request_timeout;
    x.clock_margin = o.clock_margin;
    x.max_think = o.max_think;
    agent::XmlRpcAgent xa(std::move(chosen), x);
    return xa.run(
        stop, [](const agent::AgentEvent& e) { std::cout << agent::formatEvent(e) << std::endl; });
  }

  boost::asio::io_context io;  // the I/O thread is this one; the player has its own worker
  auto client = agent::AgentClient::create(io.get_executor(), std::move(chosen), o);
  int status = 0;
  client->setEventHandler([](const agent::AgentEvent& e) {
    std::cout << agent::formatEvent(e) << std::endl;  // flushed: a parent reads it live
  });
  client->setStopHandler([&io, &status](int s) {
    status = s;
    // Let the close go out, then stop.
    boost::asio::post(io, [&io] { io.stop(); });
  });
  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&client](const boost::system::error_code& ec, int) {
    if (!ec) client->stop();
  });
  client->start();
  io.run();
  return status;
}
