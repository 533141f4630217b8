#include "protocol/client_connection.h"

#include <algorithm>
#include <utility>
#include <vector>

#include <boost/asio/connect.hpp>
#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>

namespace ghostball::protocol {

namespace {

using Clock = std::chrono::steady_clock;

// A request's response sits six places after it in the Message variant.
constexpr std::size_t kResponseOffset = 6;

std::string millis(std::chrono::milliseconds ms) {
  return std::to_string(ms.count()) + " ms";
}

}  // namespace

// Forwards the session's callbacks (on the connection's strand) to the connection while it is
// alive and the session is still the current one.
class ClientConnection::Handler : public SessionHandler {
 public:
  Handler(std::weak_ptr<ClientConnection> owner, std::uint64_t generation)
      : owner_(std::move(owner)), generation_(generation) {}

  void onMessage(Session&, nlohmann::json message) override {
    if (auto o = current()) o->onSessionMessage(std::move(message));
  }
  // A line from the server we cannot parse: nothing to answer; a pending request will time
  // out, and a connection that only sends garbage is closed after max_bad_lines.
  void onBadLine(Session&, const Error&) override {}
  void onClose(Session&, const CloseReason& reason) override {
    if (auto o = current()) o->onSessionClose(reason);
  }

 private:
  std::shared_ptr<ClientConnection> current() const {
    auto o = owner_.lock();
    return o && o->generation_ == generation_ ? o : nullptr;
  }
  std::weak_ptr<ClientConnection> owner_;
  std::uint64_t generation_;
};

std::shared_ptr<ClientConnection> ClientConnection::create(const asio::any_io_executor& executor,
                                                           ClientOptions options) {
  return std::shared_ptr<ClientConnection>(new ClientConnection(executor, std::move(options)));
}

ClientConnection::ClientConnection(const asio::any_io_executor& executor, ClientOptions options)
    : strand_(asio::make_strand(executor)),
      options_(std::move(options)),
      resolver_(strand_),
      connect_timer_(strand_),
      keepalive_timer_(strand_) {}

ClientConnection::~ClientConnection() = default;

void ClientConnection::setNoticeHandler(NoticeHandler handler) {
  asio::dispatch(strand_, [self = shared_from_this(), h = std::move(handler)]() mutable {
    self->on_notice_ = std::move(h);
  });
}

void ClientConnection::setCloseHandler(CloseHandler handler) {
  asio::dispatch(strand_, [self = shared_from_this(), h = std::move(handler)]() mutable {
    self->on_close_ = std::move(h);
  });
}

void ClientConnection::connect(std::string host, std::string port, ConnectHandler done) {
  asio::dispatch(strand_, [self = shared_from_this(), host = std::move(host),
                           port = std::move(port), done = std::move(done)]() mutable {
    if (self->state_ != State::kIdle) {
      if (done) done(Error{ErrorCode::kBusy, "already connected or connecting"});
      return;
    }
    self->state_ = State::kConnecting;
    self->connect_done_ = std::move(done);
    const std::uint64_t gen = ++self->generation_;
    const std::string where = host + ":" + port;

    self->connect_timer_.expires_after(self->options_.connect_timeout);
    self->connect_timer_.async_wait([self, gen, where](const boost::system::error_code& ec) {
      if (ec || self->generation_ != gen || self->state_ != State::kConnecting) return;
      self->resolver_.cancel();
      if (self->connecting_socket_) {
        boost::system::error_code ignored;
        self->connecting_socket_->close(ignored);
      }
      self->finishConnect(Error{ErrorCode::kTimeout, "connecting to " + where + " took over " +
                                                         millis(self->options_.connect_timeout)});
    });

    self->resolver_.async_resolve(
        host, port,
        [self, gen, where](const boost::system::error_code& ec,
                           const tcp::resolver::results_type& results) {
          if (self->generation_ != gen || self->state_ != State::kConnecting) return;
          if (ec) {
            self->finishConnect(
                Error{ErrorCode::kConnectFailed, "cannot resolve " + where + ": " + ec.message()});
            return;
          }
          self->connecting_socket_ = std::make_unique<tcp::socket>(self->strand_);
          asio::async_connect(
              *self->connecting_socket_, results,
              [self, gen, where](const boost::system::error_code& cec, const tcp::endpoint&) {
                if (self->generation_ != gen || self->state_ != State::kConnecting) return;
                if (cec) {
                  self->finishConnect(Error{ErrorCode::kConnectFailed,
                                            "cannot connect to " + where + ": " + cec.message()});
                  return;
                }
                SessionOptions so;
                so.max_line_bytes = self->options_.max_line_bytes;
                so.write_timeout = self->options_.write_timeout;
                so.max_write_queue_bytes = self->options_.max_write_queue_bytes;
                so.read_timeout = self->options_.idle_timeout;
                if (so.read_timeout.count() <= 0) {
                  so.read_timeout =
                      self->options_.keepalive_interval.count() > 0
                          ? self->options_.keepalive_interval + self->options_.request_timeout
                          : std::chrono::milliseconds(600'000);
                }
                self->session_ = Session::create(std::move(*self->connecting_socket_),
                                                 std::make_shared<Handler>(self, gen), so);
                self->connecting_socket_.reset();
                self->state_ = State::kOpen;
                self->connected_.store(true, std::memory_order_release);
                self->server_max_line_ = 0;
                self->last_heard_ = Clock::now();
                self->session_->start();
                if (self->options_.keepalive_interval.count() > 0) {
                  self->armKeepalive(self->last_heard_ + self->options_.keepalive_interval);
                }
                self->finishConnect(std::nullopt);
              });
        });
  });
}

void ClientConnection::finishConnect(std::optional<Error> error) {
  connect_timer_.cancel();
  if (error) {
    state_ = State::kIdle;
    connecting_socket_.reset();
  }
  auto done = std::move(connect_done_);
  connect_done_ = nullptr;
  if (done) done(std::move(error));
}

template <class Response, class Req>
void ClientConnection::typed(Req req, std::chrono::milliseconds timeout, Callback<Response> done) {
  request(Message(std::move(req)), timeout, [done = std::move(done)](Result<Message> r) {
    if (!done) return;
    if (!r) {
      done(r.error());
      return;
    }
    // doRequest checked the variant index against the expected response.
    done(std::get<Response>(std::move(r).value()));
  });
}

void ClientConnection::hello(Hello request, Callback<HelloResult> done) {
  typed<HelloResult>(std::move(request), options_.request_timeout, std::move(done));
}

void ClientConnection::registerAgent(RegisterAgent request, Callback<RegisterAgentResult> done) {
  typed<RegisterAgentResult>(std::move(request), options_.request_timeout, std::move(done));
}

void ClientConnection::getShot(GetShot request, Callback<GetShotResult> done) {
  const auto timeout = std::chrono::milliseconds(std::max<std::int64_t>(request.wait_ms, 0)) +
                       options_.request_timeout;
  typed<GetShotResult>(request, timeout, std::move(done));
}

void ClientConnection::submitShot(SubmitShot request, Callback<SubmitShotResult> done) {
  typed<SubmitShotResult>(request, options_.request_timeout, std::move(done));
}

void ClientConnection::ping(Callback<PingResult> done) {
  typed<PingResult>(Ping{}, options_.request_timeout, std::move(done));
}

void ClientConnection::admin(Admin request, Callback<AdminResult> done) {
  typed<AdminResult>(std::move(request), options_.request_timeout, std::move(done));
}

void ClientConnection::request(Message request, std::chrono::milliseconds timeout,
                               Callback<Message> done) {
  asio::dispatch(strand_, [self = shared_from_this(), req = std::move(request), timeout,
                           done = std::move(done)]() mutable {
    self->doRequest(std::move(req), timeout, std::move(done));
  });
}

void ClientConnection::doRequest(Message request, std::chrono::milliseconds timeout,
                                 Callback<Message> done) {
  if (!done) done = [](Result<Message>) {};
  if (state_ != State::kOpen || !session_) {
    done(Error{ErrorCode::kConnectionClosed, "not connected"});
    return;
  }
  if (!isRequest(request)) {
    done(Error{ErrorCode::kBadRequest,
               std::string(messageType(request)) + " is not a request a client sends"});
    return;
  }
  const RequestId id = next_id_++;
  setMessageId(request, id);
  const nlohmann::json j = toJson(request);
  if (auto checked = fromJson(j); !checked) {  // the receiver's checks, before sending
    done(checked.error());
    return;
  }
  std::string line = dumpJson(j);
  if (server_max_line_ > 0 && line.size() > server_max_line_) {
    done(Error{ErrorCode::kLineTooLong,
               std::string(messageType(request)) + " is " + std::to_string(line.size()) +
                   " bytes; the server accepts at most " + std::to_string(server_max_line_)});
    return;
  }
  Pending p{request.index() + kResponseOffset, messageType(request), std::move(done),
            std::make_unique<asio::steady_timer>(strand_)};
  p.timer->expires_after(timeout);
  p.timer->async_wait(
      [self = shared_from_this(), id, timeout, type = p.type](const boost::system::error_code& ec) {
        if (ec) return;
        self->complete(
            id, Error{ErrorCode::kTimeout, "no response to " + std::string(type) + " #" +
                                               std::to_string(id) + " within " + millis(timeout)});
      });
  pending_.emplace(id, std::move(p));
  if (!session_->sendLine(std::move(line))) {
    complete(id, Error{ErrorCode::kConnectionClosed, "the connection is closing"});
  }
}

void ClientConnection::complete(RequestId id, Result<Message> result) {
  const auto it = pending_.find(id);
  if (it == pending_.end()) return;
  Pending p = std::move(it->second);
  pending_.erase(it);
  p.timer->cancel();
  p.done(std::move(result));
}

void ClientConnection::onSessionMessage(nlohmann::json message) {
  last_heard_ = Clock::now();
  auto decoded = fromJson(message);
  if (!decoded) {
    const auto id = requestIdOf(message);
    if (id && pending_.count(*id)) {
      complete(*id, Error{ErrorCode::kBadResponse,
                          "undecodable response: " + describe(decoded.error())});
    }
    return;
  }
  Message& m = decoded.value();
  if (auto* e = std::get_if<ErrorResponse>(&m)) {
    if (!e->id) {
      if (on_notice_) on_notice_(m);
    } else if (pending_.count(*e->id)) {
      complete(*e->id, e->error);
    } else {
      ++late_responses_;
    }
    return;
  }
  if (isNotice(m)) {
    if (on_notice_) on_notice_(m);
    return;
  }
  if (!isResponse(m)) return;  // a server does not send requests; ignore
  if (auto* h = std::get_if<HelloResult>(&m)) {
    server_max_line_ = static_cast<std::size_t>(h->max_line_bytes);
  }
  const RequestId id = *messageId(m);
  const auto it = pending_.find(id);
  if (it == pending_.end()) {
    ++late_responses_;
    return;
  }
  if (m.index() != it->second.expected_index) {
    complete(id, Error{ErrorCode::kBadResponse, "expected a response to " +
                                                    std::string(it->second.type) + ", got " +
                                                    std::string(messageType(m))});
    return;
  }
  complete(id, std::move(m));
}

void ClientConnection::failPending(const Error& error) {
  // In id order, so callers see completions in the order they asked.
  std::vector<RequestId> ids;
  ids.reserve(pending_.size());
  for (const auto& [id, p] : pending_) ids.push_back(id);
  std::sort(ids.begin(), ids.end());
  for (const RequestId id : ids) complete(id, error);
}

void ClientConnection::onSessionClose(const CloseReason& reason) {
  connected_.store(false, std::memory_order_release);
  state_ = State::kIdle;
  session_.reset();
  keepalive_timer_.cancel();
  ping_outstanding_ = false;
  failPending(Error{reason.errorCode(), "the connection ended: " + reason.describe()});
  if (on_close_) on_close_(reason);
}

void ClientConnection::close() {
  asio::dispatch(strand_, [self = shared_from_this()] {
    switch (self->state_) {
      case State::kConnecting:
        self->resolver_.cancel();
        if (self->connecting_socket_) {
          boost::system::error_code ignored;
          self->connecting_socket_->close(ignored);
        }
        self->finishConnect(Error{ErrorCode::kCancelled, "connect cancelled by close()"});
        return;
      case State::kOpen:
        self->state_ = State::kClosing;
        self->connected_.store(false, std::memory_order_release);
        self->keepalive_timer_.cancel();
        self->failPending(Error{ErrorCode::kCancelled, "the connection was closed locally"});
        if (self->session_) self->session_->close(CloseCause::kLocalClose, "closed by the client");
        return;
      default:
        return;
    }
  });
}

void ClientConnection::armKeepalive(Clock::time_point at) {
  keepalive_timer_.expires_at(at);
  keepalive_timer_.async_wait(
      [self = shared_from_this()](const boost::system::error_code& ec) { self->onKeepalive(ec); });
}

void ClientConnection::onKeepalive(const boost::system::error_code& ec) {
  if (ec || state_ != State::kOpen) return;
  const auto now = Clock::now();
  const auto due = last_heard_ + options_.keepalive_interval;
  if (now < due) {
    armKeepalive(due);
    return;
  }
  if (!ping_outstanding_) {
    ping_outstanding_ = true;
    doRequest(Ping{}, options_.request_timeout,
              [self = shared_from_this()](Result<Message>) { self->ping_outstanding_ = false; });
  }
  armKeepalive(now + options_.keepalive_interval);
}

}  // namespace ghostball::protocol
