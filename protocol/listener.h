// The server side's accept loop: binds, accepts, and gives every connection its own strand and
// Session, with a handler from the server's factory. Nothing here knows any message.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>

#include "protocol/errors.h"
#include "protocol/session.h"

namespace ghostball::protocol {

class Listener : public std::enable_shared_from_this<Listener> {
 public:
  // Called on the listener's strand for each accepted socket, before its Session starts (keep it
  // short; the handler meets its Session in onOpen). Return nullptr to refuse the connection:
  // the peer then gets an "overloaded" error line (if its socket takes it at once) and the
  // connection closes without lingering.
  using HandlerFactory =
      std::function<std::shared_ptr<SessionHandler>(const tcp::endpoint& remote)>;

  // Binds and listens (SO_REUSEADDR). Port 0 picks a free port (see localEndpoint()).
  // connect_failed with the system's message if the address cannot be bound.
  static Result<std::shared_ptr<Listener>> create(asio::io_context& io, const tcp::endpoint& at,
                                                  SessionOptions options, HandlerFactory factory);

  void start();  // accepts until stop(); thread-safe
  void stop();   // closes the acceptor; open sessions are not touched. Thread-safe.

  tcp::endpoint localEndpoint() const { return local_; }
  std::uint64_t accepted() const { return accepted_.load(std::memory_order_relaxed); }

 private:
  Listener(asio::io_context& io, SessionOptions options, HandlerFactory factory);
  void doAccept();

  asio::io_context& io_;
  asio::strand<asio::io_context::executor_type> strand_;
  tcp::acceptor acceptor_;
  asio::steady_timer retry_timer_;
  SessionOptions options_;
  HandlerFactory factory_;
  tcp::endpoint local_;
  std::atomic<std::uint64_t> accepted_{0};
  bool stopped_ = false;
};

}  // namespace ghostball::protocol
