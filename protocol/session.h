// One TCP connection carrying newline-delimited JSON: the Asio session object of the
// protocol, used by the server (one per accepted socket, see protocol/listener.h) and by the
// agents' ClientConnection. It knows framing, deadlines and the write queue, not the message
// catalogue: it hands every JSON object to its handler and sends what it is given.
//
// Why callbacks and not C++20 coroutines: Debian 12's Boost 1.74 has co_spawn/use_awaitable but
// neither the awaitable operators (`||`, for "read or timeout") nor as_tuple (1.77+), so a
// coroutine would still need an external timer cancelling the socket plus exceptions or
// redirect_error on every await. The classic handler style of Asio's timeout examples does the
// same with less machinery, no frame allocation per operation, and lets the server and the
// agent client keep their own style on top (plain callbacks, futures or their own coroutines).
//
// Threading: everything a Session does runs on its socket's executor, which must be a strand
// (the Listener and ClientConnection make one per connection) or an io_context run by one
// thread. Handler callbacks run there too and must not block; hand long work (a simulation, a
// database write) to another executor and call send() from there — send(), sendLine(), close()
// and setReadTimeout() are safe from any thread.
//
// Deadlines (every read and write has one):
//  * read: a complete line must arrive within read_timeout of the previous one (or of start);
//    partial bytes do not extend it, so a peer trickling one byte at a time still times out.
//    On expiry the session sends {"type":"error","id":null,"error":{"code":"timeout",...}} and
//    closes (cause kReadTimeout). Peers keep an idle connection alive with ping.
//  * write: each batch handed to the socket must be fully written within write_timeout, else
//    the session closes at once (cause kWriteTimeout): the peer is not reading.
//  * the write queue is capped (max_write_queue_bytes, cause kWriteQueueFull), so a peer that
//    never reads cannot make the process grow without bound;
//  * backpressure: while more than pause_reading_above bytes wait to be written, the session
//    neither reads nor hands on received lines; it resumes when the queue drains below. A peer
//    that pipelines requests without reading the answers thus stops being served instead of
//    filling memory (and is cut by the write deadline or the queue cap).
//
// Closing: close() is graceful — queued lines are flushed (under the write deadline), the send
// side is shut down (FIN), then input is drained for up to `linger` so the peer reads the last
// error line instead of a reset. on_close is called exactly once, after the socket is closed;
// the handler is released after it (so handler ↔ session cycles are broken).
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <nlohmann/json.hpp>

#include "protocol/envelope.h"
#include "protocol/errors.h"
#include "protocol/line_framing.h"

namespace ghostball::protocol {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

struct SessionOptions {
  std::size_t max_line_bytes = kDefaultMaxLineBytes;  // cap on received lines
  std::chrono::milliseconds read_timeout{60'000};     // per complete line; see above
  std::chrono::milliseconds write_timeout{10'000};    // per write batch
  std::size_t max_write_queue_bytes = 32u << 20;      // queued + in flight
  std::size_t pause_reading_above = 0;                // bytes queued; 0: never pause
  std::size_t read_chunk_bytes = 16u << 10;           // one async_read_some
  int max_bad_lines = 16;  // consecutive bad_json/bad_encoding lines before closing
  std::chrono::milliseconds linger{1'000};  // input drain after a graceful close
  bool no_delay = true;                     // TCP_NODELAY: this is a request/response protocol
};

enum class CloseCause : std::uint8_t {
  kPeerClosed,       // the peer closed (EOF); partial_line_bytes says if it was mid-line
  kLocalClose,       // close() was called
  kReadTimeout,      // no complete line within read_timeout
  kWriteTimeout,     // a write batch did not complete within write_timeout
  kLineTooLong,      // the peer sent a line over max_line_bytes (it was told so first)
  kTooManyBadLines,  // max_bad_lines consecutive undecodable lines
  kWriteQueueFull,   // the peer does not read what we send
  kIoError,          // the socket failed (reset, unreachable, ...)
};
std::string_view closeCauseName(CloseCause cause);  // "peer_closed", ...

struct CloseReason {
  CloseCause cause = CloseCause::kLocalClose;
  std::string message;
  std::size_t partial_line_bytes = 0;  // bytes of an unterminated line when the input ended

  // The error a pending request gets: timeout for the two timeouts, line_too_long, else
  // connection_closed (cancelled for a local close).
  ErrorCode errorCode() const;
  std::string describe() const;
};

struct SessionStats {
  std::uint64_t bytes_in = 0;
  std::uint64_t bytes_out = 0;
  std::uint64_t lines_in = 0;
  std::uint64_t lines_out = 0;
  std::uint64_t bad_lines = 0;
};

class Session;

class SessionHandler {
 public:
  virtual ~SessionHandler() = default;
  // After start(), before the first message.
  virtual void onOpen(Session&) {}
  // A received line that is a JSON object (within the limits of parseJsonLine).
  virtual void onMessage(Session& session, nlohmann::json message) = 0;
  // A line that is not valid UTF-8 (bad_encoding) or not a JSON object (bad_json, or
  // out_of_range for an unrepresentable number). The default answers with an error line
  // ("id": null). The session closes after max_bad_lines in a row.
  virtual void onBadLine(Session& session, const Error& error);
  // Exactly once; the socket is closed. No other callback follows.
  virtual void onClose(Session& session, const CloseReason& reason) = 0;
};

class Session : public std::enable_shared_from_this<Session> {
 public:
  // The socket must be connected and its executor a strand (see above).
  static std::shared_ptr<Session> create(tcp::socket socket,
                                         std::shared_ptr<SessionHandler> handler,
                                         SessionOptions options = {});
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Starts reading (and the read deadline). Call once. Thread-safe.
  void start();

  // Queues a message (serialised by the calling thread) / a line without its '\n'. Thread-safe;
  // returns false if the session is already closing (the line is dropped).
  bool send(const nlohmann::json& message);
  bool sendLine(std::string payload);
  bool sendError(std::optional<RequestId> id, const Error& error);

  // Graceful close (flush, FIN, linger). With an error, an error line ("id": null) is queued
  // first. Thread-safe; later calls are ignored.
  void close(CloseCause cause = CloseCause::kLocalClose, std::string message = {});
  void closeWithError(const Error& error, CloseCause cause = CloseCause::kLocalClose);
  // Immediate close: queued lines are dropped.
  void abort(std::string message = {});

  // From the next received line on (a long poll may want longer). Thread-safe.
  void setReadTimeout(std::chrono::milliseconds timeout);

  // Stops (true) or resumes (false) reading and handing on lines, as backpressure does, for a
  // handler whose own queue for this peer is full (the server's requests in flight). Takes
  // effect after the line being handled. Thread-safe.
  void holdReading(bool hold);

  bool isOpen() const { return open_.load(std::memory_order_acquire); }
  std::uint64_t id() const { return id_; }               // process-unique, for logs
  const std::string& remote() const { return remote_; }  // "127.0.0.1:54321"
  const SessionOptions& options() const { return options_; }
  SessionStats stats() const;  // call on the session's executor for exact numbers
  asio::any_io_executor executor() { return socket_.get_executor(); }

 private:
  enum class State : std::uint8_t { kIdle, kOpen, kClosing, kDraining, kClosed };

  Session(tcp::socket socket, std::shared_ptr<SessionHandler> handler, SessionOptions options);

  void doStart();
  void doRead();
  void onRead(const boost::system::error_code& ec, std::size_t n);
  void processLines();
  bool backpressured() const;
  void resumeReading();
  void badLine(const Error& error);
  void closeWithErrorNow(const Error& error, CloseCause cause);
  void enqueue(std::string framed);
  void startWrite();
  void onWrite(const boost::system::error_code& ec);
  void armReadTimer(std::chrono::steady_clock::time_point at);
  void onReadTimer(const boost::system::error_code& ec);
  void onWriteTimer(const boost::system::error_code& ec);
  void beginClose(CloseCause cause, std::string message, std::size_t partial = 0);
  void finishFlush();
  void closeNow(std::optional<CloseReason> reason);

  tcp::socket socket_;
  std::shared_ptr<SessionHandler> handler_;
  SessionOptions options_;
  const std::uint64_t id_;
  std::string remote_;
  std::atomic<bool> open_{false};

  State state_ = State::kIdle;
  std::optional<CloseReason> reason_;
  LineDecoder decoder_;
  std::vector<char> read_buf_;
  int bad_lines_in_a_row_ = 0;
  std::size_t drained_bytes_ = 0;
  bool peer_eof_ = false;
  bool read_paused_ = false;  // backpressure: no read is outstanding
  bool held_ = false;         // holdReading(true)

  std::chrono::milliseconds read_timeout_;
  std::chrono::steady_clock::time_point last_line_;  // the read deadline is last_line_ + timeout
  std::chrono::steady_clock::time_point read_timer_at_;
  asio::steady_timer read_timer_;
  bool read_timer_armed_ = false;

  std::vector<std::string> queue_;     // framed lines waiting
  std::vector<std::string> inflight_;  // framed lines being written
  std::vector<asio::const_buffer> buffers_;
  std::size_t queued_bytes_ = 0;
  bool writing_ = false;
  std::chrono::steady_clock::time_point write_deadline_;
  asio::steady_timer write_timer_;
  bool write_timer_armed_ = false;

  SessionStats stats_;
};

}  // namespace ghostball::protocol
