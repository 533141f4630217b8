#include "server-sim/server.h"

#include "server-sim/server_internal.h"

#include <algorithm>
#include <functional>
#include <future>
#include <stdexcept>
#include <utility>

#include <sodium.h>
#include <spdlog/spdlog.h>
#include <boost/asio/post.hpp>

#include "physics/rng.h"
#include "physics/simulator.h"
#include "protocol/state_json.h"
#include "rules/game.h"
#include "rules/game_codec.h"
#include "rules/names.h"
#include "server-sim/credentials.h"

namespace ghostball::server {

// ---------------------------------------------------------------------------------------------

Server::Server(ServerOptions options) : options_(std::move(options)) {}

Server::~Server() {
  stop();
}

std::optional<Error> Server::start() {
  if (started_) return Error{ErrorCode::kBusy, "server already started"};
  if (options_.admin_token.empty()) options_.admin_token = newAdminToken();
  try {
    Db::checkWritable(options_.db_path);
    store_ = std::make_unique<GameStore>(options_.db_path);
    // A records file the server cannot write is reported now, not at the first game's end.
    store_->db().probeWrite();
    admin_store_ = std::make_unique<GameStore>(options_.db_path);
  } catch (const std::exception& e) {
    store_.reset();
    return Error{ErrorCode::kInternalError, e.what()};
  }
  pool_ = std::make_unique<asio::thread_pool>(std::max(1, options_.workers));
  login_ = std::make_unique<LoginGuard>(options_.login);
  admin_queue_ = std::make_unique<WorkQueue>(1, options_.admin_queue);
  limits_ = protocol::ConnectionLimits::create(options_.connections);
  work_.emplace(asio::make_work_guard(io_));
  {
    std::lock_guard<std::mutex> lock(mu_);
    try {
      recover();
    } catch (const std::exception& e) {
      return Error{ErrorCode::kInternalError, std::string("recovery failed: ") + e.what()};
    }
  }
  boost::system::error_code ec;
  const auto address = asio::ip::make_address(options_.host, ec);
  if (ec) return Error{ErrorCode::kConnectFailed, "bad address " + options_.host};
  auto listener = protocol::Listener::create(
      io_, protocol::tcp::endpoint(address, options_.port), options_.session,
      [this](const protocol::tcp::endpoint& remote) -> std::shared_ptr<protocol::SessionHandler> {
        if (stopping_.load()) return nullptr;
        if (penalized(remote.address().to_string())) return nullptr;
        protocol::ConnectionLimits::Verdict why{};
        auto slot = limits_->admit(remote.address().to_string(), &why);
        if (!slot) {
          spdlog::warn("refused a connection from {}: {}", remote.address().to_string(),
                       why == protocol::ConnectionLimits::Verdict::kAddressFull
                           ? "the address has its share of connections"
                           : "the server has its maximum of connections");
          return nullptr;
        }
        auto h = std::make_shared<ConnHandler>(*this);
        h->slot_ = std::move(slot);
        std::lock_guard<std::mutex> lock(mu_);
        conns_.insert(h);
        return h;
      });
  if (!listener) return listener.error();
  listener_ = listener.value();
  port_ = listener_->localEndpoint().port();
  listener_->start();
  poll_timer_ = std::make_unique<asio::steady_timer>(io_);
  auto schedule = std::make_shared<std::function<void()>>();
  *schedule = [this, schedule] {
    poll_timer_->expires_after(options_.db_poll);
    poll_timer_->async_wait([this, schedule](const boost::system::error_code& e) {
      if (e || stopping_.load()) return;
      asio::post(*pool_, [this, schedule] {
        {
          std::lock_guard<std::mutex> lock(mu_);
          try {
            pickUpScheduled();
          } catch (const std::exception& ex) {
            spdlog::error("picking up scheduled matches: {}", ex.what());
          }
        }
        asio::post(io_, *schedule);
      });
    });
  };
  asio::post(io_, *schedule);
  io_thread_ = std::thread([this] { io_.run(); });
  started_ = true;
  spdlog::info("ghostball-server listening on {}:{} (db {})", options_.host, port_,
               options_.db_path);
  return std::nullopt;
}

void Server::stop() {
  if (!started_ || stopping_.exchange(true)) return;
  if (listener_) listener_->stop();
  std::vector<std::shared_ptr<protocol::Session>> sessions;
  {
    std::lock_guard<std::mutex> lock(mu_);
    for (const auto& c : conns_)
      if (auto s = c->session()) sessions.push_back(std::move(s));
  }
  for (auto& s : sessions)
    s->closeWithError(Error{ErrorCode::kShuttingDown, "server stopping; reconnect later"});
  // Queued password checks and admin commands are dropped (answered shutting_down), not run.
  login_->stop();
  admin_queue_->stop();
  pool_->join();
  asio::post(io_, [this] {
    std::lock_guard<std::mutex> lock(mu_);
    if (poll_timer_) poll_timer_->cancel();
    for (auto& [id, g] : games_)
      if (g->timer) g->timer->cancel();
    for (auto& [id, a] : agents_)
      for (auto& w : a.waiters) w.timer->cancel();
  });
  // Give the shutting_down lines a moment to flush, then stop.
  asio::steady_timer t(io_);
  t.expires_after(std::chrono::milliseconds(50));
  std::promise<void> flushed;
  t.async_wait([&](const boost::system::error_code&) { flushed.set_value(); });
  flushed.get_future().wait_for(std::chrono::seconds(2));
  work_.reset();
  io_.stop();
  if (io_thread_.joinable()) io_thread_.join();
  {
    std::lock_guard<std::mutex> lock(mu_);
    games_.clear();
    agents_.clear();
    conns_.clear();
  }
  listener_.reset();
  poll_timer_.reset();
  admin_store_.reset();
  store_.reset();
  spdlog::info("ghostball-server stopped");
}

void Server::penalize(const std::string& address) {
  const auto now = Clock::now();
  std::lock_guard<std::mutex> lock(penalty_mu_);
  if (penalty_until_.size() >= 4096)  // many addresses: forget the ones whose time is up
    std::erase_if(penalty_until_, [&](const auto& kv) { return kv.second <= now; });
  penalty_until_[address] = now + kAbusePenalty;
}

bool Server::penalized(const std::string& address) {
  std::lock_guard<std::mutex> lock(penalty_mu_);
  const auto it = penalty_until_.find(address);
  if (it == penalty_until_.end()) return false;
  if (it->second > Clock::now()) return true;
  penalty_until_.erase(it);
  return false;
}

bool Server::isAdminToken(const std::string& token) const {
  const std::string& mine = options_.admin_token;
  return !mine.empty() && token.size() == mine.size() &&
         sodium_memcmp(token.data(), mine.data(), mine.size()) == 0;
}

std::size_t Server::activeGames() {
  std::lock_guard<std::mutex> lock(mu_);
  return games_.size();
}

// ---------------------------------------------------------------------------------------------
// Matches and games (mu_ held)

namespace {
// How soon a transition whose record failed (a full disk) is tried again.
constexpr std::chrono::seconds kFaultRetry{1};
}  // namespace

void Server::recover() {
  for (auto id : store_->matchIds("running")) startMatch(id);
  pickUpScheduled();
}

// In batches: a huge tournament scheduled at once must not hold the games' lock for long.
void Server::pickUpScheduled() {
  const auto ids = store_->matchIds("scheduled");
  const std::size_t n = std::min(ids.size(), std::max<std::size_t>(1, options_.pickup_batch));
  for (std::size_t i = 0; i < n; ++i) startMatch(ids[i]);
}

// Loads a scheduled or running match and makes sure its current game is in play.
void Server::startMatch(std::int64_t match_id) {
  if (matches_.count(match_id)) return;
  auto stored = store_->loadMatch(match_id);
  if (!stored) return;
  LiveMatch match;
  static_cast<MatchSetup&>(match) = stored->setup;
  match.games_done = stored->games_done;
  std::vector<std::unique_ptr<LiveGame>> games;
  std::size_t resumed = 0;  // games[0 .. resumed) were in play; any other is new
  bool finished = false;
  {
    Db::Tx tx = store_->transaction();
    if (stored->status == "scheduled") store_->markMatchRunning(match_id);
    // An unfinished game resumes from its last recorded state, with the recorded clocks.
    for (GameInPlay& play : store_->gamesInPlay(match_id)) {
      auto rt = std::make_unique<LiveGame>();
      static_cast<GameInPlay&>(*rt) = std::move(play);  // ready, clock running, at announce()
      games.push_back(std::move(rt));
    }
    resumed = games.size();
    if (games.empty()) {
      if (match.games_done < match.games) {
        games.push_back(writeNewGame(match, match.games_done));
      } else {
        store_->markMatchFinished(match_id);
        finished = true;
      }
    }
    tx.commit();
  }
  if (stored->status == "scheduled") {
    const MatchSetup& m = stored->setup;
    spdlog::info(
        "match {} start: agent {} vs agent {}, {} games of {}-ball, {} rules, clock {} s, {}",
        match_id, m.agent[0], m.agent[1], m.games, rules::gameTypeName(m.game),
        rules::rulesetName(m.ruleset), m.clock, matchModeName(m.mode));
  }
  if (finished) return;
  matches_[match_id] = match;
  for (std::size_t i = 0; i < games.size(); ++i) {
    auto& g = games[i];
    if (i >= resumed)
      spdlog::info("game {} start: match {} game {}/{}, agent {} breaks against agent {}", g->id,
                   match_id, g->game_no + 1, match.games, g->player[0], g->player[1]);
    else
      spdlog::info("game {} resumed at state {} (clocks {} / {})", g->id, g->state_id,
                   g->state.time_left, g->state.time_left_opp);
    LiveGame& live = *g;
    games_[g->id] = std::move(g);
    announce(live);
  }
}

// Records the match's game `game_no` and its first state; memory is the caller's to update.
std::unique_ptr<Server::LiveGame> Server::writeNewGame(const LiveMatch& m, int game_no) {
  const NewGame fresh = newGame(m, game_no);
  auto g = std::make_unique<LiveGame>();
  g->match_id = m.id;
  g->game_no = game_no;
  g->player[0] = fresh.player[0];
  g->player[1] = fresh.player[1];
  g->state = fresh.state;
  g->id = store_->insertGame(m.id, fresh);
  g->seq = 0;
  g->state_id = store_->insertState(*g);
  g->attempts = 0;  // not ready until announce(), after the commit
  return g;
}

// Records a game's end and what follows it (the match's next game, or the match's end).
Server::EndPlan Server::writeEnd(const GameInPlay& g, const GameOver& over) {
  EndPlan plan;
  store_->finishGame(g.id, over);
  plan.notices = endedNotices(g, over);
  auto it = matches_.find(g.match_id);
  if (it == matches_.end()) return plan;
  const LiveMatch& m = it->second;
  if (m.games_done + 1 < m.games) {
    plan.next = writeNewGame(m, m.games_done + 1);
  } else {
    store_->markMatchFinished(m.id);
    plan.match_finished = true;
  }
  return plan;
}

// After the commit of writeEnd's transaction: the game leaves memory, the next one enters, the
// agents are told (an agent is never told of an end that a crash could still lose).
void Server::applyEnd(std::int64_t game_id, const GameOver& over, EndPlan plan) {
  spdlog::info("game {} end: winner {}, end reason {} ({})", game_id,
               over.winner ? std::to_string(*over.winner) : std::string("none"),
               static_cast<int>(over.reason), rules::endReasonName(over.reason));
  auto git = games_.find(game_id);
  if (git == games_.end()) return;
  const auto match_id = git->second->match_id;
  if (git->second->timer) git->second->timer->cancel();
  games_.erase(git);
  LiveGame* next = nullptr;
  if (auto it = matches_.find(match_id); it != matches_.end()) {
    LiveMatch& m = it->second;
    ++m.games_done;
    if (plan.next) {
      next = plan.next.get();
      spdlog::info("game {} start: match {} game {}/{}, agent {} breaks against agent {}", next->id,
                   m.id, next->game_no + 1, m.games, next->player[0], next->player[1]);
      games_[next->id] = std::move(plan.next);
    }
    if (plan.match_finished) {
      spdlog::info("match {} end: {} games played", match_id, m.games_done);
      matches_.erase(it);
    }
  }
  for (const auto& [agent, notice] : plan.notices) {
    auto a = agents_.find(agent);
    if (a == agents_.end()) continue;
    for (auto* c : a->second.conns) c->send(notice);
  }
  if (next != nullptr) announce(*next);
}

void Server::markReady(LiveGame& g) {
  if (g.ready) return;
  g.ready = true;
  g.ready_at = Clock::now();
}

// Collecting starts nothing (the clock runs from readiness); it only turns the pending deadline
// from "crashed, never collected" into "lost on time".
void Server::collect(LiveGame& g) {
  markReady(g);  // normally done by announce(); never a clock from the epoch
  if (g.handed_out) return;
  g.handed_out = true;
  armTimer(g);
}

protocol::PendingShot Server::handOut(LiveGame& g) {
  collect(g);
  protocol::PendingShot p;
  p.game_id = g.id;
  p.state_id = g.state_id;
  p.state_info = rules::formatGameState(g.state);
  p.noise_info = physics::formatNoise(noiseFor(matches_.at(g.match_id), g));
  p.state = g.state;
  const double elapsed = secondsSince(g.ready_at);
  p.clocks.time_left = g.state.time_left != 0.0 ? g.state.time_left - elapsed : 0.0;
  p.clocks.time_left_opp = g.state.time_left_opp;
  return p;
}

Server::LiveGame* Server::pendingFor(std::int64_t agent_id) {
  LiveGame* best = nullptr;
  for (auto& [id, g] : games_) {
    if (g->in_flight || g->toMove() != agent_id || rules::isTerminal(g->state)) continue;
    // A state already handed out first (the agent is on it), then the oldest.
    if (best == nullptr || (g->handed_out && !best->handed_out) ||
        (g->handed_out == best->handed_out && g->ready_at < best->ready_at))
      best = g.get();
  }
  return best;
}

void Server::announce(LiveGame& g) {
  markReady(g);
  armTimer(g);
  auto& a = agents_[g.toMove()];
  while (!a.waiters.empty()) {
    Waiter w = std::move(a.waiters.front());
    a.waiters.erase(a.waiters.begin());
    w.timer->cancel();
    auto conn = w.conn.lock();
    if (!conn || !conn->session()) continue;
    conn->long_poll_ = false;
    conn->send(protocol::GetShotResult{w.request_id, handOut(g)});
    return;
  }
  for (auto* c : a.conns) c->send(protocol::YourTurn{g.id, g.state_id});
}

void Server::armTimer(LiveGame& g) {
  if (!g.timer) g.timer = std::make_unique<asio::steady_timer>(io_);
  const double clock = g.state.time_left;
  Clock::time_point at;
  if (g.handed_out) {
    if (clock == 0.0) {
      g.timer->cancel();
      return;
    }
    at = g.ready_at + std::chrono::duration_cast<Clock::duration>(
                          std::chrono::duration<double>(std::max(0.0, clock) + 0.02));
  } else {
    at = g.ready_at +
         std::chrono::duration_cast<Clock::duration>(
             std::chrono::duration<double>(std::max(0.0, clock))) +
         options_.unclaimed_grace;
  }
  g.timer->expires_at(at);
  g.timer->async_wait([this, gid = g.id, sid = g.state_id](const boost::system::error_code& e) {
    if (e || stopping_.load()) return;
    asio::post(*pool_, [this, gid, sid] { onDeadline(gid, sid); });
  });
}

void Server::onDeadline(std::int64_t game_id, std::int64_t state_id) {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = games_.find(game_id);
  if (it == games_.end()) return;
  LiveGame& g = *it->second;
  if (g.state_id != state_id || g.in_flight) return;  // moved on, or the submission decides
  const PendingClock clock{g.handed_out, secondsSince(g.ready_at)};
  const auto over =
      deadlinePassed(g, clock, std::chrono::duration<double>(options_.unclaimed_grace).count());
  if (!over) {
    armTimer(g);
    return;
  }
  spdlog::info("game {} state {}: agent {} {}", game_id, state_id, g.toMove(),
               over->reason == rules::EndReason::kTime ? "lost on time"
                                                       : "never collected its state (crashed)");
  EndPlan plan;
  try {
    Db::Tx tx = store_->transaction();
    plan = writeEnd(g, *over);
    tx.commit();
  } catch (const std::exception& e) {
    spdlog::error("game {}: recording a timeout failed: {}; retrying", game_id, e.what());
    retryDeadline(g);
    return;
  }
  applyEnd(game_id, *over, std::move(plan));
}

void Server::retryDeadline(LiveGame& g) {
  if (!g.timer) g.timer = std::make_unique<asio::steady_timer>(io_);
  g.timer->expires_after(kFaultRetry);
  g.timer->async_wait([this, gid = g.id, sid = g.state_id](const boost::system::error_code& e) {
    if (e || stopping_.load()) return;
    asio::post(*pool_, [this, gid, sid] { onDeadline(gid, sid); });
  });
}

void Server::dropConn(ConnHandler* conn, std::int64_t agent_id) {
  std::lock_guard<std::mutex> lock(mu_);
  if (agent_id != 0) {
    auto a = agents_.find(agent_id);
    if (a != agents_.end()) {
      a->second.conns.erase(conn);
      auto& w = a->second.waiters;
      for (auto& x : w)
        if (x.conn.lock().get() == conn) x.timer->cancel();
      w.erase(std::remove_if(w.begin(), w.end(),
                             [&](const Waiter& x) {
                               auto c = x.conn.lock();
                               return !c || c.get() == conn;
                             }),
              w.end());
    }
  }
  for (auto it = conns_.begin(); it != conns_.end(); ++it) {
    if (it->get() == conn) {
      conns_.erase(it);
      break;
    }
  }
}

}  // namespace ghostball::server
