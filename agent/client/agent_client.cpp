#include "agent/client/agent_client.h"

#include <sstream>

#include <spdlog/spdlog.h>
#include <boost/asio/bind_executor.hpp>
#include <boost/asio/post.hpp>

#include "physics/noise.h"
#include "rules/game.h"

namespace ghostball::agent {

namespace asio = boost::asio;
using protocol::ErrorCode;

std::string formatEvent(const AgentEvent& e) {
  std::ostringstream os;
  switch (e.kind) {
    case AgentEvent::Kind::kConnected:
      os << "event=connected";
      break;
    case AgentEvent::Kind::kRegistered:
      os << "event=registered agent_id=" << e.agent_id;
      break;
    case AgentEvent::Kind::kDisconnected:
      os << "event=disconnected";
      break;
    case AgentEvent::Kind::kSubmitted:
      os << "event=submitted game_id=" << e.game_id << " state_id=" << e.state_id
         << " status=" << e.status << " think_ms=" << e.think_ms
         << " conceded=" << (e.conceded ? 1 : 0);
      break;
    case AgentEvent::Kind::kGameEnded:
      os << "event=game_ended game_id=" << e.game_id << " won=" << (e.won ? 1 : 0)
         << " end_reason=" << static_cast<int>(e.end_reason) << " shots=" << e.shots;
      break;
    case AgentEvent::Kind::kFatal:
      os << "event=fatal";
      break;
  }
  if (!e.message.empty()) os << " message=\"" << e.message << "\"";
  return os.str();
}

std::shared_ptr<AgentClient> AgentClient::create(const asio::any_io_executor& io,
                                                 std::unique_ptr<Player> player,
                                                 AgentClientOptions options) {
  return std::shared_ptr<AgentClient>(new AgentClient(io, std::move(player), std::move(options)));
}

AgentClient::AgentClient(const asio::any_io_executor& io, std::unique_ptr<Player> player,
                         AgentClientOptions options)
    : io_(io),
      player_(std::move(player)),
      options_(std::move(options)),
      conn_(protocol::ClientConnection::create(io, options_.connection)),
      reconnect_timer_(conn_->executor()),
      deadline_timer_(conn_->executor()),
      retry_timer_(conn_->executor()),
      backoff_(options_.backoff_base, options_.backoff_cap),
      error_backoff_(options_.error_backoff_base, options_.error_backoff_cap) {}

AgentClient::~AgentClient() {
  worker_.join();
}

void AgentClient::start() {
  auto self = shared_from_this();
  std::weak_ptr<AgentClient> weak = self;
  conn_->setNoticeHandler([weak](const protocol::Message& m) {
    if (auto s = weak.lock()) s->onNotice(m);
  });
  conn_->setCloseHandler([weak](const protocol::CloseReason& r) {
    auto s = weak.lock();
    if (!s) return;
    s->polling_ = false;
    if (s->job_) s->job_->submitting = false;
    AgentEvent e;
    e.kind = AgentEvent::Kind::kDisconnected;
    e.message = r.describe();
    s->emit(e);
    if (!s->stopping_) s->scheduleReconnect();
  });
  asio::post(conn_->executor(), [self] { self->connect(); });
}

void AgentClient::stop() {
  auto self = shared_from_this();
  asio::post(conn_->executor(), [self] {
    if (self->stopping_) return;
    self->stopping_ = true;
    self->finish(0);
  });
}

void AgentClient::finish(int status) {
  if (finished_) return;
  finished_ = true;
  stopping_ = true;
  reconnect_timer_.cancel();
  deadline_timer_.cancel();
  retry_timer_.cancel();
  conn_->close();
  worker_.stop();
  if (on_stop_) on_stop_(status);
}

void AgentClient::emit(const AgentEvent& e) {
  if (on_event_) on_event_(e);
}

void AgentClient::fatal(const std::string& message) {
  spdlog::error("{}", message);
  AgentEvent e;
  e.kind = AgentEvent::Kind::kFatal;
  e.message = message;
  emit(e);
  finish(3);
}

bool AgentClient::connectionError(const protocol::Error& e) const {
  return e.code == ErrorCode::kConnectionClosed || e.code == ErrorCode::kCancelled ||
         e.code == ErrorCode::kLineTooLong || !conn_->connected();
}

void AgentClient::connect() {
  if (stopping_) return;
  auto self = shared_from_this();
  conn_->connect(options_.host, options_.port, [self](std::optional<protocol::Error> err) {
    if (self->stopping_) return;
    if (err) {
      spdlog::debug("connect to {}:{} failed: {}", self->options_.host, self->options_.port,
                    protocol::describe(*err));
      self->scheduleReconnect();
      return;
    }
    self->onConnected();
  });
}

void AgentClient::scheduleReconnect() {
  if (stopping_) return;
  const auto delay = backoff_.next();
  spdlog::info("reconnecting to {}:{} in {} ms (attempt {})", options_.host, options_.port,
               delay.count(), backoff_.attempts());
  reconnect_timer_.expires_after(delay);
  auto self = shared_from_this();
  reconnect_timer_.async_wait([self](const boost::system::error_code& ec) {
    if (!ec) self->connect();
  });
}

void AgentClient::onConnected() {
  AgentEvent ce;
  ce.kind = AgentEvent::Kind::kConnected;
  emit(ce);
  auto self = shared_from_this();
  protocol::Hello hello;
  hello.client = "ghostball-agent/0.1.0 (" + std::string(player_->name()) + ")";
  conn_->hello(hello, [self](protocol::Result<protocol::HelloResult> r) {
    if (self->stopping_) return;
    if (!r) {
      if (r.error().code == ErrorCode::kVersionMismatch) {
        self->fatal("hello refused: " + protocol::describe(r.error()));
      } else if (!self->connectionError(r.error())) {
        self->conn_->close();  // reconnects from the close handler
      }
      return;
    }
    protocol::RegisterAgent reg;
    reg.name = self->options_.name;
    reg.password = self->options_.password;
    reg.owner = self->options_.owner;
    reg.config = self->options_.config;
    self->conn_->registerAgent(reg, [self](protocol::Result<protocol::RegisterAgentResult> rr) {
      if (self->stopping_) return;
      if (!rr) {
        const ErrorCode c = rr.error().code;
        if (c == ErrorCode::kBadPassword || c == ErrorCode::kBadRequest ||
            c == ErrorCode::kOutOfRange) {
          self->fatal("register_agent refused: " + protocol::describe(rr.error()));
        } else if (!self->connectionError(rr.error())) {
          self->conn_->close();
        }
        return;
      }
      self->backoff_.reset();
      if (self->agent_id_ != rr->agent_id) {
        self->agent_id_ = rr->agent_id;
        AgentEvent e;
        e.kind = AgentEvent::Kind::kRegistered;
        e.agent_id = rr->agent_id;
        self->emit(e);
      }
      spdlog::info("registered as agent {} ({})", rr->agent_id, self->options_.name);
      self->poll();
    });
  });
}

void AgentClient::poll() {
  if (stopping_ || polling_ || !conn_->connected()) return;
  if (job_ && (job_->computing || job_->submitting)) return;  // the job's answer comes first
  polling_ = true;
  protocol::GetShot g;
  g.wait_ms = options_.poll_wait.count();
  auto self = shared_from_this();
  conn_->getShot(g, [self](protocol::Result<protocol::GetShotResult> r) {
    self->polling_ = false;
    if (self->stopping_) return;
    if (!r) {
      if (self->connectionError(r.error())) return;  // the close handler reconnects
      spdlog::warn("get_shot failed: {}", protocol::describe(r.error()));
      self->pollAfterError();
      return;
    }
    self->error_backoff_.reset();
    if (!r->shot) {
      self->poll();
      return;
    }
    self->onPending(*r->shot);
  });
}

void AgentClient::onPending(const protocol::PendingShot& p) {
  if (job_ && job_->game_id == p.game_id && job_->state_id == p.state_id) {
    // The same state again (after a reconnect or a lost response): carry on with it.
    if (job_->answer) {
      submit(*job_->answer);
    } else if (!job_->computing) {
      compute();
    }
    return;
  }
  Job j;
  j.serial = next_serial_++;
  j.game_id = p.game_id;
  j.state_id = p.state_id;
  j.state = p.state;
  j.received = std::chrono::steady_clock::now();
  const physics::Parsed<physics::Noise> noise = physics::parseNoise(p.noise_info);
  j.noise = noise.ok() ? noise.value() : physics::Noise::none();
  // The server's clock at hand-out, kept with a margin; the state carries the same numbers.
  j.state.time_left = p.clocks.time_left;
  j.state.time_left_opp = p.clocks.time_left_opp;
  double budget =
      p.clocks.time_left > 0.0 ? std::max(0.0, p.clocks.time_left - options_.clock_margin) : -1.0;
  if (options_.max_think > 0.0)
    budget = budget < 0.0 ? options_.max_think : std::min(budget, options_.max_think);
  if (budget >= 0.0) {
    j.clock = Clock::in(budget);
  }
  j.clock.time_left = p.clocks.time_left;
  j.clock.time_left_opp = p.clocks.time_left_opp;
  job_ = std::move(j);
  if (rules::isTerminal(job_->state)) {
    spdlog::warn("game {} state {} handed out terminal; skipping", p.game_id, p.state_id);
    job_.reset();
    poll();
    return;
  }
  compute();
}

void AgentClient::compute() {
  Job& j = *job_;
  j.computing = true;
  j.serial = next_serial_++;
  const std::uint64_t serial = j.serial;
  if (j.clock.limited()) {
    deadline_timer_.expires_at(j.clock.deadline);
    auto self = shared_from_this();
    deadline_timer_.async_wait([self, serial](const boost::system::error_code& ec) {
      if (!ec) self->onDeadline(serial);
    });
  }
  // The worker gets copies; the player lives on the worker alone.
  auto self = shared_from_this();
  asio::post(worker_, [self, serial, state = j.state, noise = j.noise, clock = j.clock] {
    rules::GameShot shot;
    try {
      shot = self->player_->decide(state, noise, clock);
    } catch (const std::exception& e) {
      spdlog::error("player failed: {}; conceding", e.what());
      shot = concession();
    }
    asio::post(self->conn_->executor(), [self, serial, shot] { self->onComputed(serial, shot); });
  });
}

void AgentClient::onComputed(std::uint64_t serial, rules::GameShot shot) {
  if (!job_ || job_->serial != serial || !job_->computing) return;  // superseded or conceded
  deadline_timer_.cancel();
  job_->computing = false;
  submit(shot);
}

void AgentClient::onDeadline(std::uint64_t serial) {
  if (!job_ || job_->serial != serial || !job_->computing) return;
  spdlog::warn("game {}: the player is out of time; conceding", job_->game_id);
  job_->computing = false;
  job_->serial = next_serial_++;  // the player's late answer is dropped
  submit(concession());
}

void AgentClient::submit(rules::GameShot shot) {
  Job& j = *job_;
  j.answer = shot;
  if (!conn_->connected()) return;  // resubmitted after the reconnect's get_shot
  j.submitting = true;
  shot.time_spent =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - j.received).count();
  protocol::SubmitShot s;
  s.game_id = j.game_id;
  s.state_id = j.state_id;
  s.shot = shot;
  auto self = shared_from_this();
  conn_->submitShot(s, [self, shot](protocol::Result<protocol::SubmitShotResult> r) {
    self->onSubmitted(shot, std::move(r));
  });
}

void AgentClient::onSubmitted(rules::GameShot shot,
                              protocol::Result<protocol::SubmitShotResult> r) {
  if (!job_) return;
  job_->submitting = false;
  if (stopping_) return;
  const bool conceded = shot.decision == rules::Decision::kConcede;
  AgentEvent e;
  e.kind = AgentEvent::Kind::kSubmitted;
  e.game_id = job_->game_id;
  e.state_id = job_->state_id;
  e.think_ms = shot.time_spent * 1000.0;
  e.conceded = conceded;
  if (!r) {
    const protocol::Error& err = r.error();
    e.status = std::string(protocol::errorCodeName(err.code));
    e.message = err.message;
    emit(e);
    if (connectionError(err)) return;  // keeps the answer; resubmitted after reconnecting
    switch (err.code) {
      case ErrorCode::kTimeout:
        // Unknown whether it arrived: the next get_shot says (same state: resubmit).
        poll();
        return;
      case ErrorCode::kInternalError:
      case ErrorCode::kOverloaded:
      case ErrorCode::kBusy:
        // The server could not take it now; the state may still be pending. Ask again later
        // (get_shot: the same state → the kept answer is resubmitted).
        spdlog::warn("game {} state {}: submit_shot: {}; asking again later", job_->game_id,
                     job_->state_id, protocol::describe(err));
        pollAfterError();
        return;
      case ErrorCode::kBadShotParams:
        if (!conceded) {
          spdlog::warn("game {}: shot refused ({}); conceding", job_->game_id, err.message);
          submit(concession());
          return;
        }
        break;
      default:
        spdlog::warn("game {} state {}: submit_shot: {}", job_->game_id, job_->state_id,
                     protocol::describe(err));
        break;
    }
    finishJob();
    return;
  }
  error_backoff_.reset();
  e.status = std::string(protocol::submitStatusName(r->status));
  emit(e);
  switch (r->status) {
    case protocol::SubmitStatus::kAccepted:
      ++shots_per_game_[job_->game_id];
      finishJob();
      return;
    case protocol::SubmitStatus::kShotImpossibleResubmit:
      job_->answer.reset();
      switch (options_.retry.afterImpossible(++job_->retries)) {
        case RetryAction::kResubmit:
          submit(shot);
          return;
        case RetryAction::kDecideAgain:
          compute();
          return;
        case RetryAction::kConcede:
          submit(concession());
          return;
      }
      return;
    case protocol::SubmitStatus::kTimeExpired:
      spdlog::warn("game {}: lost on time", job_->game_id);
      finishJob();
      return;
  }
}

void AgentClient::pollAfterError() {
  const auto delay = error_backoff_.next();
  auto self = shared_from_this();
  retry_timer_.expires_after(delay);
  retry_timer_.async_wait([self](const boost::system::error_code& ec) {
    if (!ec) self->poll();
  });
}

void AgentClient::finishJob() {
  job_.reset();
  poll();
}

void AgentClient::onNotice(const protocol::Message& m) {
  if (const auto* g = std::get_if<protocol::GameEnded>(&m)) {
    AgentEvent e;
    e.kind = AgentEvent::Kind::kGameEnded;
    e.game_id = g->game_id;
    e.won = g->won;
    e.end_reason = g->end_reason;
    e.shots = shots_per_game_[g->game_id];
    emit(e);
    if (job_ && job_->game_id == g->game_id && !job_->submitting) {
      job_.reset();
      deadline_timer_.cancel();
      poll();
    }
    ++games_ended_;
    if (options_.quit_after_games > 0 && games_ended_ >= options_.quit_after_games) finish(0);
    return;
  }
  if (const auto* err = std::get_if<protocol::ErrorResponse>(&m)) {
    spdlog::warn("server: {}", protocol::describe(err->error));
    return;
  }
  // your_turn: the long poll in flight answers it; start one if none is.
  if (std::holds_alternative<protocol::YourTurn>(m)) poll();
}

}  // namespace ghostball::agent
