#include "tests/support/bot.h"

#include <boost/asio/post.hpp>

#include "physics/constants.h"
#include "rules/game.h"

namespace ghostball::server {

using namespace ghostball::protocol;
using SteadyClock = std::chrono::steady_clock;

rules::GameShot randomShot(const rules::GameState& state, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  rules::GameShot s;
  s.ball = physics::kUnknownBall;
  s.pocket = physics::Pocket::kUnknown;
  if (rules::isDecisionAllowed(state)) {
    s.decision = rules::Decision::kKeepShooting;  // legal in both 8-ball decision turn types
    return s;
  }
  const double r = physics::kBallRadius;
  if (rules::isPositionRequired(state)) {
    const bool behind = state.turn_type != rules::TurnType::kBallInHand;
    s.cue_x = r + u(rng) * (physics::kTableWidth - 2 * r);
    const double y0 = behind ? physics::kHeadStringY + 0.001 : r;
    s.cue_y = y0 + u(rng) * (physics::kTableLength - r - y0);
  }
  s.params.a = 0.0;
  s.params.b = 0.0;
  s.params.theta = 5.0 + 20.0 * u(rng);
  s.params.phi = 360.0 * u(rng);
  s.params.v = state.turn_type == rules::TurnType::kBreak ? 4.0 + 2.0 * u(rng) : 0.5 + 3.5 * u(rng);
  return s;
}

std::shared_ptr<Bot> Bot::create(const boost::asio::any_io_executor& executor, BotOptions options) {
  return std::shared_ptr<Bot>(new Bot(executor, std::move(options)));
}

Bot::Bot(const boost::asio::any_io_executor& executor, BotOptions options)
    : options_(std::move(options)),
      conn_(ClientConnection::create(executor)),
      retry_timer_(conn_->executor()),
      backoff_(std::chrono::milliseconds(20), std::chrono::milliseconds(500), options_.seed),
      rng_(options_.seed) {}

void Bot::start() {
  std::weak_ptr<Bot> weak = shared_from_this();
  conn_->setNoticeHandler([weak](const Message& m) {
    auto self = weak.lock();
    if (!self) return;
    if (const auto* e = std::get_if<GameEnded>(&m)) {
      std::lock_guard<std::mutex> lock(self->mu_);
      self->stats_.games_ended++;
      if (e->won) self->stats_.games_won++;
    }
  });
  conn_->setCloseHandler([weak](const CloseReason&) {
    if (auto self = weak.lock()) self->retry();
  });
  boost::asio::post(conn_->executor(), [self = shared_from_this()] { self->connect(); });
}

void Bot::stop() {
  stopped_ = true;
  boost::asio::post(conn_->executor(), [self = shared_from_this()] {
    self->retry_timer_.cancel();
    self->conn_->close();
  });
}

BotStats Bot::stats() const {
  std::lock_guard<std::mutex> lock(mu_);
  return stats_;
}

void Bot::retry() {
  ++generation_;
  if (stopped_ || !options_.reconnect) return;
  retry_timer_.expires_after(backoff_.next());
  retry_timer_.async_wait([self = shared_from_this()](const boost::system::error_code& e) {
    if (!e && !self->stopped_) self->connect();
  });
}

void Bot::connect() {
  if (stopped_) return;
  auto self = shared_from_this();
  conn_->connect(options_.host, options_.port, [self](std::optional<Error> e) {
    if (e) {
      self->retry();
      return;
    }
    self->conn_->hello(Hello{}, [self](Result<HelloResult> h) {
      if (!h) return self->conn_->close();
      RegisterAgent reg;
      reg.name = self->options_.name;
      reg.password = self->options_.password;
      self->conn_->registerAgent(reg, [self](Result<RegisterAgentResult> r) {
        if (!r) {
          std::lock_guard<std::mutex> lock(self->mu_);
          self->stats_.errors++;
          // A wrong password does not get better by retrying; anything else (overloaded: the
          // server's login guard) may: the close handler reconnects with backoff.
          if (r.error().code == ErrorCode::kBadPassword) self->stopped_ = true;
          self->conn_->close();
          return;
        }
        self->backoff_.reset();
        {
          std::lock_guard<std::mutex> lock(self->mu_);
          self->stats_.agent_id = r->agent_id;
          self->stats_.connects++;
        }
        self->getShot();
      });
    });
  });
}

void Bot::getShot() {
  if (stopped_) return;
  auto self = shared_from_this();
  const auto asked = SteadyClock::now();
  const auto gen = generation_;
  conn_->getShot(GetShot{0, options_.wait_ms}, [self, asked, gen](Result<GetShotResult> r) {
    if (gen != self->generation_ || self->stopped_) return;
    if (!r) {
      if (r.error().code == ErrorCode::kConnectionClosed || r.error().code == ErrorCode::kCancelled)
        return;
      std::lock_guard<std::mutex> lock(self->mu_);
      self->stats_.errors++;
    }
    if (!r || !r->shot) return self->getShot();
    // "Immediate": the state was pending when asked (not a long poll that waited).
    const bool immediate = SteadyClock::now() - asked < std::chrono::milliseconds(5);
    self->play(*r->shot, asked, immediate);
  });
}

void Bot::play(const PendingShot& p, SteadyClock::time_point asked, bool immediate) {
  switch (options_.behaviour) {
    case BotBehaviour::kSilent:
      return;  // never answers; the keep-alive pings hold the connection
    case BotBehaviour::kDisconnect:
      stopped_ = true;
      conn_->close();
      return;
    case BotBehaviour::kConceder: {
      rules::GameShot s;
      s.decision = rules::Decision::kConcede;
      return submit(p, s, asked, immediate);
    }
    case BotBehaviour::kRandom:
      return submit(p, randomShot(p.state, rng_), asked, immediate);
  }
}

void Bot::submit(const PendingShot& p, rules::GameShot shot, SteadyClock::time_point t0,
                 bool immediate) {
  auto self = shared_from_this();
  SubmitShot req;
  req.game_id = p.game_id;
  req.state_id = p.state_id;
  req.shot = shot;
  const auto gen = generation_;
  conn_->submitShot(req, [self, p, t0, immediate, gen](Result<SubmitShotResult> r) {
    if (gen != self->generation_ || self->stopped_) return;
    {
      std::lock_guard<std::mutex> lock(self->mu_);
      self->stats_.submissions++;
      if (!r) self->stats_.errors++;
      if (r && r->status == SubmitStatus::kShotImpossibleResubmit) self->stats_.impossible++;
      if (r && r->status == SubmitStatus::kAccepted && immediate)
        self->stats_.turn_us.push_back(
            std::chrono::duration<double, std::micro>(SteadyClock::now() - t0).count());
    }
    if (!r &&
        (r.error().code == ErrorCode::kConnectionClosed || r.error().code == ErrorCode::kCancelled))
      return;
    if (r && r->status == SubmitStatus::kShotImpossibleResubmit)
      return self->submit(p, randomShot(p.state, self->rng_), SteadyClock::now(), false);
    self->getShot();
  });
}

}  // namespace ghostball::server
