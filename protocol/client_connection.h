// The agents' side of a connection: connect with a timeout, typed requests matched to their
// responses by id (each with its own deadline), long-poll get_shot, pushed notices, keep-alive
// pings, and hooks for reconnecting. Built on Session; knows messages, not the game.
//
//   auto conn = ClientConnection::create(io.get_executor());
//   conn->setNoticeHandler([](const Message& m) { ... YourTurn / GameEnded ... });
//   conn->setCloseHandler([](const CloseReason& r) { ... schedule a reconnect (Backoff) ... });
//   conn->connect("127.0.0.1", "4590", [conn](std::optional<Error> e) {
//     if (e) return ...;
//     conn->hello({}, [conn](Result<HelloResult> r) { ... register_agent, get_shot ... });
//   });
//
// Threading: the connection runs on its own strand over the given executor; every callback runs
// there, in order, and must not block (compute shots on a worker pool, then call submitShot()
// from it: every public method is thread-safe). Callbacks must not throw.
//
// Requests: the connection assigns ids (1, 2, ...; whatever id the given message holds is
// replaced) and validates the message first, so a NaN parameter fails locally with out_of_range
// and is never sent. A request completes exactly once: with its response, with the server's
// error (its code and message), or locally with timeout (no response within its deadline; a
// late response is dropped), connection_closed / timeout / line_too_long (the connection ended),
// cancelled (close()) or bad_response (the server answered with the wrong message).
//
// Liveness: after keepalive_interval without hearing from the server the connection sends a
// ping; the session's read deadline (idle_timeout) closes a connection that stays silent, so a
// dead server is noticed even while the agent is thinking. The server sees a line at least
// every keepalive_interval from a live agent, which keeps its own read deadline happy during a
// long poll or a long think.
//
// Lifetime: while connected, the connection's own timers keep it alive, as Asio I/O objects
// with outstanding operations are; end it with close().
//
// Reconnecting: after the close handler has run, connect() may be called again on the same
// object (typically after a Backoff delay); pending requests have all completed by then.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>

#include <boost/asio/any_io_executor.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>

#include "protocol/messages.h"
#include "protocol/session.h"

namespace ghostball::protocol {

struct ClientOptions {
  std::chrono::milliseconds connect_timeout{5'000};      // resolve + connect
  std::chrono::milliseconds request_timeout{10'000};     // default deadline of a request
  std::chrono::milliseconds keepalive_interval{15'000};  // 0: never ping
  // Session read deadline; 0 = keepalive_interval + request_timeout (or 10 min without
  // keep-alive).
  std::chrono::milliseconds idle_timeout{0};
  std::chrono::milliseconds write_timeout{10'000};
  std::size_t max_line_bytes = 16u << 20;  // server lines can carry game exports
  std::size_t max_write_queue_bytes = 8u << 20;
};

class ClientConnection : public std::enable_shared_from_this<ClientConnection> {
 public:
  template <class T>
  using Callback = std::function<void(Result<T>)>;
  using ConnectHandler = std::function<void(std::optional<Error>)>;
  // YourTurn, GameEnded, and ErrorResponse without an id (e.g. shutting_down before a close).
  using NoticeHandler = std::function<void(const Message&)>;
  using CloseHandler = std::function<void(const CloseReason&)>;

  static std::shared_ptr<ClientConnection> create(const asio::any_io_executor& executor,
                                                  ClientOptions options = {});
  ~ClientConnection();

  // Set before connect(); they stay across reconnects.
  void setNoticeHandler(NoticeHandler handler);
  // Called once per established connection when it ends (not for a failed connect()).
  void setCloseHandler(CloseHandler handler);

  // Resolves and connects (IPv4 or IPv6), within connect_timeout. Completes with nullopt, or
  // connect_failed / timeout / busy (already connected or connecting).
  void connect(std::string host, std::string port, ConnectHandler done);

  void hello(Hello request, Callback<HelloResult> done);
  void registerAgent(RegisterAgent request, Callback<RegisterAgentResult> done);
  // Deadline: wait_ms + request_timeout.
  void getShot(GetShot request, Callback<GetShotResult> done);
  void submitShot(SubmitShot request, Callback<SubmitShotResult> done);
  void ping(Callback<PingResult> done);
  void admin(Admin request, Callback<AdminResult> done);
  // Any request with its own deadline; completes with the matching *_result message.
  void request(Message request, std::chrono::milliseconds timeout, Callback<Message> done);

  // Graceful close: pending requests complete with cancelled, then the close handler runs.
  void close();

  bool connected() const { return connected_.load(std::memory_order_acquire); }
  asio::any_io_executor executor() const { return strand_; }
  const ClientOptions& options() const { return options_; }
  // Responses that arrived after their request had timed out (call on the strand).
  std::uint64_t lateResponses() const { return late_responses_; }

 private:
  class Handler;
  struct Pending {
    std::size_t expected_index;  // Message variant index of the expected response
    std::string_view type;       // the request's type, for messages
    Callback<Message> done;
    std::unique_ptr<asio::steady_timer> timer;
  };
  enum class State : std::uint8_t { kIdle, kConnecting, kOpen, kClosing };

  ClientConnection(const asio::any_io_executor& executor, ClientOptions options);

  template <class Response, class Req>
  void typed(Req req, std::chrono::milliseconds timeout, Callback<Response> done);
  void doRequest(Message request, std::chrono::milliseconds timeout, Callback<Message> done);
  void finishConnect(std::optional<Error> error);
  void onSessionMessage(nlohmann::json message);
  void onSessionClose(const CloseReason& reason);
  void complete(RequestId id, Result<Message> result);
  void failPending(const Error& error);
  void armKeepalive(std::chrono::steady_clock::time_point at);
  void onKeepalive(const boost::system::error_code& ec);

  asio::strand<asio::any_io_executor> strand_;
  ClientOptions options_;
  tcp::resolver resolver_;
  std::unique_ptr<tcp::socket> connecting_socket_;
  asio::steady_timer connect_timer_;
  asio::steady_timer keepalive_timer_;
  ConnectHandler connect_done_;
  std::shared_ptr<Session> session_;
  NoticeHandler on_notice_;
  CloseHandler on_close_;
  State state_ = State::kIdle;
  std::atomic<bool> connected_{false};
  std::uint64_t generation_ = 0;  // bumps per connection; stale session callbacks are ignored
  RequestId next_id_ = 1;
  std::unordered_map<RequestId, Pending> pending_;
  std::chrono::steady_clock::time_point last_heard_;
  std::size_t server_max_line_ = 0;  // from hello_result; 0 until known
  bool ping_outstanding_ = false;
  std::uint64_t late_responses_ = 0;
};

// Exponential backoff with full jitter for reconnects: next() returns a delay uniformly drawn
// from [0, min(cap, base·2^attempt)]; reset() after a successful connect.
class Backoff {
 public:
  explicit Backoff(std::chrono::milliseconds base = std::chrono::milliseconds(100),
                   std::chrono::milliseconds cap = std::chrono::milliseconds(10'000),
                   std::uint64_t seed = std::random_device{}())
      : base_(base), cap_(cap), rng_(seed) {}

  std::chrono::milliseconds next() {
    const auto ceiling =
        attempt_ >= 30 ? cap_ : std::min(cap_, base_ * (std::int64_t{1} << attempt_));
    ++attempt_;
    std::uniform_int_distribution<std::int64_t> d(0, ceiling.count());
    return std::chrono::milliseconds(d(rng_));
  }
  void reset() { attempt_ = 0; }
  int attempts() const { return attempt_; }

 private:
  std::chrono::milliseconds base_;
  std::chrono::milliseconds cap_;
  std::mt19937_64 rng_;
  int attempt_ = 0;
};

}  // namespace ghostball::protocol
