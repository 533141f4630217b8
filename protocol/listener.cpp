#include "protocol/listener.h"

#include <boost/asio/dispatch.hpp>

namespace ghostball::protocol {

namespace {

// Refuses a connection without a Session: one attempt to write the error line, then close at
// once. A refusal must cost no more than the accept did; a Session would keep the descriptor
// for its linger, and a flood of refused connections would hold the descriptors the server
// needs for the ones it accepts.
void refuse(tcp::socket& socket) {
  boost::system::error_code ec;
  socket.non_blocking(true, ec);
  const std::string line =
      errorLine(std::nullopt, Error{ErrorCode::kOverloaded, "the server refuses new connections"}) +
      "\n";
  socket.write_some(asio::buffer(line), ec);
  socket.shutdown(tcp::socket::shutdown_both, ec);
  socket.close(ec);
}

}  // namespace

Listener::Listener(asio::io_context& io, SessionOptions options, HandlerFactory factory)
    : io_(io),
      strand_(asio::make_strand(io)),
      acceptor_(strand_),
      retry_timer_(strand_),
      options_(std::move(options)),
      factory_(std::move(factory)) {}

Result<std::shared_ptr<Listener>> Listener::create(asio::io_context& io, const tcp::endpoint& at,
                                                   SessionOptions options, HandlerFactory factory) {
  std::shared_ptr<Listener> l(new Listener(io, std::move(options), std::move(factory)));
  boost::system::error_code ec;
  const auto fail = [&](const char* what) {
    return Error{ErrorCode::kConnectFailed, std::string(what) + " " + at.address().to_string() +
                                                ":" + std::to_string(at.port()) + ": " +
                                                ec.message()};
  };
  if (l->acceptor_.open(at.protocol(), ec)) return fail("cannot open");
  if (l->acceptor_.set_option(tcp::acceptor::reuse_address(true), ec)) return fail("cannot set");
  if (l->acceptor_.bind(at, ec)) return fail("cannot bind");
  if (l->acceptor_.listen(asio::socket_base::max_listen_connections, ec)) {
    return fail("cannot listen on");
  }
  l->local_ = l->acceptor_.local_endpoint(ec);
  if (ec) return fail("no local endpoint for");
  return l;
}

void Listener::start() {
  asio::dispatch(strand_, [self = shared_from_this()] { self->doAccept(); });
}

void Listener::stop() {
  asio::dispatch(strand_, [self = shared_from_this()] {
    self->stopped_ = true;
    boost::system::error_code ec;
    self->acceptor_.close(ec);
    self->retry_timer_.cancel();
  });
}

void Listener::doAccept() {
  if (stopped_) return;
  // Every connection gets its own strand: sessions run in parallel on a multi-threaded
  // io_context while each one's handlers stay serialised.
  acceptor_.async_accept(
      asio::make_strand(io_),
      [self = shared_from_this()](const boost::system::error_code& ec, tcp::socket socket) {
        if (self->stopped_ || ec == asio::error::operation_aborted) return;
        if (ec) {
          // EMFILE, ENOBUFS, ECONNABORTED...: back off briefly instead of spinning.
          self->retry_timer_.expires_after(std::chrono::milliseconds(50));
          self->retry_timer_.async_wait([self](const boost::system::error_code& e) {
            if (!e) self->doAccept();
          });
          return;
        }
        self->accepted_.fetch_add(1, std::memory_order_relaxed);
        boost::system::error_code rec;
        const auto remote = socket.remote_endpoint(rec);
        std::shared_ptr<SessionHandler> handler = self->factory_ ? self->factory_(remote) : nullptr;
        if (!handler) {
          refuse(socket);
        } else {
          Session::create(std::move(socket), std::move(handler), self->options_)->start();
        }
        self->doAccept();
      });
}

}  // namespace ghostball::protocol
