// The server's request handling: register_agent (password checks on the login guard's own pool,
// never the game workers), get_shot with its long polls, and submit_shot (checks, then the
// match engine's step on the pool, recorded before memory changes).
#include "server-sim/server.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "physics/simulator.h"
#include "server-sim/password.h"
#include "server-sim/server_internal.h"

namespace ghostball::server {

// ---------------------------------------------------------------------------------------------
// Requests

namespace {
std::string agentKey(const std::string& name, const std::string& config) {
  return name + '\n' + config;
}
}  // namespace

bool Server::loginRefused(const std::string& address, const std::string& name,
                          const std::string& config) {
  return login_ && login_->refusedFor(address, agentKey(name, config)).has_value();
}

void Server::loginAgent(const protocol::RegisterAgent& request, const std::string& address,
                        std::function<void(Result<std::int64_t>)> done) {
  if (stopping_.load()) return done(Error{ErrorCode::kShuttingDown, "server stopping"});
  if (auto e = protocol::validate(request)) return done(*e);
  // Refused without hashing while the address or the agent is backing off from a failure.
  const std::string agent_key = agentKey(request.name, request.config);
  if (const auto wait = login_->begin(address, agent_key)) {
    return done(Error{ErrorCode::kOverloaded,
                      wait->count() == 0 ? std::string("a login of this agent or address is "
                                                       "being checked; retry")
                                         : "too many failed logins; retry in " +
                                               std::to_string(wait->count()) + " ms"});
  }
  // `done` is shared by the check and the drop path; exactly one of them runs.
  auto answer = std::make_shared<std::function<void(Result<std::int64_t>)>>(std::move(done));
  auto check = [this, answer, address, agent_key, req = request] {
    try {
      std::optional<AgentLogin> login;
      {
        std::lock_guard<std::mutex> lock(mu_);
        login = store_->agentLogin(req.name, req.config);
      }
      std::optional<std::int64_t> id;
      std::optional<std::string> hash;
      if (login) {
        // Nobody claims an agent: one without a password (scheduled by a build before issue 15)
        // waits for the operator to give it one.
        if (!login->pwhash) {
          login_->abandoned(address, agent_key);  // nothing was checked
          return (*answer)(
              Error{ErrorCode::kBadPassword, "Bad password: agent " + std::to_string(login->id) +
                                                 " has no password yet; the operator sets one with "
                                                 "`ghostball-server add-agent --reset`"});
        }
        id = login->id;
        hash = login->pwhash;
      } else {
        const std::string h = hashPassword(req.password, options_.kdf);
        std::lock_guard<std::mutex> lock(mu_);
        store_->insertAgentIfNew(req.name, req.config, req.owner, h);
        // Whoever won a race to create the agent (another registration, an operator's
        // create-match), this one must match its password.
        const auto created = store_->agentLogin(req.name, req.config);
        if (!created) throw std::runtime_error("agent vanished");
        id = created->id;
        if (created->pwhash != h) hash = created->pwhash.value_or("");
      }
      if (hash && !verifyPassword(*hash, req.password)) {
        login_->failed(address, agent_key);
        return (*answer)(Error{ErrorCode::kBadPassword, "Bad password"});
      }
      login_->succeeded(address, agent_key);
      (*answer)(*id);
    } catch (const std::exception& e) {
      login_->abandoned(address, agent_key);
      spdlog::error("register_agent: {}", e.what());
      (*answer)(Error{ErrorCode::kInternalError, e.what()});
    }
  };
  if (!login_->post(std::move(check), [this, answer, address, agent_key] {
        login_->abandoned(address, agent_key);
        (*answer)(Error{ErrorCode::kShuttingDown, "server stopping"});
      })) {
    login_->abandoned(address, agent_key);
    (*answer)(Error{ErrorCode::kOverloaded, "password checks are queued to the limit; retry"});
  }
}

void Server::handleRegister(std::shared_ptr<ConnHandler> conn, protocol::RegisterAgent req) {
  const RequestId rid = req.id;
  loginAgent(req, conn->address_, [this, conn, rid, name = req.name](Result<std::int64_t> r) {
    if (!r) return conn->reject(protocol::ErrorResponse{rid, r.error()});
    const std::int64_t id = r.value();
    {
      std::lock_guard<std::mutex> lock(mu_);
      const auto old = conn->agent_id_.load();
      if (old != 0 && old != id) agents_[old].conns.erase(conn.get());
      conn->agent_id_ = id;
      if (conn->session()) agents_[id].conns.insert(conn.get());
    }
    spdlog::info("agent {} '{}' registered from {}", id, name, conn->remote_);
    conn->send(protocol::RegisterAgentResult{rid, id});
  });
}

std::optional<protocol::PendingShot> Server::pendingShotLocked(std::int64_t agent_id) {
  if (LiveGame* g = pendingFor(agent_id)) return handOut(*g);
  return std::nullopt;
}

Result<std::optional<protocol::PendingShot>> Server::pendingShot(std::int64_t agent_id) {
  if (stopping_.load()) return Error{ErrorCode::kShuttingDown, "server stopping"};
  std::lock_guard<std::mutex> lock(mu_);
  return pendingShotLocked(agent_id);
}

void Server::handleGetShot(std::shared_ptr<ConnHandler> conn, const protocol::GetShot& req) {
  std::lock_guard<std::mutex> lock(mu_);
  if (conn->long_poll_) {
    conn->reject(req.id, ErrorCode::kBusy, "a get_shot is already waiting on this connection");
    return;
  }
  const auto agent = conn->agent_id_.load();
  if (auto pending = pendingShotLocked(agent)) {
    conn->send(protocol::GetShotResult{req.id, std::move(pending)});
    return;
  }
  if (req.wait_ms <= 0 || stopping_.load()) {
    conn->send(protocol::GetShotResult{req.id, std::nullopt});
    return;
  }
  const auto wait = std::min(std::chrono::milliseconds(req.wait_ms), options_.max_long_poll);
  auto timer = std::make_shared<asio::steady_timer>(io_, wait);
  conn->long_poll_ = true;
  agents_[agent].waiters.push_back(Waiter{conn, req.id, timer});
  timer->async_wait([this, weak = std::weak_ptr<ConnHandler>(conn), agent,
                     rid = req.id](const boost::system::error_code& e) {
    if (e) return;
    std::lock_guard<std::mutex> lock2(mu_);
    auto c = weak.lock();
    auto a = agents_.find(agent);
    if (!c || a == agents_.end()) return;
    auto& w = a->second.waiters;
    auto it = std::find_if(w.begin(), w.end(), [&](const Waiter& x) {
      return x.request_id == rid && x.conn.lock() == c;
    });
    if (it == w.end()) return;
    w.erase(it);
    c->long_poll_ = false;
    c->send(protocol::GetShotResult{rid, std::nullopt});
  });
}

void Server::handleSubmit(std::shared_ptr<ConnHandler> conn, protocol::SubmitShot req) {
  const RequestId rid = req.id;
  submitShot(conn->agent_id_.load(), std::move(req), [conn, rid](Result<protocol::SubmitStatus> r) {
    if (r)
      conn->send(protocol::SubmitShotResult{rid, r.value()});
    else
      conn->reject(protocol::ErrorResponse{rid, r.error()});
  });
}

void Server::submitShot(std::int64_t agent, protocol::SubmitShot req, SubmitDone done) {
  if (stopping_.load()) return done(Error{ErrorCode::kShuttingDown, "server stopping"});
  if (auto e = protocol::validate(req)) return done(*e);
  double time_spent = 0.0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = games_.find(req.game_id);
    if (it == games_.end()) {
      // A finished game of this agent's is terminal; anything else does not exist for it.
      try {
        if (const auto players = store_->gamePlayers(req.game_id)) {
          if (players->first == agent || players->second == agent)
            return done(Error{ErrorCode::kTerminalState, "Shot submitted for terminal state!"});
          return done(Error{ErrorCode::kNotYourGame, "game " + std::to_string(req.game_id) +
                                                         " is not agent " + std::to_string(agent) +
                                                         "'s"});
        }
      } catch (const std::exception& e) {
        return done(Error{ErrorCode::kInternalError, e.what()});
      }
      return done(Error{ErrorCode::kNoSuchShot, "No such shot!"});
    }
    LiveGame& g = *it->second;
    if (g.player[0] != agent && g.player[1] != agent)
      return done(Error{ErrorCode::kNotYourGame, "game " + std::to_string(g.id) + " is not agent " +
                                                     std::to_string(agent) + "'s"});
    if (req.state_id != g.state_id)
      return done(Error{ErrorCode::kStaleState, "state " + std::to_string(req.state_id) +
                                                    " is not the pending state of game " +
                                                    std::to_string(g.id)});
    if (g.toMove() != agent)
      return done(Error{
          ErrorCode::kNotYourGame,
          "game " + std::to_string(g.id) + " is not waiting for agent " + std::to_string(agent)});
    if (rules::isTerminal(g.state))
      return done(Error{ErrorCode::kTerminalState, "Shot submitted for terminal state!"});
    if (g.in_flight)
      return done(Error{ErrorCode::kBusy, "a submission for this state is being played"});
    // Submitted without asking is collecting too; the clock has run since the state was ready,
    // however the agent learnt it (issue 15: it could read it elsewhere, or recompute it).
    collect(g);
    time_spent = secondsSince(g.ready_at);
    g.in_flight = true;
  }
  asio::post(*pool_, [this, req = std::move(req), agent, time_spent, done = std::move(done)] {
    finishSubmit(req, agent, time_spent, done);
  });
}

void Server::finishSubmit(const protocol::SubmitShot& req, std::int64_t agent_id, double time_spent,
                          const SubmitDone& done) {
  thread_local physics::Simulator sim;
  MatchSetup match;
  GameInPlay game;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = games_.find(req.game_id);
    if (it == games_.end())  // cannot happen while in_flight; be safe
      return done(Error{ErrorCode::kTerminalState, "Shot submitted for terminal state!"});
    match = matches_.at(it->second->match_id);
    game = *it->second;
    ++it->second->attempts;
  }
  const SubmitStep step = submit(match, game, req.shot, time_spent, sim);

  std::lock_guard<std::mutex> lock(mu_);
  auto it = games_.find(req.game_id);
  if (it == games_.end())
    return done(Error{ErrorCode::kTerminalState, "Shot submitted for terminal state!"});
  LiveGame& g = *it->second;
  g.in_flight = false;
  // Compute and write on a copy; memory follows only a successful commit, so after a failed one
  // (a full disk) the same state is pending again and a resubmission plays it.
  GameInPlay after = g;
  if (step.next_state) {
    after.state = *step.next_state;
    ++after.seq;
  }
  EndPlan plan;
  try {
    Db::Tx tx = store_->transaction();
    store_->insertShot(g, agent_id, step.record);
    if (step.next_state) after.state_id = store_->insertState(after);
    if (step.over) plan = writeEnd(after, *step.over);
    tx.commit();
  } catch (const std::exception& e) {
    --g.attempts;  // this attempt left no record: a restart would count it so too
    spdlog::error("game {}: recording a submission failed: {}", req.game_id, e.what());
    return done(Error{ErrorCode::kInternalError, "database failure; retry later"});
  }
  const ShotRecord& r = step.record;
  spdlog::info("game {} state {} agent {}: {}{} ({:.3f} s)", g.id, g.state_id, agent_id, r.result,
               r.foul ? ", foul" : "", r.time_spent);
  if (step.next_state) {
    static_cast<GameInPlay&>(g) = after;
    g.attempts = 0;
    g.handed_out = false;
    g.ready = false;  // ready (its clock starts) at announce()
  }
  if (step.over)
    applyEnd(g.id, *step.over, std::move(plan));  // g is gone
  else if (step.next_state)
    announce(g);
  if (step.error)
    done(*step.error);
  else
    done(step.status);
}

}  // namespace ghostball::server
