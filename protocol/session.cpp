#include "protocol/session.h"

#include <array>
#include <utility>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>

namespace ghostball::protocol {

namespace {

using Clock = std::chrono::steady_clock;

std::atomic<std::uint64_t> g_next_session_id{1};

// Bytes read and thrown away while lingering after a graceful close.
constexpr std::size_t kMaxDrainBytes = 4u << 20;

constexpr std::array<std::string_view, 8> kCauseNames = {
    "peer_closed",   "local_close",        "read_timeout",     "write_timeout",
    "line_too_long", "too_many_bad_lines", "write_queue_full", "io_error",
};

std::string millis(std::chrono::milliseconds ms) {
  return std::to_string(ms.count()) + " ms";
}

}  // namespace

std::string_view closeCauseName(CloseCause cause) {
  return kCauseNames[static_cast<std::size_t>(cause)];
}

ErrorCode CloseReason::errorCode() const {
  switch (cause) {
    case CloseCause::kReadTimeout:
    case CloseCause::kWriteTimeout:
      return ErrorCode::kTimeout;
    case CloseCause::kLineTooLong:
      return ErrorCode::kLineTooLong;
    case CloseCause::kLocalClose:
      return ErrorCode::kCancelled;
    default:
      return ErrorCode::kConnectionClosed;
  }
}

std::string CloseReason::describe() const {
  std::string s(closeCauseName(cause));
  if (!message.empty()) s += ": " + message;
  return s;
}

void SessionHandler::onBadLine(Session& session, const Error& error) {
  session.sendError(std::nullopt, error);
}

std::shared_ptr<Session> Session::create(tcp::socket socket,
                                         std::shared_ptr<SessionHandler> handler,
                                         SessionOptions options) {
  return std::shared_ptr<Session>(
      new Session(std::move(socket), std::move(handler), std::move(options)));
}

Session::Session(tcp::socket socket, std::shared_ptr<SessionHandler> handler,
                 SessionOptions options)
    : socket_(std::move(socket)),
      handler_(std::move(handler)),
      options_(std::move(options)),
      id_(g_next_session_id.fetch_add(1, std::memory_order_relaxed)),
      decoder_(options_.max_line_bytes),
      read_buf_(options_.read_chunk_bytes > 0 ? options_.read_chunk_bytes : 16u << 10),
      read_timeout_(options_.read_timeout),
      read_timer_(socket_.get_executor()),
      write_timer_(socket_.get_executor()) {
  boost::system::error_code ec;
  const auto ep = socket_.remote_endpoint(ec);
  remote_ = ec ? std::string("?") : ep.address().to_string() + ":" + std::to_string(ep.port());
}

Session::~Session() = default;

void Session::start() {
  asio::dispatch(socket_.get_executor(), [self = shared_from_this()] { self->doStart(); });
}

void Session::doStart() {
  if (state_ != State::kIdle) return;
  state_ = State::kOpen;
  open_.store(true, std::memory_order_release);
  if (options_.no_delay) {
    boost::system::error_code ec;
    socket_.set_option(tcp::no_delay(true), ec);  // best effort
  }
  last_line_ = Clock::now();
  if (read_timeout_.count() > 0) armReadTimer(last_line_ + read_timeout_);
  if (auto h = handler_) h->onOpen(*this);
  if (state_ != State::kClosed) doRead();
}

void Session::doRead() {
  socket_.async_read_some(asio::buffer(read_buf_),
                          [self = shared_from_this()](const boost::system::error_code& ec,
                                                      std::size_t n) { self->onRead(ec, n); });
}

void Session::onRead(const boost::system::error_code& ec, std::size_t n) {
  if (state_ == State::kClosed) return;
  stats_.bytes_in += n;
  if (state_ == State::kClosing || state_ == State::kDraining) {
    // No longer reading messages: keep draining so that closing does not reset the connection
    // (which could destroy our last line in the peer's receive buffer).
    drained_bytes_ += n;
    if (ec) {
      peer_eof_ = true;
      if (state_ == State::kDraining) closeNow(std::nullopt);
      return;
    }
    if (drained_bytes_ > kMaxDrainBytes && state_ == State::kDraining) {
      closeNow(std::nullopt);
      return;
    }
    doRead();
    return;
  }
  if (ec) {
    if (ec == asio::error::operation_aborted) return;
    if (ec == asio::error::eof) {
      peer_eof_ = true;
      const std::size_t partial = decoder_.failed() ? 0 : decoder_.pendingBytes();
      beginClose(CloseCause::kPeerClosed,
                 partial > 0 ? "peer closed the connection mid-line (" + std::to_string(partial) +
                                   " bytes unterminated)"
                             : std::string("peer closed the connection"),
                 partial);
      return;
    }
    closeNow(CloseReason{CloseCause::kIoError, "read failed: " + ec.message(), 0});
    return;
  }
  decoder_.feed(std::string_view(read_buf_.data(), n));
  processLines();
  if (state_ == State::kOpen && backpressured()) {
    read_paused_ = true;  // onWrite resumes
    return;
  }
  if (state_ != State::kClosed) doRead();
}

bool Session::backpressured() const {
  return held_ ||
         (options_.pause_reading_above > 0 && queued_bytes_ > options_.pause_reading_above);
}

void Session::holdReading(bool hold) {
  asio::dispatch(socket_.get_executor(), [self = shared_from_this(), hold] {
    self->held_ = hold;
    if (!hold) self->resumeReading();
  });
}

void Session::resumeReading() {
  if (!read_paused_ || state_ != State::kOpen || backpressured()) return;
  read_paused_ = false;
  processLines();  // the lines already received first
  if (state_ == State::kOpen && backpressured()) {
    read_paused_ = true;
    return;
  }
  if (state_ != State::kClosed) doRead();
}

void Session::processLines() {
  std::string_view line;
  Error error;
  while (state_ == State::kOpen && !backpressured()) {
    const auto status = decoder_.next(line, error);
    if (status == LineDecoder::Status::kNeedMore) break;
    if (status == LineDecoder::Status::kError && error.code == ErrorCode::kLineTooLong) {
      ++stats_.bad_lines;
      closeWithErrorNow(error, CloseCause::kLineTooLong);
      break;
    }
    last_line_ = Clock::now();
    ++stats_.lines_in;
    if (status == LineDecoder::Status::kError) {
      badLine(error);
      continue;
    }
    auto parsed = parseJsonLine(line);
    if (!parsed) {
      badLine(parsed.error());
      continue;
    }
    bad_lines_in_a_row_ = 0;
    auto h = handler_;  // keeps the handler alive through its own callback
    h->onMessage(*this, std::move(parsed).value());
  }
}

void Session::badLine(const Error& error) {
  ++stats_.bad_lines;
  if (++bad_lines_in_a_row_ >= options_.max_bad_lines) {
    Error e = error;
    e.message += " (" + std::to_string(bad_lines_in_a_row_) + " bad lines in a row; closing)";
    closeWithErrorNow(e, CloseCause::kTooManyBadLines);
    return;
  }
  auto h = handler_;
  h->onBadLine(*this, error);
}

bool Session::send(const nlohmann::json& message) {
  if (!isOpen()) return false;
  return sendLine(dumpJson(message));
}

bool Session::sendLine(std::string payload) {
  if (!isOpen()) return false;
  if (payload.find('\n') != std::string::npos) return false;
  payload.push_back('\n');
  asio::dispatch(socket_.get_executor(),
                 [self = shared_from_this(), framed = std::move(payload)]() mutable {
                   if (self->state_ == State::kOpen) self->enqueue(std::move(framed));
                 });
  return true;
}

bool Session::sendError(std::optional<RequestId> id, const Error& error) {
  return sendLine(errorLine(id, error));
}

void Session::enqueue(std::string framed) {
  if (queued_bytes_ + framed.size() > options_.max_write_queue_bytes) {
    closeNow(CloseReason{CloseCause::kWriteQueueFull,
                         "more than " + std::to_string(options_.max_write_queue_bytes) +
                             " bytes queued for a peer that does not read",
                         0});
    return;
  }
  queued_bytes_ += framed.size();
  queue_.push_back(std::move(framed));
  if (!writing_) startWrite();
}

void Session::startWrite() {
  writing_ = true;
  inflight_.swap(queue_);
  buffers_.clear();
  buffers_.reserve(inflight_.size());
  for (const auto& s : inflight_) buffers_.push_back(asio::buffer(s));
  write_deadline_ = Clock::now() + options_.write_timeout;
  if (!write_timer_armed_ && options_.write_timeout.count() > 0) {
    write_timer_armed_ = true;
    write_timer_.expires_at(write_deadline_);
    write_timer_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
      self->onWriteTimer(ec);
    });
  }
  asio::async_write(
      socket_, buffers_,
      [self = shared_from_this()](const boost::system::error_code& ec, std::size_t n) {
        self->stats_.bytes_out += n;
        self->onWrite(ec);
      });
}

void Session::onWrite(const boost::system::error_code& ec) {
  writing_ = false;
  if (state_ == State::kClosed) {
    inflight_.clear();
    return;
  }
  if (ec) {
    closeNow(CloseReason{CloseCause::kIoError, "write failed: " + ec.message(), 0});
    return;
  }
  stats_.lines_out += inflight_.size();
  for (const auto& s : inflight_) queued_bytes_ -= s.size();
  inflight_.clear();
  buffers_.clear();
  if (!queue_.empty()) {
    startWrite();
  } else if (state_ == State::kClosing) {
    finishFlush();
    return;
  }
  resumeReading();
}

void Session::onWriteTimer(const boost::system::error_code& ec) {
  write_timer_armed_ = false;
  if (ec == asio::error::operation_aborted || state_ == State::kClosed) return;
  if (!writing_) return;  // idle: the next write re-arms
  if (Clock::now() >= write_deadline_) {
    closeNow(CloseReason{CloseCause::kWriteTimeout,
                         "a write did not complete within " + millis(options_.write_timeout), 0});
    return;
  }
  write_timer_armed_ = true;
  write_timer_.expires_at(write_deadline_);
  write_timer_.async_wait(
      [self = shared_from_this()](const boost::system::error_code& e) { self->onWriteTimer(e); });
}

void Session::armReadTimer(Clock::time_point at) {
  // expires_at cancels a pending wait; its handler sees operation_aborted and does nothing.
  read_timer_armed_ = true;
  read_timer_at_ = at;
  read_timer_.expires_at(at);
  read_timer_.async_wait(
      [self = shared_from_this()](const boost::system::error_code& ec) { self->onReadTimer(ec); });
}

void Session::onReadTimer(const boost::system::error_code& ec) {
  if (ec == asio::error::operation_aborted) return;
  read_timer_armed_ = false;
  switch (state_) {
    case State::kDraining:
      closeNow(std::nullopt);  // linger over
      return;
    case State::kOpen:
      break;
    default:
      return;  // closing: the write deadline governs; closed: nothing to do
  }
  if (read_timeout_.count() <= 0) return;
  const auto deadline = last_line_ + read_timeout_;
  if (Clock::now() >= deadline) {
    closeWithErrorNow(
        Error{ErrorCode::kTimeout, "no complete line received within " + millis(read_timeout_)},
        CloseCause::kReadTimeout);
    return;
  }
  armReadTimer(deadline);  // lines arrived since the timer was set: wait for the new deadline
}

void Session::setReadTimeout(std::chrono::milliseconds timeout) {
  asio::dispatch(socket_.get_executor(), [self = shared_from_this(), timeout] {
    if (self->state_ != State::kOpen) return;
    self->read_timeout_ = timeout;
    if (timeout.count() <= 0) return;
    const auto deadline = self->last_line_ + timeout;
    if (!self->read_timer_armed_ || deadline < self->read_timer_at_) self->armReadTimer(deadline);
  });
}

void Session::close(CloseCause cause, std::string message) {
  asio::dispatch(socket_.get_executor(),
                 [self = shared_from_this(), cause, m = std::move(message)]() mutable {
                   self->beginClose(cause, std::move(m));
                 });
}

void Session::closeWithError(const Error& error, CloseCause cause) {
  asio::dispatch(socket_.get_executor(), [self = shared_from_this(), error, cause] {
    self->closeWithErrorNow(error, cause);
  });
}

void Session::abort(std::string message) {
  asio::dispatch(socket_.get_executor(),
                 [self = shared_from_this(), m = std::move(message)]() mutable {
                   self->closeNow(CloseReason{CloseCause::kLocalClose, std::move(m), 0});
                 });
}

void Session::closeWithErrorNow(const Error& error, CloseCause cause) {
  if (state_ != State::kOpen) return;
  enqueue(errorLine(std::nullopt, error) + '\n');
  beginClose(cause, describe(error));
}

void Session::beginClose(CloseCause cause, std::string message, std::size_t partial) {
  if (state_ != State::kOpen && state_ != State::kIdle) return;
  reason_ = CloseReason{cause, std::move(message), partial};
  if (state_ == State::kIdle) {
    closeNow(std::nullopt);
    return;
  }
  state_ = State::kClosing;
  open_.store(false, std::memory_order_release);
  if (!writing_ && queue_.empty()) finishFlush();
}

void Session::finishFlush() {
  if (peer_eof_) {
    closeNow(std::nullopt);
    return;
  }
  boost::system::error_code ec;
  socket_.shutdown(tcp::socket::shutdown_send, ec);  // FIN: the peer reads our last line, then EOF
  if (ec || options_.linger.count() <= 0) {
    closeNow(std::nullopt);
    return;
  }
  state_ = State::kDraining;
  armReadTimer(Clock::now() + options_.linger);
}

void Session::closeNow(std::optional<CloseReason> reason) {
  if (state_ == State::kClosed) return;
  state_ = State::kClosed;
  open_.store(false, std::memory_order_release);
  // A graceful close already in progress keeps its (root) cause.
  if (!reason_) reason_ = reason ? std::move(*reason) : CloseReason{};
  boost::system::error_code ec;
  read_timer_.cancel();
  write_timer_.cancel();
  socket_.shutdown(tcp::socket::shutdown_both, ec);
  socket_.close(ec);
  queue_.clear();
  // Posted, so onClose never runs inside another callback of the same handler.
  asio::post(socket_.get_executor(),
             [self = shared_from_this(), h = std::move(handler_), r = *reason_] {
               if (h) h->onClose(*self, r);
             });
}

SessionStats Session::stats() const {
  return stats_;
}

}  // namespace ghostball::protocol
