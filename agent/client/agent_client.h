// The agent's network side: carries one Player's decisions over the protocol with
// protocol::ClientConnection. connect → hello → register_agent → get_shot (long poll) →
// compute on the worker → submit_shot → get_shot ...
//
// Threading: every handler here runs on the connection's strand (the I/O side); the player runs
// on a worker thread of its own (it may take as long as the clock allows) and its result is
// posted back to the strand. The I/O side never computes.
//
// Clock: the server's time_left at hand-out, minus clock_margin, counted from when the state was
// received, capped by max_think. If the player has not answered by then the client concedes (a
// concession is always on time); the player's late answer is dropped.
//
// Failures: a server that goes away (closed, reset, silent past the read deadline) is reconnected
// to with exponential backoff; the client then asks get_shot again, and if the state it was
// working on is still pending it carries on with it (or resubmits its answer). "Shot impossible,
// resubmit" follows the RetryPolicy (the same shot up to 10 times, then a concession, as FastFiz's
// client; or the player decides again). A refused shot (bad_shot_params)
// is answered with a concession; stale or foreign states are dropped. A server that answers
// internal_error, overloaded or busy (a full disk, a flood) is asked again after a jittered,
// exponentially growing pause (error_backoff_*), never at once; the answer is kept and
// resubmitted if the state is still pending.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/thread_pool.hpp>

#include "agent/player.h"
#include "agent/retry_policy.h"
#include "protocol/client_connection.h"

namespace ghostball::agent {

struct AgentClientOptions {
  std::string host = "127.0.0.1";
  std::string port = "4590";
  std::string name;
  std::string password;
  std::string owner;
  std::string config;
  std::chrono::milliseconds poll_wait{30'000};  // get_shot long-poll limit
  double clock_margin = 1.0;                    // s kept in reserve for the round trip
  double max_think = 0.0;                       // s per decision at most (0: the clock decides)
  RetryPolicy retry;                            // after shot_impossible_resubmit
  int quit_after_games = 0;                     // stop after this many game_ended (0: never)
  std::chrono::milliseconds backoff_base{100};
  std::chrono::milliseconds backoff_cap{5'000};
  std::chrono::milliseconds error_backoff_base{100};  // after internal_error / overloaded
  std::chrono::milliseconds error_backoff_cap{5'000};
  protocol::ClientOptions connection;
};

// What the client reports as it goes; lines for the `ghostball match` orchestrator and logs.
struct AgentEvent {
  enum class Kind : std::uint8_t {
    kConnected,
    kRegistered,  // agent_id
    kDisconnected,
    kSubmitted,  // game_id, state_id, status, think_ms, conceded
    kGameEnded,  // game_id, won, end_reason, shots
    kFatal,      // message: the client stops (bad password, version mismatch)
  };
  Kind kind = Kind::kConnected;
  std::int64_t agent_id = 0;
  std::int64_t game_id = 0;
  std::int64_t state_id = 0;
  std::string status;
  double think_ms = 0.0;
  bool conceded = false;
  bool won = false;
  rules::EndReason end_reason = rules::EndReason::kNone;
  int shots = 0;
  std::string message;
};
// "event=game_ended game_id=3 won=1 end_reason=1 shots=12": key=value, one line.
std::string formatEvent(const AgentEvent& e);

class AgentClient : public std::enable_shared_from_this<AgentClient> {
 public:
  using EventHandler = std::function<void(const AgentEvent&)>;
  // Called once when the client has stopped (stop(), quit_after_games, or a fatal error);
  // the argument is the exit status (0 ok, 3 fatal).
  using StopHandler = std::function<void(int)>;

  static std::shared_ptr<AgentClient> create(const boost::asio::any_io_executor& io,
                                             std::unique_ptr<Player> player,
                                             AgentClientOptions options);
  ~AgentClient();

  void setEventHandler(EventHandler h) { on_event_ = std::move(h); }
  void setStopHandler(StopHandler h) { on_stop_ = std::move(h); }

  void start();
  void stop();  // graceful; thread-safe

 private:
  struct Job {
    std::uint64_t serial = 0;  // identifies the worker's answer
    std::int64_t game_id = 0;
    std::int64_t state_id = 0;
    rules::GameState state;
    physics::Noise noise;
    Clock clock;
    std::chrono::steady_clock::time_point received;
    int retries = 0;
    bool computing = false;
    std::optional<rules::GameShot> answer;  // computed, not yet accepted
    bool submitting = false;
  };

  AgentClient(const boost::asio::any_io_executor& io, std::unique_ptr<Player> player,
              AgentClientOptions options);
  void connect();
  void scheduleReconnect();
  void onConnected();
  void poll();
  void onPending(const protocol::PendingShot& p);
  void compute();
  void onComputed(std::uint64_t serial, rules::GameShot shot);
  void onDeadline(std::uint64_t serial);
  void submit(rules::GameShot shot);
  void onSubmitted(rules::GameShot shot, protocol::Result<protocol::SubmitShotResult> r);
  void finishJob();
  void pollAfterError();  // a pause from error_backoff_, then poll()
  void onNotice(const protocol::Message& m);
  void emit(const AgentEvent& e);
  void fatal(const std::string& message);
  void finish(int status);
  bool connectionError(const protocol::Error& e) const;

  boost::asio::any_io_executor io_;
  std::unique_ptr<Player> player_;  // used on the worker only
  AgentClientOptions options_;
  std::shared_ptr<protocol::ClientConnection> conn_;
  boost::asio::thread_pool worker_{1};
  boost::asio::steady_timer reconnect_timer_;
  boost::asio::steady_timer deadline_timer_;
  boost::asio::steady_timer retry_timer_;
  protocol::Backoff backoff_;
  protocol::Backoff error_backoff_;
  EventHandler on_event_;
  StopHandler on_stop_;
  std::optional<Job> job_;
  std::uint64_t next_serial_ = 1;
  std::int64_t agent_id_ = 0;
  bool stopping_ = false;
  bool polling_ = false;
  bool finished_ = false;
  int games_ended_ = 0;
  std::map<std::int64_t, int> shots_per_game_;
};

}  // namespace ghostball::agent
