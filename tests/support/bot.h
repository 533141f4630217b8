// A minimal scripted agent for the server's tests and benchmark (the real players live in
// agent/): connects with ClientConnection, says hello, registers, then loops get_shot (long
// poll) → submit_shot, reconnecting with backoff when the server goes away. Behaviours:
//   random      legal-looking random shots (resubmits on shot_impossible_resubmit)
//   conceder    concedes every state
//   silent      takes its first state and never answers (loses on time)
//   disconnect  takes its first state, then closes the connection and stops
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/steady_timer.hpp>

#include "protocol/client_connection.h"
#include "protocol/messages.h"
#include "rules/game_state.h"

namespace ghostball::server {

enum class BotBehaviour : std::uint8_t { kRandom, kConceder, kSilent, kDisconnect };

struct BotOptions {
  std::string host = "127.0.0.1";
  std::string port;
  std::string name;
  std::string password = "secret";
  BotBehaviour behaviour = BotBehaviour::kRandom;
  std::uint64_t seed = 1;
  std::int64_t wait_ms = 2000;
  bool reconnect = true;
};

struct BotStats {
  std::int64_t agent_id = 0;
  int submissions = 0;
  int impossible = 0;
  int errors = 0;  // error responses to get_shot/submit_shot
  int games_ended = 0;
  int games_won = 0;
  int connects = 0;
  std::vector<double> turn_us;  // get_shot + submit_shot round trips of turns served at once
};

// A random shot for `state` (FastFiz semantics: nothing called, ball 16 / pocket 6).
rules::GameShot randomShot(const rules::GameState& state, std::mt19937_64& rng);

class Bot : public std::enable_shared_from_this<Bot> {
 public:
  static std::shared_ptr<Bot> create(const boost::asio::any_io_executor& executor,
                                     BotOptions options);
  void start();
  void stop();  // closes; no reconnect
  BotStats stats() const;

 private:
  Bot(const boost::asio::any_io_executor& executor, BotOptions options);
  void connect();
  void retry();
  void getShot();
  void play(const protocol::PendingShot& p, std::chrono::steady_clock::time_point asked,
            bool immediate);
  void submit(const protocol::PendingShot& p, rules::GameShot shot,
              std::chrono::steady_clock::time_point t0, bool immediate);

  BotOptions options_;
  std::shared_ptr<protocol::ClientConnection> conn_;
  boost::asio::steady_timer retry_timer_;
  protocol::Backoff backoff_;
  std::mt19937_64 rng_;
  std::atomic<bool> stopped_{false};
  std::uint64_t generation_ = 0;
  mutable std::mutex mu_;
  BotStats stats_;
};

}  // namespace ghostball::server
